#include "glint/image/output.h"

#include "glint/core/error.h"
#include "glint/image/aov.h"
#include "glint/image/colour_config.h"
#include "glint/image/cryptomatte.h"
#include "glint/image/exr_file.h"
#include "image/oiio/oiio_module.h"
#include "image/temporary_file.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

void write_text_atomically(const std::string& path, const std::string& text) {
    TemporaryFile tmp(path);
    tmp.write_all(text.data(), text.size());
    tmp.commit();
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
    const ColourConfig colours(color.ocio_config);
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
    if (!color.look.empty() && !config->getLook(color.look.c_str())) {
        const std::string looks = colours.look_names();
        throw Error(
            ErrorKind::scene,
            "look \"" + color.look + "\": not in the OCIO config \"" + color.ocio_config + "\" (" +
                (looks.empty() ? std::string("it has no looks") : "expected one of: " + looks) +
                ")");
    }
    if (!std::isfinite(color.exposure) || std::abs(color.exposure) > 64.0)
        throw Error(ErrorKind::scene, "exposure " + std::to_string(color.exposure) +
                                          ": out of range (expected stops in [-64, 64])");
    std::vector<float> pixels = film.rgb;
    // Exposure in stops: a factor 2^stops on scene-linear values (exact for whole stops).
    if (color.exposure != 0.0) {
        const float gain = static_cast<float>(std::exp2(color.exposure));
        for (float& v : pixels) v *= gain;
    }
    try {
        // The look first, in the rendering space (OCIO LookTransform, which goes through each
        // look's process space), then the view: a look added by hand applies to every view,
        // also a data view such as Raw, which the DisplayViewTransform itself leaves alone.
        const char* rendering = colours.rendering_space().c_str();
        auto group = OCIO::GroupTransform::Create();
        if (!color.look.empty()) {
            auto look = OCIO::LookTransform::Create();
            look->setSrc(rendering);
            look->setDst(rendering);
            look->setLooks(color.look.c_str());
            group->appendTransform(look);
        }
        auto display_view = OCIO::DisplayViewTransform::Create();
        display_view->setSrc(rendering);
        display_view->setDisplay(display);
        display_view->setView(view);
        group->appendTransform(display_view);
        auto processor = config->getProcessor(group);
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

namespace {

// The layer's name: its first channel's up to the last '.' ("N" of "N.X"), a cryptomatte type's
// without the rank digits ("CryptoObject" of "CryptoObject00.R", one file for all its ranks).
std::string layer_name(const FilmLayer& layer) {
    const std::string& first = layer.channels.front();
    const std::string name = first.substr(0, first.rfind('.'));
    return is_cryptomatte_channel(first) ? name.substr(0, name.size() - 2) : name;
}

} // namespace

std::string aov_file_path(const std::string& path, const FilmLayer& layer) {
    const std::string name = layer_name(layer);
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "." + name + p.extension().string())).string();
}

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
        exr.compression = settings.compression;
        exr.alpha = settings.alpha;
        exr.threads = settings.threads;
        exr.window = window;
        exr.standard = settings.standard;
        for (const auto& [key, value] : settings.metadata) exr.attributes["glint:" + key] = value;
        // --skip-existing and glint merge trust a frame that carries "complete"; a checkpoint
        // is marked as one instead and is never taken for a finished frame.
        exr.attributes[settings.checkpoint ? "glint:checkpoint" : "glint:complete"] = "1";
        exr.attributes["Software"] = "glint " GLINT_VERSION_STRING;
        // OpenImageIO's name for the colour space of the samples, read by OIIO-based tools:
        // the config's rendering space, with its primaries (docs/colour.md "EXR"). Without a
        // config file, glint's own default (linear Rec.709, the chromaticities' default).
        exr.attributes["oiio:ColorSpace"] = "Linear";
        if (!settings.color.ocio_config.empty() &&
            std::filesystem::exists(settings.color.ocio_config)) {
            const ColourConfig colours(settings.color.ocio_config);
            exr.attributes["oiio:ColorSpace"] = colours.rendering_space();
            const auto c = colours.chromaticities();
            if (c)
                exr.chromaticities = *c;
            else
                exr.chromaticities.reset();
        }
        if (settings.aov_files && !film.layers.empty()) {
            const ExrWriteSettings plain = exr;
            Film beauty = film;
            beauty.layers.clear();
            TemporaryFile tmp(path);
            write_exr_file(tmp.fd(), path, beauty, exr);
            tmp.commit();
            for (const FilmLayer& layer : film.layers) {
                Film one;
                one.width = film.width;
                one.height = film.height;
                one.layers.push_back(layer);
                const std::string file = aov_file_path(path, layer);
                ExrWriteSettings with = plain;
                const std::string prefix =
                    "cryptomatte/" + cryptomatte_key(layer_name(layer)) + "/";
                for (const auto& [key, value] : settings.attributes)
                    if (is_cryptomatte_channel(layer.channels.front()) && key.starts_with(prefix))
                        with.attributes[key] = value;
                TemporaryFile aov(file);
                write_exr_file(aov.fd(), file, one, with);
                aov.commit();
            }
            return;
        }
        for (const auto& [key, value] : settings.attributes) exr.attributes[key] = value;
        TemporaryFile tmp(path);
        write_exr_file(tmp.fd(), path, film, exr);
        tmp.commit();
        return;
    }

    const std::string ext = lower_extension(path);
    const bool jpeg = ext == ".jpg" || ext == ".jpeg";
    // libjpeg's limit (JPEG_MAX_DIMENSION); past it libjpeg would end the process.
    constexpr int k_jpeg_max_side = 65500;
    if (jpeg && (window.width() > k_jpeg_max_side || window.height() > k_jpeg_max_side))
        throw Error(ErrorKind::output,
                    "output \"" + path + "\": " + std::to_string(window.width()) + "x" +
                        std::to_string(window.height()) +
                        " is too large for JPEG (expected at most 65500 pixels a side)");
    const std::vector<float> display =
        settings.data ? film.rgb : display_transform(film, settings.color);
    const bool sixteen = ext == ".tif" || ext == ".tiff";
    const int jpeg_quality = jpeg ? 95 : 0;
    const std::vector<float> pixels = whole ? display : crop(display, film.width, window);
    const oiio_module::Functions& oiio = oiio_functions();
    std::vector<unsigned char> bytes;
    const std::string why =
        oiio.encode_display(path, window.width(), window.height(), pixels.data(), sixteen,
                            jpeg_quality, {{"Software", "glint " GLINT_VERSION_STRING}}, bytes);
    if (!why.empty()) throw Error(ErrorKind::output, "output \"" + path + "\": " + why);
    TemporaryFile tmp(path);
    tmp.write_all(bytes.data(), bytes.size());
    tmp.commit();
}

} // namespace glint
