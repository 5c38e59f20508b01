#include "glint/image/output.h"

#include "glint/core/error.h"
#include "glint/image/exr_file.h"
#include "image/oiio/oiio_module.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace OCIO = OCIO_NAMESPACE;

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

// Writes a file through `write` (given the temporary name), then moves it into place; a
// failed write leaves nothing behind.
template <typename Write>
void write_atomically(const std::string& path, const std::atomic<bool>* cancel, Write&& write) {
    const std::string tmp = temporary_name(path);
    try {
        write(tmp);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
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
        ExrWriteSettings exr;
        exr.half_float = settings.half_float;
        exr.threads = settings.threads;
        exr.window = window;
        for (const auto& [key, value] : settings.metadata) exr.attributes["glint:" + key] = value;
        // Written only into a finished file: --skip-existing trusts frames that carry it.
        exr.attributes["glint:complete"] = "1";
        exr.attributes["Software"] = "glint " GLINT_VERSION_STRING;
        // OpenImageIO's name for the colour space of the samples, read by OIIO-based tools.
        exr.attributes["oiio:ColorSpace"] = "Linear";
        write_atomically(path, settings.cancel,
                         [&](const std::string& tmp) { write_exr_file(tmp, film, exr); });
        return;
    }

    const std::vector<float> display =
        settings.data ? film.rgb : display_transform(film, settings.color);
    const std::string ext = lower_extension(path);
    const bool sixteen = ext == ".tif" || ext == ".tiff";
    const int jpeg_quality = ext == ".jpg" || ext == ".jpeg" ? 95 : 0;
    const std::vector<float> pixels = whole ? display : crop(display, film.width, window);
    const oiio_module::Functions& oiio = oiio_functions();
    write_atomically(path, settings.cancel, [&](const std::string& tmp) {
        const std::string why =
            oiio.write_display(tmp, path, window.width(), window.height(), pixels.data(), sixteen,
                               jpeg_quality, {{"Software", "glint " GLINT_VERSION_STRING}});
        if (!why.empty()) throw Error(ErrorKind::output, "output \"" + path + "\": " + why);
    });
}

} // namespace glint
