#pragma once
// Image textures for tests of the texture path (trusted inputs, the texture cache): a PNG of one
// colour, the linear colour the shipped OCIO config makes of it, and the text of the warning a
// render gives when it cannot use the cache. One copy for every test that needs them.
#include <gtest/gtest.h>

#include "glint/core/color.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

namespace glint::test {

// A 2x2 PNG of one sRGB colour.
inline void write_png(const std::filesystem::path& path, unsigned char r, unsigned char g,
                      unsigned char b) {
    namespace OIIO = OIIO_NAMESPACE;
    const unsigned char texels[4][3] = {{r, g, b}, {r, g, b}, {r, g, b}, {r, g, b}};
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, texels));
    out->close();
}

// The texel's sRGB colour decoded by the shipped OCIO config: what a surface textured by it
// shows under a light of intensity 1 with kd 1.
inline Color linear_of(unsigned char r, unsigned char g, unsigned char b) {
    namespace OCIO = OCIO_NAMESPACE;
    auto config = OCIO::Config::CreateFromFile(GLINT_OCIO_CONFIG);
    auto to_linear = config->getProcessor("srgb_texture", "scene_linear")->getDefaultCPUProcessor();
    float rgb[3] = {r / 255.0f, g / 255.0f, b / 255.0f};
    to_linear->applyRGB(rgb);
    return Color(rgb[0], rgb[1], rgb[2]);
}

// The end of the one warning of a render that cannot use the texture cache.
inline const std::string k_for_this_render =
    "; image textures are converted for this render only (README, \"Texture cache\")";

} // namespace glint::test
