#include "input_guard.h"

#include "farm.h"

#include "glint/core/error.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>

#include <unistd.h>

namespace glint::cli {

namespace fs = std::filesystem;

namespace {

// Whether `path` (which need not exist) names one of `inputs`. The file names are compared
// first, so that a long frame list costs string compares, not path resolutions.
const std::string* input_named_by(const std::string& path, const std::vector<std::string>& inputs) {
    const std::string leaf = fs::path(path).filename().string();
    for (const std::string& input : inputs) {
        if (fs::path(input).filename().string() != leaf) continue;
        std::error_code ec;
        const fs::path resolved = fs::weakly_canonical(path, ec);
        if (!ec && resolved == fs::path(input)) return &input;
    }
    return nullptr;
}

// Calls `visit(name, what)` for every file the outputs and --stats name: each template, or its
// expansion for every frame when `numbered`.
template <class Visit>
void for_each_output(const std::vector<std::string>& outputs, const std::string& stats,
                     const std::vector<int>& frames, bool numbered, Visit&& visit) {
    auto each = [&](const std::string& pattern, const std::string& what) {
        if (pattern.empty()) return;
        if (!numbered) return visit(pattern, what);
        for (int frame : frames) visit(expand_frame(pattern, frame), what);
    };
    for (const std::string& out : outputs) each(out, "output");
    each(stats, "option --stats");
}

} // namespace

void refuse_outputs_naming_inputs(const std::vector<std::string>& inputs,
                                  const std::vector<std::string>& outputs, const std::string& stats,
                                  const std::vector<int>& frames, bool numbered) {
    auto refuse = [&](const std::string& name, const std::string& what) {
        if (const std::string* input = input_named_by(name, inputs))
            throw Error(ErrorKind::scene, what + " \"" + name + "\": is an input of the scene (" +
                                              *input +
                                              "); refusing to replace it (expected a file the "
                                              "render does not read)");
    };
    for_each_output(outputs, stats, frames, numbered, refuse);
}

void require_output_folders(const std::vector<std::string>& outputs, const std::string& stats,
                            const std::vector<int>& frames, bool numbered) {
    std::set<std::string> checked; // one check per folder, not per frame
    auto require = [&](const std::string& name, const std::string& what) {
        const fs::path parent = fs::path(name).parent_path();
        const std::string folder = parent.empty() ? std::string(".") : parent.string();
        if (!checked.insert(folder).second) return;
        std::error_code ec;
        if (!fs::is_directory(folder, ec))
            throw Error(ErrorKind::output,
                        what + " \"" + name + "\": folder \"" + folder + "\" does not exist");
        // Writing needs w and x on the folder (the temporary is created, then renamed).
        if (::access(folder.c_str(), W_OK | X_OK) != 0)
            throw Error(ErrorKind::output, what + " \"" + name + "\": folder \"" + folder +
                                               "\" cannot be written (" + std::strerror(errno) +
                                               ")");
    };
    for_each_output(outputs, stats, frames, numbered, require);
}

} // namespace glint::cli
