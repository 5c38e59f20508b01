// YAML (and therefore JSON) text -> IR, keeping yaml-cpp's line/column for every node.
#include "glint/scene/loader.h"

#include "fast_lists.h"
#include "yaml_aliases.h"
#include "yaml_to_ir.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint {

namespace {

SourceLoc loc_of(const YAML::Mark& mark, const std::string& file) {
    // yaml-cpp counts from 0; editors and compilers count from 1.
    return SourceLoc{file, mark.line + 1, mark.column + 1};
}

std::string read_file(const std::string& path, const SourceLoc& requested_at, bool included) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec; // a symlink loop is "cannot be read", not an escaping filesystem_error
    if (!in || std::filesystem::is_directory(path, ec)) {
        const std::string what =
            std::filesystem::exists(path, ec) ? "cannot be read" : "does not exist";
        throw Error(ErrorKind::missing_file, requested_at,
                    std::string(included ? "included file" : "scene file") + " \"" + path +
                        "\": " + what);
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Sections whose entries are lists are concatenated across includes; named maps are merged with
// a clash being an error; single-valued sections may be written in one file only.
bool is_list_section(const std::string& key) {
    return key == "shapes" || key == "lights";
}
bool is_named_section(const std::string& key) {
    return key == "materials" || key == "definitions";
}

void merge_into(ir::Node& target, const ir::Node& source, Diagnostics& diagnostics) {
    for (const ir::MapEntry& entry : source.entries) {
        if (entry.key == "include" || entry.key == "glint") continue;
        ir::MapEntry* existing = target.find(entry.key);
        if (!existing) {
            target.entries.push_back(entry);
            continue;
        }
        ir::Node& mine = *existing->value;
        const ir::Node& theirs = *entry.value;
        const bool list = is_list_section(entry.key), named = is_named_section(entry.key);
        if ((list || named) && theirs.kind != (list ? ir::NodeKind::sequence : ir::NodeKind::map)) {
            diagnostics.error(theirs.loc, "section \"" + entry.key + "\": not a " +
                                              (list ? "list" : "map") + " (expected a " +
                                              (list ? "list" : "map") + ", got " +
                                              theirs.describe() + ")");
        } else if ((list || named) && mine.kind != theirs.kind) {
            diagnostics.error(mine.loc, "section \"" + entry.key + "\": not a " +
                                            (list ? "list" : "map") + " (expected a " +
                                            (list ? "list" : "map") + ", got " + mine.describe() +
                                            ")");
        } else if (list) {
            mine.items.insert(mine.items.end(), theirs.items.begin(), theirs.items.end());
        } else if (named) {
            for (const ir::MapEntry& item : theirs.entries) {
                if (const ir::MapEntry* clash = mine.find(item.key)) {
                    diagnostics.error(item.key_loc, entry.key + " \"" + item.key +
                                                        "\": defined twice (also at " +
                                                        clash->key_loc.to_string() + ")");
                } else {
                    mine.entries.push_back(item);
                }
            }
        } else {
            diagnostics.error(entry.key_loc, "section \"" + entry.key +
                                                 "\": written in two files (also at " +
                                                 existing->key_loc.to_string() + ")");
        }
    }
}

// README "Limits": includes nest at most 32 deep, and one scene reads at most 1000 files (each
// include of a file counts), so that a file including the next one twice cannot ask for 2^32.
constexpr int k_max_include_depth = 32;
constexpr std::size_t k_max_included_files = 1000;

struct LoadState {
    std::vector<std::string> stack; // canonical paths of the files being included
    std::vector<std::string> files; // every file read, canonical, in order, without repeats
    std::size_t reads = 0;
    const StopToken* stop = nullptr;
};

ir::NodePtr load_recursive(const std::filesystem::path& path, const SourceLoc& requested_at,
                           LoadState& state) {
    std::vector<std::string>& stack = state.stack;
    std::error_code ec;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
    if (ec)
        throw Error(ErrorKind::scene, requested_at,
                    std::string(stack.empty() ? "scene file" : "included file") + " \"" +
                        path.string() + "\": cannot be resolved (" + ec.message() + ")");
    const std::string canonical = resolved.string();
    for (std::size_t i = 0; i < stack.size(); ++i) {
        if (stack[i] != canonical) continue;
        std::string chain;
        for (std::size_t j = i; j < stack.size(); ++j)
            chain += std::filesystem::path(stack[j]).filename().string() + " -> ";
        chain += std::filesystem::path(canonical).filename().string();
        throw Error(ErrorKind::scene, requested_at,
                    "include \"" + path.string() + "\": include cycle (" + chain + ")");
    }
    if (stack.size() >= k_max_include_depth)
        throw Error(ErrorKind::scene, requested_at,
                    "include \"" + path.string() + "\": includes nested deeper than " +
                        std::to_string(k_max_include_depth));
    if (++state.reads > k_max_included_files)
        throw Error(ErrorKind::scene, requested_at,
                    "include \"" + path.string() + "\": the scene reads more than " +
                        std::to_string(k_max_included_files) +
                        " files through includes (a limit, see the README's \"Limits\")");
    if (std::find(state.files.begin(), state.files.end(), canonical) == state.files.end())
        state.files.push_back(canonical);

    // A stop is looked at once per file read (an include bomb reads up to the limit's 1000), and
    // the text's size is asked of --max-memory before it is read.
    if (state.stop) {
        state.stop->check();
        const auto size = std::filesystem::file_size(resolved, ec);
        if (!ec) state.stop->reserve(static_cast<long long>(size));
    }
    ir::NodePtr document = parse_yaml_text(read_file(path.string(), requested_at, !stack.empty()),
                                           path.string(), state.stop);
    if (state.stop) state.stop->check();
    if (document->kind == ir::NodeKind::scalar && stack.empty())
        // Not echoed: a file that is no scene at all may hold anything.
        throw Error(ErrorKind::scene, document->loc,
                    "scene file \"" + path.string() +
                        "\": expected a map of scene sections, got text");
    if (document->kind != ir::NodeKind::map) return document; // validation reports it

    const ir::MapEntry* include = document->find("include");
    if (!include) return document;

    std::vector<const ir::Node*> targets;
    if (include->value->kind == ir::NodeKind::sequence) {
        for (const auto& item : include->value->items) targets.push_back(item.get());
    } else {
        targets.push_back(include->value.get());
    }
    Diagnostics diagnostics;
    auto merged = std::make_shared<ir::Node>(*document);
    merged->entries.clear();
    for (const ir::MapEntry& entry : document->entries)
        if (entry.key != "include") merged->entries.push_back(entry);

    stack.push_back(canonical);
    for (const ir::Node* target : targets) {
        if (target->kind != ir::NodeKind::scalar) {
            diagnostics.error(target->loc,
                              "include: expected a file name, got " + target->describe());
            continue;
        }
        const std::filesystem::path included = path.parent_path() / target->scalar;
        ir::NodePtr child = load_recursive(included, target->loc, state);
        if (child->kind != ir::NodeKind::map) {
            // Named by kind only: the file may be anything (an include of /etc/passwd is one
            // scalar), and its content must not reach the log.
            const char* kind = child->kind == ir::NodeKind::sequence ? "a list"
                               : child->kind == ir::NodeKind::scalar ? "text"
                                                                     : "nothing";
            diagnostics.error(target->loc, "included file \"" + target->scalar +
                                               "\": expected a map of scene sections, got " + kind);
            continue;
        }
        // An included file need not repeat the version key, but if it does it must agree.
        if (const ir::MapEntry* version = child->find("glint")) {
            const ir::Node& v = *version->value;
            if (v.kind != ir::NodeKind::scalar || v.quoted ||
                std::strtod(v.scalar.c_str(), nullptr) != 1.0)
                diagnostics.error(v.loc, "included file key \"glint\": unsupported format version "
                                         "(expected 1, got " +
                                             v.describe() + ")");
        }
        merge_into(*merged, *child, diagnostics);
    }
    stack.pop_back();
    diagnostics.throw_if_any();
    return merged;
}

} // namespace

ir::NodePtr parse_yaml_text(const std::string& text, const std::string& file_name,
                            const StopToken* stop) {
    check_alias_expansion(text, file_name);
    FastLists fast;
    const std::string blanked = take_fast_lists(text, fast, stop);
    // Twice only when a cut list was not where a fast list can be (inside a string, say; a
    // quoted key is taken whatever precedes it on its line, fast_lists.h): then the fast reader
    // guessed wrong and yaml-cpp reads the text as written.
    for (bool use_fast : {true, false}) {
        if (!use_fast && fast.at.empty()) break;
        FastLists none;
        FastLists& lists = use_fast ? fast : none;
        Diagnostics diagnostics;
        ir::NodePtr node;
        try {
            node = yaml_to_ir(use_fast ? blanked : text, file_name, lists, diagnostics, stop);
        } catch (const YAML::Exception& e) {
            if (use_fast && !fast.at.empty()) continue;
            throw Error(ErrorKind::scene, loc_of(e.mark, file_name), "syntax: " + e.msg);
        }
        if (use_fast && fast.used != fast.at.size()) continue;
        diagnostics.throw_if_any();
        return node;
    }
    throw Error(ErrorKind::scene, SourceLoc{file_name, 1, 1}, "syntax: unreadable"); // unreached
}

ir::NodePtr load_scene_file(const std::string& path, std::vector<std::string>* files,
                            const StopToken* stop) {
    LoadState state;
    state.stop = stop;
    ir::NodePtr document = load_recursive(path, SourceLoc{path, 0, 0}, state);
    if (files) *files = std::move(state.files);
    return document;
}

} // namespace glint
