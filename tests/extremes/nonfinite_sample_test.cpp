// No NaN or Inf ever reaches an output (architecture: numerics): a test-only integrator
// (tests/plugins/nan_integrator.cpp, loaded from build/test-plugins through GLINT_PLUGIN_PATH)
// returns NaN or +Inf for the camera rays starting at x >= 1, which with this orthographic
// camera are exactly pixel columns 6 and 7 of an 8×4 image, for any sample position: a sample
// at image position px starts at x = px/2 − 2, and column 6 begins at px = 6, x = 1. The renderer
// must count 8 samples, name pixel (6, 0) as the first, keep them out of the image (those pixels
// are 0, the rest 0.5), and the CLI must warn — or, with --fail-on-nan, exit 1 and write nothing.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;
namespace fs = std::filesystem;

namespace {

std::string scene(const std::string& value, int spp = 1) {
    return "glint: 1\nimage: {resolution: [8, 4], spp: " + std::to_string(spp) +
           "}\n"
           "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "integrator: {type: nan_integrator, threshold: 1, value: " +
           value + "}\n";
}

RenderResult render_with_test_plugins(const std::string& yaml) {
    PluginRegistry registry({GLINT_TEST_PLUGIN_DIR, GLINT_PLUGIN_DIR});
    const SceneDesc desc = validate_scene(*parse_yaml_text(yaml, "nan.yaml"), registry);
    auto rs = build_render_scene(desc, registry, AccelOptions{});
    RenderOptions options;
    options.tile_size = 3; // several tiles, so the first pixel is merged across tiles
    return render(*rs, options);
}

const std::string k_env = std::string("GLINT_PLUGIN_PATH=") + GLINT_TEST_PLUGIN_DIR + " ";

// The files in `dir` other than the scene and the captured stderr.
std::vector<std::string> outputs_in(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name != "nan.yaml" && name != "stderr.txt" && name != "stdout.txt") out.push_back(name);
    }
    return out;
}

} // namespace

TEST(NonFiniteSamples, AreCountedWithTheirFirstPixelAndKeptOutOfTheImage) {
    for (const std::string value : {"nan", "inf"}) {
        const RenderResult r = render_with_test_plugins(scene(value));
        EXPECT_EQ(r.stats.nonfinite_samples, 8u) << value;
        EXPECT_EQ(r.stats.first_nonfinite_x, 6);
        EXPECT_EQ(r.stats.first_nonfinite_y, 0);
        EXPECT_EQ(nonfinite_values(r.film), 0u);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 8; ++x)
                EXPECT_EQ(r.film.pixel(x, y)[0], x >= 6 ? 0.0f : 0.5f) << x << "," << y;
    }
}

TEST(NonFiniteSamples, CliWarnsWithTheCountAndPixelAndWritesAFiniteImage) {
    const fs::path dir = work_dir("nan_warn");
    write_file(dir / "nan.yaml", scene("nan"));
    const std::string exr = (dir / "out.exr").string();
    const CliResult r =
        run_glint("render " + (dir / "nan.yaml").string() + " -o " + exr, dir, k_env);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("glint: warning: 8 non-finite samples discarded, first at pixel (6, 0)\n"),
              std::string::npos)
        << r.err;
    OIIO::ImageSpec spec;
    const std::vector<float> px = read_image(exr, spec);
    ASSERT_EQ(px.size(), 8u * 4u * 3u);
    for (std::size_t i = 0; i < px.size(); ++i) {
        const int x = static_cast<int>((i / 3) % 8);
        EXPECT_EQ(px[i], x >= 6 ? 0.0f : 0.5f) << i;
    }
}

TEST(NonFiniteSamples, FailOnNanExitsOneAndWritesNothing) {
    const fs::path dir = work_dir("nan_fail");
    write_file(dir / "nan.yaml", scene("inf", 4));
    const CliResult r =
        run_glint("render " + (dir / "nan.yaml").string() + " --fail-on-nan -o " +
                      (dir / "out.exr").string() + " -o " + (dir / "out.png").string() +
                      " --stats " + (dir / "stats.json").string(),
                  dir, k_env);
    EXPECT_EQ(r.exit_code, 1);
    // 4 samples in each of the 8 pixels of columns 6 and 7.
    EXPECT_NE(r.err.find("\nerror: 32 non-finite samples discarded, first at pixel (6, 0); "
                         "--fail-on-nan: no output written (reproduce one with --pixel 6,0)\n"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(outputs_in(dir), std::vector<std::string>{}); // no image, no temporary, no stats
}

TEST(NonFiniteSamples, FailOnNanPassesACleanRender) {
    const fs::path dir = work_dir("nan_clean");
    write_file(dir / "nan.yaml", scene("nan"));
    const CliResult r = run_glint("render " + (dir / "nan.yaml").string() +
                                      " --fail-on-nan --set integrator.threshold=100 -o " +
                                      (dir / "out.exr").string(),
                                  dir, k_env);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("non-finite"), std::string::npos) << r.err;
    EXPECT_EQ(outputs_in(dir), std::vector<std::string>{"out.exr"});
}

TEST(NonFiniteSamples, PixelModeReportsAndFails) {
    const fs::path dir = work_dir("nan_pixel");
    write_file(dir / "nan.yaml", scene("nan", 2));
    const CliResult warn =
        run_glint("render " + (dir / "nan.yaml").string() + " --pixel 7,3", dir, k_env);
    EXPECT_EQ(warn.exit_code, 0);
    // The test integrator has no camera_radiance: the default one spends an occlusion query
    // per sample on coverage alpha, which the scene counts as a shadow ray (docs/aovs.md).
    EXPECT_EQ(warn.out, "pixel 7,3: 0 0 0 (2 camera, 2 shadow, 0 secondary rays)\n");
    EXPECT_NE(warn.err.find("2 non-finite samples discarded, first at pixel (7, 3)"),
              std::string::npos)
        << warn.err;
    const CliResult fail = run_glint(
        "render " + (dir / "nan.yaml").string() + " --pixel 7,3 --fail-on-nan", dir, k_env);
    EXPECT_EQ(fail.exit_code, 1);
    EXPECT_NE(fail.err.find("\nerror: 2 non-finite samples discarded, first at pixel (7, 3); "
                            "--fail-on-nan\n"),
              std::string::npos)
        << fail.err;
}

TEST(NonFiniteSamples, FiniteGuardSurvivesTheReleaseFlags) {
    // numerics.md §7 case 25: under -ffast-math GCC folds isfinite(NaN) to true and the
    // renderer's guard would vanish. This file is built with the same flags as the library.
#ifdef __FAST_MATH__
    FAIL() << "built with -ffast-math: the non-finite guards are compiled away";
#endif
    volatile float zero = 0.0f; // not folded at compile time
    const float nan = zero / zero, inf = 1.0f / zero;
    EXPECT_FALSE(Color(nan, 0.0f, 0.0f).is_finite());
    EXPECT_FALSE(Color(0.0f, inf, 0.0f).is_finite());
    EXPECT_FALSE(Color(0.0f, 0.0f, -inf).is_finite());
    EXPECT_TRUE(Color(3.4e38f, 0.0f, 1e-38f).is_finite());
}
