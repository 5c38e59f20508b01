// Output files through the real CLI: EXR is scene-linear with its header, the PNG is exactly the
// OCIO display transform of the EXR, failed writes leave no file, exit codes are as documented.
#include "glint/image/output.h"

#include "run_glint.h"
#include "scratch_dir.h"
#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";

int run(const std::string& args) {
    const fs::path err = test::unread_stderr_file();
    const std::string cmd = std::string(GLINT_BINARY) + " " + args + " 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    test::show_sanitizer_report(args, err);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_dir(const std::string& name) {
    return test::scratch_dir("glint_test_", name);
}

std::vector<float> read_pixels(const std::string& path, OIIO::ImageSpec& spec,
                               OIIO::TypeDesc type) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    spec = in->spec();
    // R, G, B only: an EXR also has A (OpenImageIO puts it fourth).
    const int n = std::min(spec.nchannels, 3);
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * n);
    if (type == OIIO::TypeDesc::UINT8) {
        std::vector<unsigned char> bytes(pixels.size());
        in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, bytes.data());
        for (std::size_t i = 0; i < bytes.size(); ++i) pixels[i] = bytes[i];
    } else {
        in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels.data());
    }
    return pixels;
}

} // namespace

TEST(Output, PngIsTheOcioDisplayTransformOfTheExr) {
    const fs::path dir = fresh_dir("png");
    const std::string exr = (dir / "a.exr").string(), png = (dir / "a.png").string();
    ASSERT_EQ(run("render " + k_scene + " --width 64 --height 36 --spp 1 -o " + exr + " -o " + png),
              0);
    OIIO::ImageSpec exr_spec, png_spec;
    Film film(64, 36);
    film.rgb = read_pixels(exr, exr_spec, OIIO::TypeDesc::FLOAT);
    const std::vector<float> png_values = read_pixels(png, png_spec, OIIO::TypeDesc::UINT8);
    ASSERT_EQ(png_spec.width, 64);
    ASSERT_EQ(png_spec.nchannels, 3);
    const std::vector<float> display =
        display_transform(film, ColorSettings{GLINT_OCIO_CONFIG, "", ""});
    int mismatches = 0;
    for (std::size_t i = 0; i < display.size(); ++i) {
        const float expected = std::floor(std::clamp(display[i], 0.0f, 1.0f) * 255.0f + 0.5f);
        if (std::fabs(expected - png_values[i]) > 0.0f) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0);
    fs::remove_all(dir);
}

TEST(Output, ExrIsFloatWithChromaticitiesAndSettings) {
    const fs::path dir = fresh_dir("exr");
    const std::string exr = (dir / "b.exr").string();
    ASSERT_EQ(run("render " + k_scene + " --width 16 --height 9 --spp 2 -o " + exr), 0);
    auto in = OIIO::ImageInput::open(exr);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_string_attribute("glint:spp"), "2");
    const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
    ASSERT_NE(chroma, nullptr);
    EXPECT_FLOAT_EQ(static_cast<const float*>(chroma->data())[0], 0.64f);
    EXPECT_FLOAT_EQ(static_cast<const float*>(chroma->data())[7], 0.3290f);
    in->close();
    // Nothing but the output itself is left in the folder (the temporary was renamed).
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1);
    fs::remove_all(dir);
}

TEST(Output, HalfFloatOnRequest) {
    const fs::path dir = fresh_dir("half");
    const std::string exr = (dir / "c.exr").string();
    ASSERT_EQ(run("render " + k_scene + " --width 8 --height 8 --half -o " + exr), 0);
    auto in = OIIO::ImageInput::open(exr);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
    fs::remove_all(dir);
}

TEST(Output, UnwritableFolderExitsFourAndLeavesNothing) {
    const fs::path dir = fresh_dir("unwritable");
    const std::string target = (dir / "missing-folder" / "x.exr").string();
    EXPECT_EQ(run("render " + k_scene + " --width 8 --height 8 -o " + target), 4);
    EXPECT_FALSE(fs::exists(target));
    fs::remove_all(dir);
}

TEST(Output, ExitCodes) {
    EXPECT_EQ(run("--version"), 0);
    EXPECT_EQ(run("--help"), 0);
    EXPECT_EQ(run("render"), 2);                            // missing SCENE
    EXPECT_EQ(run("frobnicate"), 2);                        // unknown command
    EXPECT_EQ(run("render " + k_scene + " --spp 0"), 2);    // out-of-range option
    EXPECT_EQ(run("render " + k_scene + " -o out.bmp"), 2); // unsupported output format
    EXPECT_EQ(run("render /nonexistent/scene.yaml"), 3);    // missing input
    EXPECT_EQ(run("check " + k_scene), 0);
    EXPECT_EQ(run("render " + k_scene + " --width 8 --height 8 --view Nope -o /tmp/glint_v.png"),
              2); // unknown OCIO view
    EXPECT_FALSE(fs::exists("/tmp/glint_v.png"));
}

TEST(Output, ThreadCountDoesNotChangeTheFile) {
    // The acceptance case through the CLI: --threads 1 and --threads 2 give identical pixels.
    const fs::path dir = fresh_dir("threads");
    const std::string one = (dir / "one.exr").string(), two = (dir / "two.exr").string();
    ASSERT_EQ(run("render " + k_scene + " --width 96 --height 54 --threads 1 -o " + one), 0);
    ASSERT_EQ(run("render " + k_scene + " --width 96 --height 54 --threads 2 -o " + two), 0);
    OIIO::ImageSpec a_spec, b_spec;
    const std::vector<float> a = read_pixels(one, a_spec, OIIO::TypeDesc::FLOAT);
    const std::vector<float> b = read_pixels(two, b_spec, OIIO::TypeDesc::FLOAT);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
    fs::remove_all(dir);
}

TEST(Output, PixelOptionPrintsTheRenderedValue) {
    const fs::path dir = fresh_dir("pixel");
    const std::string exr = (dir / "p.exr").string();
    ASSERT_EQ(run("render " + k_scene + " --width 40 --height 20 -o " + exr), 0);
    OIIO::ImageSpec spec;
    const std::vector<float> image = read_pixels(exr, spec, OIIO::TypeDesc::FLOAT);
    const std::string cmd = std::string(GLINT_BINARY) + " render " + k_scene +
                            " --width 40 --height 20 --pixel 13,11 2>/dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char line[512] = {};
    ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
    EXPECT_EQ(pclose(pipe), 0);
    float r = 0, g = 0, b = 0;
    ASSERT_EQ(std::sscanf(line, "pixel 13,11: %f %f %f", &r, &g, &b), 3) << line;
    const std::size_t i = (11 * 40 + 13) * 3;
    EXPECT_EQ(r, image[i]);
    EXPECT_EQ(g, image[i + 1]);
    EXPECT_EQ(b, image[i + 2]);
    fs::remove_all(dir);
}

TEST(Output, DiffExitCodes) {
    const fs::path dir = fresh_dir("diff");
    const std::string a = (dir / "a.exr").string(), b = (dir / "b.exr").string();
    ASSERT_EQ(run("render " + k_scene + " --width 32 --height 18 -o " + a), 0);
    ASSERT_EQ(run("render " + k_scene + " --width 32 --height 18 --spp 1 -o " + b), 0);
    EXPECT_EQ(run("diff " + a + " " + a), 0);
    EXPECT_EQ(run("diff " + a + " " + b + " --heatmap " + (dir / "h.png").string()), 1);
    EXPECT_TRUE(fs::exists(dir / "h.png"));
    EXPECT_EQ(run("diff " + a + " " + b + " --threshold 10 --max-rmse 10"), 0);
    EXPECT_EQ(run("diff " + a + " " + (dir / "nothing.exr").string()), 2);
    ASSERT_EQ(run("render " + k_scene + " --width 16 --height 18 -o " + b), 0);
    EXPECT_EQ(run("diff " + a + " " + b), 2); // sizes differ
    fs::remove_all(dir);
}

TEST(Output, ExportPovStrictRefusesInexactScenes) {
    const fs::path dir = fresh_dir("pov");
    const std::string glass = std::string(GLINT_SOURCE_DIR) + "/scenes/glass.yaml";
    const std::string qa = std::string(GLINT_SOURCE_DIR) + "/scenes/qa/diffuse.yaml";
    EXPECT_EQ(run("export-pov " + glass + " -o " + (dir / "g.pov").string()), 0);
    EXPECT_TRUE(fs::exists(dir / "g.pov"));
    EXPECT_EQ(run("export-pov " + glass + " --strict -o " + (dir / "s.pov").string()), 2);
    EXPECT_FALSE(fs::exists(dir / "s.pov"));
    EXPECT_EQ(run("export-pov " + qa + " --strict -o " + (dir / "q.pov").string()), 0);
    fs::remove_all(dir);
}

// export-pov writes the frame --frame names (keyed values at that frame): --frame was accepted
// and ignored, so every frame's export was frame 0's. --frames is refused (one file, one frame).
TEST(Output, ExportPovWritesTheFrameItIsGiven) {
    const fs::path dir = fresh_dir("pov-frame");
    std::ofstream(dir / "k.yaml")
        << "glint: 1\nimage: {resolution: [16, 16]}\ncamera: {position: [0, 0, 10], look_at: [0, "
           "0, 0]}\nshapes: [{type: sphere, radius: 0.5, center: {keys: {1: [-3, 0, 0], 10: [3, "
           "0, 0]}}}]\n";
    ASSERT_EQ(run("export-pov " + (dir / "k.yaml").string() + " --frame 10 -o " +
                  (dir / "k10.pov").string()),
              0);
    std::ifstream in(dir / "k10.pov");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // Frame 10 is the last key: x = 3 (POV-Ray's left-handed x is glint's x).
    EXPECT_NE(text.find("sphere { <3, 0, 0>, 0.5"), std::string::npos) << text;
    EXPECT_EQ(run("export-pov " + (dir / "k.yaml").string() + " --frames 1-2 -o " +
                  (dir / "k.pov").string()),
              2);
    EXPECT_FALSE(fs::exists(dir / "k.pov"));
    fs::remove_all(dir);
}
