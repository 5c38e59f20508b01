// glint_oiio.so: OpenImageIO reads and writes of display-referred and foreign images (see
// oiio_module.h for why this is a separately loaded module).
#include "oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

namespace {

using glint::oiio_module::ImagePixels;

std::string encode_display(const std::string& format_path, int width, int height, const float* rgb,
                           bool sixteen, int jpeg_quality,
                           const std::map<std::string, std::string>& attributes,
                           std::vector<unsigned char>& bytes) {
    auto out = OIIO::ImageOutput::create(format_path);
    if (!out) return "no image writer for this format (" + OIIO::geterror() + ")";
    // Into memory (OpenImageIO's IOProxy): no file I/O happens inside OpenImageIO or its codecs,
    // whose write errors are lost (libpng) or end the process (libjpeg's default error manager,
    // which OpenImageIO 2.4's JPEG writer keeps, calls exit(1)); the caller writes the bytes and
    // checks every write.
    if (!out->supports("ioproxy")) return "this format cannot be encoded in memory";
    OIIO::Filesystem::IOVecOutput memory(bytes);
    OIIO::Filesystem::IOProxy* proxy = &memory;
    OIIO::ImageSpec spec(width, height, 3,
                         sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    for (const auto& [key, value] : attributes) spec.attribute(key, value);
    if (jpeg_quality > 0) spec.attribute("CompressionQuality", jpeg_quality);
    if (!out->open(format_path, spec)) return "cannot encode (" + out->geterror() + ")";
    // OpenImageIO quantises the floats: clamped to [0, 1], rounded to nearest.
    const bool written = out->write_image(OIIO::TypeDesc::FLOAT, rgb);
    const bool closed = out->close();
    if (!written || !closed) return "cannot encode (" + out->geterror() + ")";
    if (const std::string warning = out->geterror(); !warning.empty()) {
        // OpenImageIO 2.4's TIFF writer reports "failed TIFFWriteCustomDirectory() of the Exif
        // data" through an IOProxy, yet succeeds and the image is whole. Accept such bytes only
        // when they decode back in full to the size written.
        OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
        auto in = OIIO::ImageInput::open(format_path, nullptr, &reader);
        std::vector<float> back(static_cast<std::size_t>(width) * height * 3);
        if (!in || in->spec().width != width || in->spec().height != height ||
            !in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, back.data()))
            return "cannot encode (" + warning + ")";
    }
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

std::string read_header(const std::string& path, glint::oiio_module::ImageHeader& out) {
    // The calls of plugins/texture/image.cpp's linear_texture(), up to its pixel limit.
    OIIO::ImageBuf input(path);
    if (!input.init_spec(path, 0, 0)) return input.geterror();
    const OIIO::ImageSpec& spec = input.spec();
    out.width = spec.width;
    out.height = spec.height;
    out.depth = spec.depth;
    return "";
}

constexpr glint::oiio_module::Functions k_functions{glint::oiio_module::k_abi_version,
                                                    encode_display, read, read_header};

} // namespace

extern "C" __attribute__((visibility("default"))) const glint::oiio_module::Functions*
glint_oiio_module() {
    // OpenImageIO prints "OIIO DEBUG: ..." lines on stderr when its global "debug" attribute is
    // non-zero, its default in builds without NDEBUG (OpenImageIO PR #1251), e.g. for every
    // rational attribute of an EXR it reads (issue #1790), and they leaked into glint's log.
    // Off, unless asked for with OpenImageIO's own OPENIMAGEIO_DEBUG variable.
    if (!std::getenv("OPENIMAGEIO_DEBUG")) OIIO::attribute("debug", 0);
    return &k_functions;
}
