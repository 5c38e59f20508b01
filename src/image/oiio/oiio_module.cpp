// glint_oiio.so: OpenImageIO reads and writes of display-referred and foreign images (see
// oiio_module.h for why this is a separately loaded module).
#include "oiio_module.h"

#include <OpenImageIO/imageio.h>

namespace OIIO = OIIO_NAMESPACE;

namespace {

using glint::oiio_module::ImagePixels;

std::string write_display(const std::string& file, const std::string& format_path, int width,
                          int height, const float* rgb, bool sixteen, int jpeg_quality,
                          const std::map<std::string, std::string>& attributes) {
    auto out = OIIO::ImageOutput::create(format_path);
    if (!out) return "no image writer for this format (" + OIIO::geterror() + ")";
    OIIO::ImageSpec spec(width, height, 3,
                         sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    for (const auto& [key, value] : attributes) spec.attribute(key, value);
    if (jpeg_quality > 0) spec.attribute("CompressionQuality", jpeg_quality);
    if (!out->open(file, spec)) return "cannot open for writing (" + out->geterror() + ")";
    // OpenImageIO quantises the floats: clamped to [0, 1], rounded to nearest.
    const bool written = out->write_image(OIIO::TypeDesc::FLOAT, rgb);
    const bool closed = out->close();
    if (!written || !closed) return "write failed (" + out->geterror() + ")";
    return "";
}

bool declared_linear(const OIIO::ImageSpec& spec) {
    const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    if (cs == "linear" || cs == "Linear" || cs == "scene_linear") return true;
    return spec.get_float_attribute("oiio:Gamma", 0.0f) == 1.0f;
}

std::string read(const std::string& path, ImagePixels& out) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    out.width = spec.width;
    out.height = spec.height;
    out.channels = spec.nchannels;
    out.floating_point = spec.format.is_floating_point();
    out.declared_linear = declared_linear(spec);
    out.pixels.assign(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels, 0.0f);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.pixels.data()))
        return in->geterror();
    return "";
}

constexpr glint::oiio_module::Functions k_functions{glint::oiio_module::k_abi_version,
                                                    write_display, read};

} // namespace

extern "C" __attribute__((visibility("default"))) const glint::oiio_module::Functions*
glint_oiio_module() {
    return &k_functions;
}
