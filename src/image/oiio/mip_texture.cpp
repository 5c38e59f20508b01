#include "image/oiio/mip_texture.h"

#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

namespace glint {
namespace {

constexpr int k_tile = 64;    // make_texture's default tile size
constexpr int k_channels = 3; // the image texture converts to RGB

// The spec of one MIP level: tiled float RGB, ZIP, the texture attributes TextureSystem reads,
// and the caller's own attributes (glint:...), which every level carries as make_texture's do.
OIIO::ImageSpec level_spec(const OIIO::ImageSpec& source, int width, int height) {
    OIIO::ImageSpec spec(width, height, k_channels, OIIO::TypeDesc::FLOAT);
    spec.tile_width = k_tile;
    spec.tile_height = k_tile;
    spec.tile_depth = 1;
    spec.attribute("compression", "zip");
    // OpenImageIO's OpenEXR writer makes a MIP-mapped file (levels rounded down, so each level is
    // floor(size / 2^k), at least 1) for a tiled "Plain Texture"; levelmode 1 says so explicitly
    // (OpenEXR's MIPMAP_LEVELS).
    spec.attribute("textureformat", "Plain Texture");
    spec.attribute("openexr:levelmode", 1);
    spec.attribute("wrapmodes", "black,black");
    spec.attribute("fovcot", static_cast<float>(source.width) / static_cast<float>(source.height));
    for (const OIIO::ParamValue& p : source.extra_attribs)
        if (p.name().string().rfind("glint:", 0) == 0) spec.extra_attribs.push_back(p);
    return spec;
}

} // namespace

std::string write_mip_texture(const OIIO::ImageBuf& image, const std::string& path,
                              const StopToken& stop, const MipBandWritten& after_band) {
    const OIIO::ImageSpec& source = image.spec();
    if (source.nchannels != k_channels || source.width < 1 || source.height < 1)
        return "expected a non-empty 3-channel image";
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return OIIO::geterror();
    if (!out->supports("mipmap") || !out->supports("tiles"))
        return "the format of \"" + path + "\" cannot hold a MIP-mapped texture";

    // Level 0 is `image` itself; each later one is filtered from the one before, band by band,
    // then written band by band, so a stop waits for one band at most.
    OIIO::ImageBuf level;
    const OIIO::ImageBuf* current = &image;
    std::vector<float> band;
    for (int index = 0;; ++index) {
        const int width = current->spec().width, height = current->spec().height;
        const OIIO::ImageSpec spec = level_spec(source, width, height);
        if (!out->open(path, spec,
                       index == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendMIPLevel))
            return out->geterror();
        for (int y = 0; y < height; y += k_mip_band_rows) {
            stop.check();
            const int end = std::min(height, y + k_mip_band_rows);
            const OIIO::ROI rows(0, width, y, end, 0, 1, 0, k_channels);
            band.resize(static_cast<std::size_t>(width) * (end - y) * k_channels);
            if (!current->get_pixels(rows, OIIO::TypeDesc::FLOAT, band.data()))
                return current->geterror();
            if (!out->write_tiles(0, width, y, end, 0, 1, OIIO::TypeDesc::FLOAT, band.data()))
                return out->geterror();
            if (after_band) after_band(index, end);
        }
        if (width == 1 && height == 1) break;
        // The next level: half the size, rounded down (as OpenEXR's ROUND_DOWN levels), each
        // pixel the box-filtered average of the pixels it covers (a 2 x 2 block when the size
        // is even: ImageBufAlgo::resize scales the box's width of one output pixel to the input).
        OIIO::ImageBuf next(OIIO::ImageSpec(std::max(1, width / 2), std::max(1, height / 2),
                                            k_channels, OIIO::TypeDesc::FLOAT));
        const int next_width = next.spec().width, next_height = next.spec().height;
        for (int y = 0; y < next_height; y += k_mip_band_rows) {
            stop.check();
            const int end = std::min(next_height, y + k_mip_band_rows);
            if (!OIIO::ImageBufAlgo::resize(next, *current, "box", 0.0f,
                                            OIIO::ROI(0, next_width, y, end, 0, 1, 0, k_channels)))
                return next.geterror();
        }
        level = std::move(next);
        current = &level;
    }
    stop.check();
    if (!out->close()) return out->geterror();
    return "";
}

} // namespace glint
