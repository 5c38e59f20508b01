// Extreme image shapes and output values through the real CLI, read back with OpenImageIO:
// 1×1 and 16384×16 images have exactly that size and the closed-form pixel values, and no Inf
// reaches a half-float EXR (its largest finite value is 65504).
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;
namespace fs = std::filesystem;

namespace {

// Orthographic camera with view height 2 over a red, ambient-only unit sphere at the origin on
// a background of 0.25: a pixel centre (x, y) in view units is red iff x² + y² < 1.
std::string disc_scene(int width, int height) {
    return "glint: 1\nimage: {resolution: [" + std::to_string(width) + ", " +
           std::to_string(height) +
           "]}\ncamera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "background: 0.25\n"
           "materials: {red: {type: hall, color: [1, 0, 0]}}\n"
           "integrator: {type: whitted, ambient: 1}\n"
           "shapes: [{type: sphere, radius: 1, material: red}]\n";
}

} // namespace

TEST(ImageSize, OneByOneIsTheCentreRay) {
    const fs::path dir = work_dir("one_by_one");
    write_file(dir / "s.yaml", disc_scene(1, 1));
    const std::string exr = (dir / "one.exr").string();
    const CliResult r = run_glint("render " + (dir / "s.yaml").string() + " -o " + exr, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    OIIO::ImageSpec spec;
    const std::vector<float> px = read_image(exr, spec);
    EXPECT_EQ(spec.width, 1);
    EXPECT_EQ(spec.height, 1);
    EXPECT_EQ(spec.full_width, 1);
    EXPECT_EQ(spec.full_height, 1);
    ASSERT_EQ(spec.nchannels, 4); // R, G, B and the coverage A (docs/aovs.md)
    EXPECT_EQ(spec.channelnames[3], "A");
    EXPECT_EQ(px, (std::vector<float>{1.0f, 0.0f, 0.0f}));
}

TEST(ImageSize, VeryWideImageHasExactSizeAndTheAnalyticDisc) {
    // 16384×16: aspect 1024, so the view is 2048 wide; the disc covers the columns whose centre
    // lies within √(1 − y²) of the middle: x_view = 2048·((c + 0.5)/16384 − 0.5).
    const int w = 16384, h = 16;
    const fs::path dir = work_dir("wide");
    write_file(dir / "s.yaml", disc_scene(w, h));
    const std::string exr = (dir / "wide.exr").string();
    const CliResult r =
        run_glint("render " + (dir / "s.yaml").string() + " --threads 2 -o " + exr, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    OIIO::ImageSpec spec;
    const std::vector<float> px = read_image(exr, spec);
    ASSERT_EQ(spec.width, w);
    ASSERT_EQ(spec.height, h);
    ASSERT_EQ(px.size(), std::size_t(w) * h * 3);
    int red = 0, wrong = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double vx = 2048.0 * ((x + 0.5) / w - 0.5), vy = 2.0 * (0.5 - (y + 0.5) / h);
            const bool inside = vx * vx + vy * vy < 1.0;
            const float* p = &px[(std::size_t(y) * w + x) * 3];
            const bool ok = inside ? (p[0] == 1.0f && p[1] == 0.0f && p[2] == 0.0f)
                                   : (p[0] == 0.25f && p[1] == 0.25f && p[2] == 0.25f);
            red += inside;
            wrong += !ok;
        }
    EXPECT_EQ(wrong, 0);
    // Rows at |y| = 1/16, 3/16, ..., 15/16 cover 2√(1 − y²)·8 columns each, ~ 200 in all.
    EXPECT_GT(red, 150);
    EXPECT_LT(red, 260);
}

TEST(ImageSize, HalfFloatExrClampsToTheLargestFiniteHalf) {
    // A background above half's range used to be written as +Inf by --half.
    const fs::path dir = work_dir("half_max");
    write_file(dir / "s.yaml", "glint: 1\nimage: {resolution: [2, 1]}\n"
                               "background: [1e5, 65504, 1e18]\n");
    const std::string half = (dir / "half.exr").string(), full = (dir / "full.exr").string();
    ASSERT_EQ(
        run_glint("render " + (dir / "s.yaml").string() + " --half -o " + half, dir).exit_code, 0);
    ASSERT_EQ(run_glint("render " + (dir / "s.yaml").string() + " -o " + full, dir).exit_code, 0);
    OIIO::ImageSpec spec;
    const std::vector<float> h = read_image(half, spec);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(h, (std::vector<float>{65504, 65504, 65504, 65504, 65504, 65504}));
    const std::vector<float> f = read_image(full, spec);
    EXPECT_EQ(f, (std::vector<float>{1e5f, 65504, 1e18f, 1e5f, 65504, 1e18f}));
}
