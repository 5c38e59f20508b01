#pragma once
// POV-Ray scenes read directly (docs/povray-import.md): a .pov file, its #includes and its
// directives become the same scene IR the YAML loader produces, so validation, --set, errors
// and export-pov work on it unchanged.
#include "glint/core/log.h"
#include "glint/core/stop.h"
#include "glint/scene/ir.h"

#include <string>
#include <vector>

namespace glint {

struct PovOptions {
    // Searched after the scene's own folder, before the system include folder (POV-Ray's +L).
    std::vector<std::string> library_paths;
    // POV-Ray's `clock` (+K…): the frame number maps to clock = initial_clock + (frame −
    // initial_frame)·(final_clock − initial_clock)/(final_frame − initial_frame).
    double frame = 0.0;
    double initial_frame = 0.0, final_frame = 1.0, initial_clock = 0.0, final_clock = 1.0;
    // POV-Ray's image_width and image_height (+W/+H): glint's --width/--height, else 640×480.
    int width = 640, height = 480;
    // Render what can be expressed and warn about each dropped feature, instead of exit 2.
    bool lenient = false;
    // Polled at every loop iteration, macro call and include (core/stop.h). Null: never stops.
    const StopToken* stop = nullptr;
};

// True for a file name ending in .pov (any case).
bool is_pov_file(const std::string& path);

// Reads a .pov scene into glint's IR. Throws Error(missing_file) when the file (or an include)
// cannot be read and Error(scene) for SDL errors and for unsupported features (all of them,
// each once with its count), unless `options.lenient`. `animated` is set when the scene reads
// `clock`.
// `files` (if given) receives the canonical paths of the scene and every file it included.
ir::NodePtr load_pov_file(const std::string& path, const PovOptions& options, Logger* log,
                          bool* animated = nullptr, std::vector<std::string>* files = nullptr);

} // namespace glint
