#include "glint/image/compare.h"

#include "glint/core/error.h"
#include "glint/core/read_failure.h"
#include "glint/image/colour_config.h"
#include "glint/image/exr_file.h"
#include "image/oiio/oiio_module.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

namespace {

// By its name or, whatever it is called, by OpenEXR's magic number ("OpenEXR File Layout"):
// an EXR goes through glint's reader, which checks the header before OpenEXR allocates what it
// claims (exr_file.cpp), not through OpenImageIO's.
bool is_exr(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".exr" || ext == ".EXR") return true;
    char magic[4] = {};
    std::ifstream in(path, std::ios::binary);
    return in.read(magic, 4) && std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0;
}

Error size_mismatch(int wa, int ha, int wb, int hb) {
    return Error(ErrorKind::scene, "images differ in size: " + std::to_string(wa) + "x" +
                                       std::to_string(ha) + " and " + std::to_string(wb) + "x" +
                                       std::to_string(hb));
}

} // namespace

ImagePair read_images_to_compare(const std::string& a, const std::string& b,
                                 const std::string& ocio_config) {
    const auto read = [&ocio_config](const std::string& path) {
        HeldImage image;
        if (is_exr(path)) {
            ExrImage exr = read_exr_file(path);
            image = HeldImage{exr.width, exr.height, exr.held, std::move(exr.film)};
        } else {
            image.film = read_linear_image(path, ocio_config);
            image.width = image.film.width;
            image.height = image.film.height;
            image.held = Region{0, 0, image.width, image.height};
        }
        image.film.alpha.clear(); // a comparison is of colour
        image.film.layers.clear();
        return image;
    };
    return ImagePair{read(a), read(b)};
}

Film read_linear_image(const std::string& path, const std::string& ocio_config) {
    if (is_exr(path)) return display_film(read_exr_file(path)); // scene-linear as stored
    if (!std::filesystem::is_regular_file(path))
        throw Error(ErrorKind::missing_file,
                    "image \"" + path + "\": cannot be read (no such file)");
    oiio_module::ImagePixels image;
    const std::string why = oiio_functions().read(path, image);
    if (!why.empty())
        throw Error(read_failure_kind(path),
                    "image \"" + path + "\": cannot be read (" + why + ")");
    Film film(image.width, image.height);
    for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p)
        for (int c = 0; c < 3; ++c)
            film.rgb[p * 3 + c] =
                image.pixels[p * image.channels + std::min(c, image.channels - 1)];
    if (!image.floating_point && !image.declared_linear) {
        const ColourConfig colours(ocio_config);
        const std::string srgb = colours.srgb_texture_space("image \"" + path + "\"");
        try {
            auto config = OCIO::Config::CreateFromFile(ocio_config.c_str());
            auto cpu = config->getProcessor(srgb.c_str(), colours.rendering_space().c_str())
                           ->getDefaultCPUProcessor();
            OCIO::PackedImageDesc desc(film.rgb.data(), film.width, film.height, 3);
            cpu->apply(desc);
        } catch (const OCIO::Exception& e) {
            throw Error(ErrorKind::scene, "image \"" + path +
                                              "\": decoding sRGB with the OCIO "
                                              "config \"" +
                                              ocio_config + "\": " + e.what());
        }
    }
    return film;
}

namespace {

HeldImage whole(const Film& f) {
    HeldImage image;
    image.width = f.width;
    image.height = f.height;
    image.held = Region{0, 0, f.width, f.height};
    image.film.width = f.width;
    image.film.height = f.height;
    image.film.rgb = f.rgb;
    return image;
}

} // namespace

DiffMetrics compare_images(const Film& a, const Film& b, const DiffTolerance& tolerance) {
    return compare_images(whole(a), whole(b), tolerance);
}

DiffMetrics compare_images(const HeldImage& a, const HeldImage& b, const DiffTolerance& tolerance) {
    if (a.width != b.width || a.height != b.height)
        throw size_mismatch(a.width, a.height, b.width, b.height);
    DiffMetrics m;
    m.width = a.width;
    m.height = a.height;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    double sum_sq = 0.0, worst = -1.0;
    std::size_t over = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const Color pa = a.pixel(x, y), pb = b.pixel(x, y);
            bool differs = false;
            for (int c = 0; c < 3; ++c) {
                m.peak_a = std::max(m.peak_a, double(pa[c]));
                m.peak_b = std::max(m.peak_b, double(pb[c]));
                const double d = std::fabs(double(pa[c]) - double(pb[c]));
                m.max_abs[c] = std::max(m.max_abs[c], d);
                m.mean_abs[c] += d;
                sum_sq += d * d;
                differs = differs || d > tolerance.threshold || std::isnan(d);
                if (d > worst) {
                    worst = d;
                    m.worst_x = x;
                    m.worst_y = y;
                }
            }
            over += differs ? 1 : 0;
        }
    for (double& mean : m.mean_abs) mean /= double(pixels);
    const double mse = sum_sq / (3.0 * double(pixels));
    m.rmse = std::sqrt(mse);
    m.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : INFINITY;
    m.fraction_over = double(over) / double(pixels);
    m.pass = m.fraction_over <= tolerance.max_fraction && m.rmse <= tolerance.max_rmse;
    return m;
}

Film difference_heatmap(const Film& a, const Film& b, double threshold) {
    return difference_heatmap(whole(a), whole(b), threshold);
}

Film difference_heatmap(const HeldImage& a, const HeldImage& b, double threshold) {
    Film out(a.width, a.height);
    // Piecewise-linear ramp over log10(d / threshold) from −1 to +1.
    const Color ramp[] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const Color pa = a.pixel(x, y), pb = b.pixel(x, y);
            double d = 0.0;
            for (int c = 0; c < 3; ++c) d = std::max(d, double(std::fabs(pa[c] - pb[c])));
            const double s =
                d > 0.0 ? std::clamp((std::log10(d / threshold) + 1.0) / 2.0, 0.0, 1.0) : 0.0;
            const double pos = s * 4.0;
            const int i = std::min(3, static_cast<int>(pos));
            const float f = static_cast<float>(pos - i);
            out.set_pixel(x, y, ramp[i] * (1.0f - f) + ramp[i + 1] * f);
        }
    return out;
}

} // namespace glint
