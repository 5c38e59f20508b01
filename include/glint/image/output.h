#pragma once
// Stage 6, output: the scene-linear film to files. EXR keeps scene-linear values (float or half,
// with chromaticities and render settings in the header); PNG/JPEG/TIFF are display-referred,
// produced by an OpenColorIO display/view transform of the same buffer. Every file is written to
// a unique temporary name in its folder (image/temporary_file.h), flushed to disk, then renamed:
// a crash or a failed write (every write, fsync and close is checked) never leaves a
// half-written image under the final name.
#include "glint/image/exr_compression.h"
#include "glint/image/film.h"
#include "glint/image/standard_attributes.h"

#include <map>
#include <string>

namespace glint {

struct ColorSettings {
    std::string ocio_config; // path to an OCIO config
    std::string display;     // empty = the config's default display
    std::string view;        // empty = the display's default view
    // Display-referred outputs only (docs/colour.md): scene-linear values are multiplied by
    // 2^exposure, then the look (an OCIO look of the config, "" = none) is applied in the
    // rendering space, then the display/view transform. EXR files keep the unchanged film.
    double exposure = 0.0;
    std::string look{};
};

struct OutputSettings {
    bool half_float = false;    // EXR pixel type
    ExrCompression compression; // EXR: zip at level 1 unless asked (--compression)
    bool alpha = true;          // EXR: write the coverage channel A (--no-alpha: R, G, B only)
    int threads = 1;            // EXR blocks are compressed on this many threads
    ColorSettings color;
    // Written as string attributes into the EXR header ("glint:<key>") and PNG metadata.
    std::map<std::string, std::string> metadata;
    // EXR only: string attributes written under their own names (cryptomatte/<key>/name, ...);
    // with aov_files, a cryptomatte type's go to the file of its layers only.
    std::map<std::string, std::string> attributes;
    // EXR only: OpenEXR's standard attributes (framesPerSecond, worldToCamera, capDate, ...).
    StandardAttributes standard;
    // Write only these pixels: EXR keeps the whole frame as its display window and this as its
    // data window (compositors place the tile unaided); other formats are cropped. Empty: all.
    Region window;
    // The film holds display-ready data (a heat map, a plot): PNG/JPEG/TIFF get its values
    // quantised as they are, without a colour transform.
    bool data = false;
    // A checkpoint of an unfinished frame: the EXR carries "glint:checkpoint" instead of
    // "glint:complete", so neither --skip-existing nor glint merge takes it for a frame.
    bool checkpoint = false;
    // EXR: each AOV layer goes to a file of its own, NAME.LAYER.exr beside NAME.exr (which
    // keeps R, G, B and A), instead of into NAME.exr (docs/aovs.md "Files").
    bool aov_files = false;
};

enum class OutputKind { exr, display };

// The extension of `path` in lower case, with its dot (".png"); "" when it has none.
std::string lower_extension(const std::string& path);

// By extension: .exr -> exr; .png, .jpg, .jpeg, .tif, .tiff -> display. Throws Error(scene) for
// anything else.
OutputKind output_kind(const std::string& path);

// Throws Error(output) when the file cannot be written (nothing is left under its name then),
// Error(scene) for a bad OCIO config, display or view. Stale temporaries of `path` are removed
// (image/temporary_file.h).
void write_image(const Film& film, const std::string& path, const OutputSettings& settings);

// The file `--aov-files` writes `layer` of an EXR output `path` to: "out.exr" and the layer
// N.X/N.Y/N.Z give "out.N.exr".
std::string aov_file_path(const std::string& path, const FilmLayer& layer);

// Writes a text file the same way (temporary name in the folder, fsync, rename).
void write_text_atomically(const std::string& path, const std::string& text);

// Applies the display/view transform to a copy of the film (exposed for tests and `glint diff`).
std::vector<float> display_transform(const Film& film, const ColorSettings& color);

} // namespace glint
