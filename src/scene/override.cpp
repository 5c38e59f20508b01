// `--set key.path=value`: edits the loaded IR before validation, so overridden values are checked
// exactly like values written in the file.
#include "glint/scene/loader.h"

#include "fast_lists.h"

#include <charconv>

namespace glint {

namespace {

std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> parts;
    std::string current;
    for (char c : path) {
        if (c == '.') {
            parts.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    parts.push_back(current);
    return parts;
}

bool parse_index(const std::string& text, std::size_t& index) {
    const auto result = std::from_chars(text.data(), text.data() + text.size(), index);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

} // namespace

void apply_override(ir::Node& document, const std::string& assignment) {
    const SourceLoc where{"--set " + assignment, 0, 0};
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
        throw Error(ErrorKind::scene, where, "override: expected key.path=value");
    const std::string path = assignment.substr(0, equals);
    if (path == "--camera") {
        // `glint render --camera NAME` (src/cli/options.cpp passes it as the first override):
        // the whole camera becomes {gltf: NAME}, so later `--set camera.KEY=...` edit it and a
        // name the scene's glTF files lack is reported at "--camera NAME".
        const std::string name = assignment.substr(equals + 1);
        const SourceLoc at{"--camera " + name, 0, 0};
        auto scalar = [&at](const std::string& text) {
            auto n = std::make_shared<ir::Node>();
            n->kind = ir::NodeKind::scalar;
            n->scalar = text;
            n->quoted = true;
            n->loc = at;
            return n;
        };
        auto camera = std::make_shared<ir::Node>();
        camera->kind = ir::NodeKind::map;
        camera->loc = at;
        camera->entries.push_back(ir::MapEntry{"gltf", at, scalar(name)});
        if (document.kind != ir::NodeKind::map)
            throw Error(ErrorKind::scene, at, "--camera: the scene is not a map");
        if (ir::MapEntry* entry = document.find("camera"))
            entry->value = camera;
        else
            document.entries.push_back(ir::MapEntry{"camera", at, camera});
        return;
    }
    const std::vector<std::string> parts = split_path(path);
    for (const std::string& part : parts)
        if (part.empty())
            throw Error(ErrorKind::scene, where, "override \"" + path + "\": empty path segment");

    if (parts[0] == "include")
        throw Error(ErrorKind::scene, where,
                    "override \"" + path +
                        "\": includes are resolved before overrides (expected "
                        "a scene value, not include)");

    ir::NodePtr value = parse_yaml_text(assignment.substr(equals + 1), "--set " + path);

    ir::Node* node = &document;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        const std::string& part = parts[i];
        if (node->kind == ir::NodeKind::map) {
            ir::MapEntry* entry = node->find(part);
            if (!entry) {
                if (!last)
                    throw Error(ErrorKind::scene, where,
                                "override \"" + path + "\": matches nothing (no \"" + part + "\")");
                node->entries.push_back(ir::MapEntry{part, value->loc, value});
                return;
            }
            if (last) {
                entry->value = value;
                return;
            }
            node = entry->value.get();
        } else if (node->kind == ir::NodeKind::sequence) {
            // A list the fast reader packed (fast_lists.h) gets its items to be indexed.
            materialise_fast_list(*node);
            std::size_t index = 0;
            if (!parse_index(part, index) || index >= node->items.size())
                throw Error(ErrorKind::scene, where,
                            "override \"" + path + "\": matches nothing (\"" + part +
                                "\" is not an index below " + std::to_string(node->items.size()) +
                                ")");
            if (last) {
                node->items[index] = value;
                return;
            }
            node = node->items[index].get();
        } else {
            throw Error(ErrorKind::scene, where,
                        "override \"" + path + "\": matches nothing (\"" + part +
                            "\" is inside a single value)");
        }
    }
}

} // namespace glint
