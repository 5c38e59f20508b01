#include "glint/image/output.h"

#include "glint/core/error.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace OCIO = OCIO_NAMESPACE;
namespace OIIO = OIIO_NAMESPACE;

namespace glint {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Temporary sibling of `path` that keeps its extension, so OpenImageIO picks the same format.
std::string temporary_name(const std::string& path) {
    const std::filesystem::path p(path);
    const std::string name =
        "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string();
    return (p.parent_path() / name).string();
}

void fsync_path(const std::string& path, bool directory) {
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// The last step of every write: flush the temporary file to disk, rename it to its final name
// (unless the render was interrupted meanwhile), flush the folder entry.
void move_into_place(const std::string& tmp, const std::string& path,
                     const std::atomic<bool>* cancel) {
    fsync_path(tmp, false);
    if (cancel && cancel->load()) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(ErrorKind::interrupted, "output \"" + path + "\": not written (interrupted)");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(ErrorKind::output,
                    "output \"" + path + "\": cannot rename into place (" + why + ")");
    }
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    fsync_path(parent.empty() ? "." : parent.string(), true);
}

void write_atomically(const std::string& path, const OIIO::ImageSpec& spec, const void* pixels,
                      OIIO::TypeDesc pixel_type, const std::atomic<bool>* cancel) {
    const std::string tmp = temporary_name(path);
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw Error(ErrorKind::output, "output \"" + path +
                                           "\": no image writer for this format (" +
                                           OIIO::geterror() + ")");
    if (!out->open(tmp, spec))
        throw Error(ErrorKind::output,
                    "output \"" + path + "\": cannot open for writing (" + out->geterror() + ")");
    const bool written = out->write_image(pixel_type, pixels);
    const bool closed = out->close();
    if (!written || !closed) {
        const std::string why = out->geterror();
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(ErrorKind::output, "output \"" + path + "\": write failed (" + why + ")");
    }
    move_into_place(tmp, path, cancel);
}

} // namespace

void write_text_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = temporary_name(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out.flush())
            throw Error(ErrorKind::output, "output \"" + path + "\": cannot be written");
    }
    move_into_place(tmp, path, nullptr);
}

namespace {

OCIO::ConstConfigRcPtr load_config(const std::string& path) {
    try {
        return OCIO::Config::CreateFromFile(path.c_str());
    } catch (const OCIO::Exception& e) {
        throw Error(ErrorKind::scene, "OCIO config \"" + path + "\": " + e.what());
    }
}

} // namespace

OutputKind output_kind(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".exr") return OutputKind::exr;
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff")
        return OutputKind::display;
    throw Error(ErrorKind::scene, "output \"" + path + "\": unsupported extension \"" + ext +
                                      "\" (expected .exr, .png, .jpg, .jpeg, .tif or .tiff)");
}

std::vector<float> display_transform(const Film& film, const ColorSettings& color) {
    OCIO::ConstConfigRcPtr config = load_config(color.ocio_config);
    const char* display =
        color.display.empty() ? config->getDefaultDisplay() : color.display.c_str();
    bool display_known = false;
    for (int i = 0; i < config->getNumDisplays(); ++i)
        display_known = display_known || std::strcmp(config->getDisplay(i), display) == 0;
    if (!display_known)
        throw Error(ErrorKind::scene, "display \"" + std::string(display) +
                                          "\": not in the OCIO config \"" + color.ocio_config +
                                          "\"");
    const char* view = color.view.empty() ? config->getDefaultView(display) : color.view.c_str();
    bool view_known = false;
    for (int i = 0; i < config->getNumViews(display); ++i)
        view_known = view_known || std::strcmp(config->getView(display, i), view) == 0;
    if (!view_known) {
        std::string views;
        for (int i = 0; i < config->getNumViews(display); ++i)
            views += std::string(views.empty() ? "" : ", ") + config->getView(display, i);
        throw Error(ErrorKind::scene, "view \"" + std::string(view) +
                                          "\": not a view of display \"" + display +
                                          "\" (expected one of: " + views + ")");
    }
    std::vector<float> pixels = film.rgb;
    try {
        auto processor = config->getProcessor(OCIO::ROLE_SCENE_LINEAR, display, view,
                                              OCIO::TRANSFORM_DIR_FORWARD);
        OCIO::PackedImageDesc desc(pixels.data(), film.width, film.height, 3);
        processor->getDefaultCPUProcessor()->apply(desc);
    } catch (const OCIO::Exception& e) {
        throw Error(ErrorKind::scene, std::string("OCIO display transform: ") + e.what());
    }
    return pixels;
}

namespace {

// The window's pixels, contiguous.
std::vector<float> crop(const std::vector<float>& rgb, int width, const Region& w) {
    std::vector<float> out(static_cast<std::size_t>(w.width()) * w.height() * 3);
    for (int y = 0; y < w.height(); ++y)
        std::copy_n(&rgb[(static_cast<std::size_t>(y + w.y0) * width + w.x0) * 3],
                    static_cast<std::size_t>(w.width()) * 3,
                    &out[static_cast<std::size_t>(y) * w.width() * 3]);
    return out;
}

} // namespace

void write_image(const Film& film, const std::string& path, const OutputSettings& settings) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
        throw Error(ErrorKind::output,
                    "output \"" + path + "\": folder \"" + parent.string() + "\" does not exist");
    const Region window =
        settings.window.empty() ? Region{0, 0, film.width, film.height} : settings.window;
    const bool whole = window == Region{0, 0, film.width, film.height};

    if (output_kind(path) == OutputKind::exr) {
        OIIO::ImageSpec spec(window.width(), window.height(), 3,
                             settings.half_float ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
        spec.x = window.x0;
        spec.y = window.y0;
        spec.full_x = 0;
        spec.full_y = 0;
        spec.full_width = film.width;
        spec.full_height = film.height;
        spec.attribute("compression", "zip");
        // Rec.709 / sRGB primaries and D65 white: red, green, blue, white as (x, y) pairs.
        const float chromaticities[8] = {0.64f, 0.33f, 0.30f,   0.60f,
                                         0.15f, 0.06f, 0.3127f, 0.3290f};
        spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chromaticities);
        spec.attribute("oiio:ColorSpace", "lin_rec709");
        for (const auto& [key, value] : settings.metadata) spec.attribute("glint:" + key, value);
        // Written only into a finished file: --skip-existing trusts frames that carry it.
        spec.attribute("glint:complete", "1");
        spec.attribute("Software", "glint " GLINT_VERSION_STRING);
        std::vector<float> pixels = whole ? film.rgb : crop(film.rgb, film.width, window);
        if (settings.half_float) {
            // No Inf may reach an output (architecture: numerics): half's largest finite value
            // is 65504 (IEEE 754 binary16), and OpenImageIO converts anything above it to +Inf.
            // Clamp instead; the film itself is finite (the renderer drops non-finite samples).
            constexpr float k_half_max = 65504.0f;
            for (float& v : pixels) v = std::clamp(v, -k_half_max, k_half_max);
        }
        write_atomically(path, spec, pixels.data(), OIIO::TypeDesc::FLOAT, settings.cancel);
        return;
    }

    const std::vector<float> display =
        settings.data ? film.rgb : display_transform(film, settings.color);
    const std::string ext = lower_extension(path);
    const bool sixteen = ext == ".tif" || ext == ".tiff";
    OIIO::ImageSpec spec(window.width(), window.height(), 3,
                         sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    spec.attribute("Software", "glint " GLINT_VERSION_STRING);
    if (ext == ".jpg" || ext == ".jpeg") spec.attribute("CompressionQuality", 95);
    // OpenImageIO quantises the display-referred floats (clamped to [0, 1], rounded to nearest).
    const std::vector<float> pixels = whole ? display : crop(display, film.width, window);
    write_atomically(path, spec, pixels.data(), OIIO::TypeDesc::FLOAT, settings.cancel);
}

} // namespace glint
