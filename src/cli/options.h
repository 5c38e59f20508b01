#pragma once
// Command-line parsing for `glint render`, `glint check` and the global flags.
#include "glint/image/exr_compression.h"
#include "glint/io/pov_import.h"

#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

enum class Command {
    render,
    check,
    plugins,
    presets,
    diff,
    export_pov,
    import_pov,
    convert,
    merge,
    maketx,
    help,
    version
};

struct Options {
    Command command = Command::help;
    std::string scene;
    std::vector<std::string> outputs;
    std::vector<std::string> overrides; // --set key.path=value, in order
    std::string preset;                 // --preset NAME
    std::optional<int> width, height, spp, threads;
    std::optional<unsigned> seed;
    std::optional<std::pair<int, int>> pixel; // --pixel x,y: render and print one pixel
    std::string ocio, display, view;
    double exposure = 0.0; // --exposure STOPS (display-referred outputs only)
    std::string look;      // --look NAME (an OCIO look, display-referred outputs only)
    bool half = false;
    ExrCompression compression;    // --compression METHOD[:LEVEL] (EXR outputs)
    bool alpha = true;             // --no-alpha: EXR outputs without the coverage channel A
    std::vector<std::string> aovs; // --aov NAME, repeatable (names checked by parse_options)
    bool aov_files = false;        // --aov-files: one EXR per AOV
    bool markdown = false;         // glint plugins --markdown
    bool schema = false;           // glint plugins --schema
    // glint diff A B
    std::string second;
    std::optional<double> threshold, max_fraction, max_rmse;
    std::string tolerances, heatmap;
    bool json = false;
    bool strict = false; // glint export-pov --strict
    // farm
    std::string frames, region, tile, tiles, stats, progress = "auto";
    std::optional<int> frame;
    bool skip_existing = false, resume = false;
    std::string time_limit, max_memory;
    std::string texture_cache_size;  // --texture-cache-size: empty is the default limit
    std::string colorspace = "auto"; // glint maketx --colorspace
    std::vector<std::string> inputs; // glint merge: the tiles
    bool quiet = false;
    bool bare_embree = false; // glint render --bare-embree
    bool fail_on_nan = false; // a NaN/Inf sample fails the render (exit 1, nothing written)
    PovOptions pov;           // .pov scenes: --lenient, --library-path, the clock options
};

// Throws glint::Error(scene) with a usage message on bad arguments.
Options parse_options(int argc, char** argv);

const char* help_text();

} // namespace glint::cli
