#pragma once
// Scene-linear EXR files, read and written with OpenEXR itself (OpenEXR 3.1 C++ API). Renders
// write EXR far more often than anything else, and OpenEXR loads in a few milliseconds where
// OpenImageIO (with every codec Debian builds it with) takes about 0.3 s to load; see
// docs/performance.md.
#include "glint/image/exr_compression.h"
#include "glint/image/film.h"
#include "glint/image/standard_attributes.h"

#include <array>
#include <map>
#include <optional>
#include <string>

namespace glint {

struct ExrWriteSettings {
    bool half_float = false;
    ExrCompression compression; // zip, level 1 unless asked (glint render --compression)
    // The coverage channel A of a colour film; false writes R, G, B only, as POV-Ray 3.7 does
    // without +UA (glint render --no-alpha).
    bool alpha = true;
    // ZIP-compressing a 1280x720 float image takes about 0.25 s on one core; OpenEXR spreads
    // its 16-line blocks over this many threads.
    int threads = 1;
    Region window; // the data window inside the film (the film is the display window)
    std::map<std::string, std::string> attributes; // string attributes, written as given
    StandardAttributes standard;                   // those set are written with their types
    // The `chromaticities` attribute: xy of R, G, B and white (by default Rec.709 / D65, ITU-R
    // BT.709-6 table 1); empty writes none (a config that cannot say, docs/colour.md "EXR").
    std::optional<std::array<double, 8>> chromaticities =
        std::array<double, 8>{0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290};
};

// Writes the window of `film` to `file` (settings.compression, the chromaticities of `settings`).
// Throws Error(output) on failure, also one of the last write or of close(); the file may then be
// partial, so callers write to a temporary name.
void write_exr_file(const std::string& file, const Film& film, const ExrWriteSettings& settings);
// The same into an open file (from its start; not flushed or closed here). `name` is the file
// errors name: "output \"NAME\": cannot write (File too large)".
void write_exr_file(int fd, const std::string& name, const Film& film,
                    const ExrWriteSettings& settings);

struct ExrImage {
    int width = 0, height = 0; // the display window's size
    Region window;             // the data window, in display-window pixels (it may reach outside)
    // The pixels of the image the file holds: the data window within the display window. Every
    // other pixel of the display window is 0, and is not allocated: a header of a few hundred
    // bytes may claim a display window of 2^28 pixels around a data window of a few (found by
    // fuzz_exr: every reader of such a file allocated 2.6 GB), while what the data window claims
    // is bounded by the file's size (exr_file.cpp, check_part).
    Region held;
    Film film; // held.width() x held.height(): pixel (x, y) of `film` is (held.x0 + x, held.y0 + y)
    std::map<std::string, std::string> attributes; // the header's string attributes
};

// The whole display window, `held` from the file and every other pixel 0: width x height pixels
// of every channel the file has, allocated here. For callers that need the full frame (a resumed
// render, a conversion, a comparison), after they have checked its size.
Film display_film(const ExrImage& image);

// Reads R, G and B (a single Y channel is copied to all three). Throws Error(missing_file) when
// the file cannot be opened or read.
ExrImage read_exr_file(const std::string& path);

// The header's string attributes only, without reading pixels; empty if the file is not a
// readable EXR.
std::map<std::string, std::string> read_exr_attributes(const std::string& path);

} // namespace glint
