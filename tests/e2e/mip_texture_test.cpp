// The image texture's MIP-mapped file (image/oiio/mip_texture.h): its levels in closed form (each
// pixel of an even-sized level's successor is the mean of its 2 x 2 block), the attributes the
// TextureSystem and the cache's key check read, and a stop seen within the write (issue 17: the
// make_texture it replaces could not be stopped once it had begun).
#include "image/oiio/mip_texture.h"

#include "glint/core/error.h"

#include "scratch_dir.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>

using namespace glint;
namespace OIIO = OIIO_NAMESPACE;
namespace fs = std::filesystem;

namespace {

float sample(int x, int y, int c) {
    return static_cast<float>(x * 7 + y * 13 + c) * 0.125f;
}

OIIO::ImageBuf ramp(int width, int height) {
    OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float rgb[3] = {sample(x, y, 0), sample(x, y, 1), sample(x, y, 2)};
            image.setpixel(x, y, rgb);
        }
    return image;
}

// Every MIP level of `path`: its size and pixels (float RGB).
struct Level {
    int width = 0, height = 0;
    std::vector<float> pixels;
    float at(int x, int y, int c) const { return pixels[(std::size_t(y) * width + x) * 3 + c]; }
};

std::vector<Level> levels_of(const fs::path& path, OIIO::ImageSpec* first_spec = nullptr) {
    std::vector<Level> levels;
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return levels;
    if (first_spec) *first_spec = in->spec();
    for (int m = 0; in->seek_subimage(0, m); ++m) {
        Level level;
        level.width = in->spec().width;
        level.height = in->spec().height;
        level.pixels.resize(std::size_t(level.width) * level.height * 3);
        EXPECT_TRUE(in->read_image(0, m, 0, 3, OIIO::TypeDesc::FLOAT, level.pixels.data()));
        levels.push_back(std::move(level));
    }
    return levels;
}

} // namespace

TEST(MipTexture, EachLevelIsTheBoxFilteredHalfOfTheOneAbove) {
    const fs::path dir = test::scratch_dir("glint_mip_", "levels");
    const fs::path file = dir / "t.exr";
    OIIO::ImageBuf image = ramp(8, 4);
    image.specmod().attribute("glint:texture_key", "abc");
    image.specmod().attribute("Software", "not carried");
    ASSERT_EQ(write_mip_texture(image, file.string(), StopToken()), "");

    OIIO::ImageSpec spec;
    const std::vector<Level> levels = levels_of(file, &spec);
    // 8x4, 4x2, 2x1, 1x1: OpenEXR's rounded-down MIP levels.
    ASSERT_EQ(levels.size(), 4u);
    const int sizes[4][2] = {{8, 4}, {4, 2}, {2, 1}, {1, 1}};
    for (int m = 0; m < 4; ++m) {
        EXPECT_EQ(levels[m].width, sizes[m][0]) << m;
        EXPECT_EQ(levels[m].height, sizes[m][1]) << m;
    }
    // Level 0 exactly; each later level the mean of the 2 x 2 block above it. The ramp is
    // linear, so the mean of a block is the ramp at the block's centre, and so is the mean of
    // means: every level holds the ramp at the centre of its pixels' footprints in level 0.
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) EXPECT_EQ(levels[0].at(x, y, c), sample(x, y, c));
    for (int m = 1; m < 4; ++m) {
        const double scale = static_cast<double>(1 << m);
        for (int y = 0; y < levels[m].height; ++y)
            for (int x = 0; x < levels[m].width; ++x)
                for (int c = 0; c < 3; ++c) {
                    // The centre of the footprint of pixel (x, y) of level m in level 0, in
                    // level-0 pixel units: [x·2^m, (x+1)·2^m] cut to the image (a level of
                    // size 1 covers the whole extent above it: 1x1 from 2x1 keeps all 4 rows).
                    const double cx = (x * scale + std::min((x + 1) * scale, 8.0)) / 2 - 0.5;
                    const double cy = (y * scale + std::min((y + 1) * scale, 4.0)) / 2 - 0.5;
                    const double expect = (cx * 7 + cy * 13 + c) * 0.125;
                    EXPECT_NEAR(levels[m].at(x, y, c), expect, 1e-5) << m << " " << x << "," << y;
                }
    }
    // What the TextureSystem and the cache's key check read.
    EXPECT_EQ(spec.tile_width, 64);
    EXPECT_EQ(spec.tile_height, 64);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(spec.get_string_attribute("textureformat"), "Plain Texture");
    EXPECT_EQ(spec.get_string_attribute("wrapmodes"), "black,black");
    EXPECT_FLOAT_EQ(spec.get_float_attribute("fovcot"), 2.0f);
    EXPECT_EQ(spec.get_string_attribute("glint:texture_key"), "abc");
    EXPECT_EQ(spec.get_string_attribute("Software"), "");
    fs::remove_all(dir);
}

TEST(MipTexture, OddSizesRoundDownToOnePixel) {
    const fs::path dir = test::scratch_dir("glint_mip_", "odd");
    const fs::path file = dir / "t.exr";
    ASSERT_EQ(write_mip_texture(ramp(5, 3), file.string(), StopToken()), "");
    const std::vector<Level> levels = levels_of(file);
    ASSERT_EQ(levels.size(), 3u); // 5x3, 2x1, 1x1
    EXPECT_EQ(levels[1].width, 2);
    EXPECT_EQ(levels[1].height, 1);
    EXPECT_EQ(levels[2].width, 1);
    EXPECT_EQ(levels[2].height, 1);
    fs::remove_all(dir);
}

// A stop requested while level 0 is written is seen before its next band: no band is written
// after the one during which the stop came, and the call throws Error(interrupted).
TEST(MipTexture, AStopIsSeenBeforeTheNextBand) {
    const fs::path dir = test::scratch_dir("glint_mip_", "stop");
    const fs::path file = dir / "t.exr";
    std::atomic<bool> cancel{false};
    std::atomic<int> limit{0};
    const StopToken stop(cancel, limit, 0);
    int bands = 0;
    const auto after_band = [&](int level, int rows) {
        ++bands;
        EXPECT_EQ(level, 0);
        EXPECT_EQ(rows, k_mip_band_rows);
        cancel = true; // after the first band of level 0
    };
    // Four bands in level 0.
    const OIIO::ImageBuf image = ramp(16, 4 * k_mip_band_rows);
    try {
        (void)write_mip_texture(image, file.string(), stop, after_band);
        FAIL() << "no stop";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::interrupted);
    }
    EXPECT_EQ(bands, 1);
    fs::remove_all(dir);
}
