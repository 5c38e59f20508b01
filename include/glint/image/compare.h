#pragma once
// Image comparison for QA (glint diff): two images read through OpenImageIO as scene-linear
// floats, compared per channel.
#include "glint/image/film.h"

#include <string>

namespace glint {

// Reads an image as scene-linear RGB: EXR and other float files as they are; integer files
// (PNG, TIFF, ...) decoded by their declared transfer — linear when the file says so (a PNG
// gAMA of 1.0, as POV-Ray writes with File_Gamma=1.0), otherwise sRGB — through OpenColorIO's
// sRGB texture space (its color_picking or texture_paint role) → rendering space transform of
// `ocio_config`. Throws Error(missing_file) if the
// file cannot be read.
Film read_linear_image(const std::string& path, const std::string& ocio_config);

// An image as a comparison reads it: width x height pixels, of which the file holds `held`
// (an EXR's data window within its display window; all of any other image), and every other
// pixel is 0. Only `film`, the held part, is allocated: an EXR header may claim a display window
// far larger than the pixels the file holds (ExrImage::held).
struct HeldImage {
    int width = 0, height = 0;
    Region held;
    Film film; // held.width() x held.height(), colour only
    Color pixel(int x, int y) const {
        return x >= held.x0 && x < held.x1 && y >= held.y0 && y < held.y1
                   ? film.pixel(x - held.x0, y - held.y0)
                   : Color(0.0f);
    }
};

struct ImagePair {
    HeldImage a, b;
};

// Both images of a comparison, read as read_linear_image reads them.
ImagePair read_images_to_compare(const std::string& a, const std::string& b,
                                 const std::string& ocio_config);

struct DiffTolerance {
    double threshold = 1e-3;     // a pixel "differs" when any channel's |a − b| exceeds this
    double max_fraction = 0.005; // pass: at most this fraction of pixels differ ...
    double max_rmse = 1e-3;      // ... and the RMSE over all channels is at most this
};

struct DiffMetrics {
    int width = 0, height = 0;
    double max_abs[3] = {0, 0, 0};
    double mean_abs[3] = {0, 0, 0};
    double rmse = 0;               // over all pixels and channels
    double psnr = 0;               // 10·log10(1 / MSE), peak 1; +inf for identical images
    double fraction_over = 0;      // of pixels with any channel above the threshold
    int worst_x = 0, worst_y = 0;  // largest single-channel difference
    double peak_a = 0, peak_b = 0; // largest channel value of each image
    bool pass = false;
};

// Throws Error(scene) when the sizes differ (exit 2 in glint diff): "images differ in size: ...".
DiffMetrics compare_images(const Film& a, const Film& b, const DiffTolerance& tolerance);
// The same over held images, pixel by pixel of the whole image, without filling it in.
DiffMetrics compare_images(const HeldImage& a, const HeldImage& b, const DiffTolerance& tolerance);

// A heat map of max-channel |a − b| / threshold: black below 0.1, then blue → red → yellow →
// white at 10× the threshold and above. Values are display-ready colours.
Film difference_heatmap(const Film& a, const Film& b, double threshold);
Film difference_heatmap(const HeldImage& a, const HeldImage& b, double threshold);

} // namespace glint
