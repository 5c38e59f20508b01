// Usage errors and limits of the farm options (issue 17): each exits 2 with a clear message
// before anything renders, and writes nothing; outputs may not name the scene's inputs.
#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

using glint::test::Cli;
using glint::test::glint_command;
using glint::test::run_glint_command;

// `glint ARGS` in `dir` with a 60 s cap (a frame loop that does not end fails the test instead
// of hanging it).
Cli run_glint(const fs::path& dir, const std::string& args) {
    return run_glint_command("cd '" + dir.string() + "' && timeout 60 " + glint_command() + args +
                             " -q");
}

fs::path scene_dir(const std::string& name) {
    const fs::path dir = glint::test::scratch_dir("glint-cli-limits-", name);
    std::ofstream(dir / "scene.yaml") << "glint: 1\ninclude: parts.yaml\nimage: {resolution: [8, "
                                         "8], spp: 1}\n";
    std::ofstream(dir / "parts.yaml") << "shapes: [{type: sphere}]\n";
    return dir;
}

bool empty_but_scene(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name != "scene.yaml" && name != "parts.yaml") return false;
    }
    return true;
}

struct Case {
    const char* args;
    const char* message; // the whole of stderr
};

} // namespace

TEST(CliLimits, UsageErrorsAreExitTwoWithAClearMessage) {
    const Case cases[] = {
        // int overflow of f += step, and a frame loop that grew without bound
        {"--frames 2147483647 -o out_####.exr",
         "error: option --frames \"2147483647\": frame 2147483647 is out of range (expected "
         "frames within +-1000000000)\n"},
        {"--frames -1000000000-1000000000 -o out_####.exr",
         "error: option --frames \"-1000000000-1000000000\": more than 1000000 frames (a limit, "
         "see the README's \"Limits\")\n"},
        {"--frames 1-600000,700000-1300000 -o out_####.exr",
         "error: option --frames \"1-600000,700000-1300000\": more than 1000000 frames (a "
         "limit, see the README's \"Limits\")\n"},
        // "internal: stoi" (exit 1) before
        {"--tiles 2x --tile 0",
         "error: option --tiles \"2x\" (expected CxR): expected an integer, got \"\"\n"},
        {"--tiles 2x2 --tile one",
         "error: option --tile \"one\" (expected K): expected an integer, got \"one\"\n"},
        {"--tile x/3", "error: option --tile \"x/3\" (expected K/N): expected an integer, got "
                       "\"x\"\n"},
        {"--tiles 99999999999x2 --tile 0",
         "error: option --tiles \"99999999999x2\" (expected CxR): expected an integer, got "
         "\"99999999999\"\n"},
        // c * width overflowed an int (UBSan); a grid finer than the image has empty tiles
        {"--tiles 100000x100000 --tile 5",
         "error: option --tiles: a 100000x100000 grid is finer than the 8x8 image (expected at "
         "most one tile per pixel)\n"},
        {"--tiles 2x2 --tile 4", "error: option --tile: tile 4 does not exist in a 2x2 grid\n"},
        // a frame token wider than the 32-byte buffer was cut: every frame overwrote one file
        {"--frames 1-2 -o out_########################################.exr",
         "error: output \"out_########################################.exr\": the frame token "
         "\"########################################\" is too wide (expected at most 31 "
         "digits)\n"},
        {"--frame 3 -o out_%099999999999d.exr",
         "error: output \"out_%099999999999d.exr\": the frame token \"%099999999999d\" is too "
         "wide (expected at most 31 digits)\n"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const fs::path dir = scene_dir("usage");
        const Cli r = run_glint(dir, std::string("render scene.yaml ") + c.args);
        EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
        EXPECT_EQ(r.stderr_text, c.message);
        EXPECT_TRUE(empty_but_scene(dir));
    }
}

// The commands that poll no stop refuse the limits instead of ignoring them (a farm job would
// run past a limit it was given); render, check, export-pov, import-pov and maketx take them.
TEST(CliLimits, CommandsThatCannotStopRefuseTheLimits) {
    const fs::path dir = scene_dir("limits");
    const std::string message = ": not used by this command (render, check, export-pov, "
                                "import-pov and maketx take it)\n";
    for (const std::string args : {"diff a.exr b.exr --time-limit 1",
                                   "convert a.exr -o b.png "
                                   "--max-memory 1G",
                                   "merge -o f.exr a.exr --time-limit 1h"}) {
        SCOPED_TRACE(args);
        const Cli r = run_glint(dir, args);
        EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
        const std::string option =
            args.find("--time-limit") != std::string::npos ? "--time-limit" : "--max-memory";
        EXPECT_EQ(r.stderr_text, "error: option " + option + message);
        EXPECT_TRUE(empty_but_scene(dir));
    }
}

// An output whose folder does not exist is refused before the render (exit 4, nothing written):
// it used to be found at write time, after the render, and with two outputs the first was
// written before the second failed.
TEST(CliLimits, AMissingOutputFolderIsRefusedBeforeTheRender) {
    const fs::path dir = scene_dir("folders");
    const Cli r = run_glint(dir, "render scene.yaml -o a.exr -o nosuch/b.exr");
    EXPECT_EQ(r.exit_code, 4) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: output \"nosuch/b.exr\": folder \"nosuch\" does not exist\n");
    EXPECT_TRUE(empty_but_scene(dir));
    const Cli s = run_glint(dir, "render scene.yaml -o a.exr --stats nosuch/s.json");
    EXPECT_EQ(s.exit_code, 4) << s.stderr_text;
    EXPECT_EQ(s.stderr_text,
              "error: option --stats \"nosuch/s.json\": folder \"nosuch\" does not exist\n");
    EXPECT_TRUE(empty_but_scene(dir));
    // A folder named by the frame token is checked per frame.
    fs::create_directories(dir / "f1");
    const Cli t = run_glint(dir, "render scene.yaml --frames 1-2 -o f#/x.exr");
    EXPECT_EQ(t.exit_code, 4) << t.stderr_text;
    EXPECT_EQ(t.stderr_text, "error: output \"f2/x.exr\": folder \"f2\" does not exist\n");
    EXPECT_TRUE(fs::is_empty(dir / "f1"));
}

// --stats over several frames needs a frame token, as outputs do (README "Farm"): it kept only
// the last frame's figures, exit 0.
TEST(CliLimits, StatsOverSeveralFramesNeedAFrameToken) {
    const fs::path dir = scene_dir("stats-token");
    const Cli r = run_glint(dir, "render scene.yaml --frames 1-3 -o f.####.exr --stats st.json");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: option --stats \"st.json\": 3 frames but no frame token (use "
                             "#### or %04d)\n");
    EXPECT_TRUE(empty_but_scene(dir));
}

TEST(CliLimits, WideButLegalFrameTokensStillWork) {
    const fs::path dir = scene_dir("token");
    const Cli r =
        run_glint(dir, "render scene.yaml -q --frames 7 -o 'out_%031d.exr' -o out_###.exr");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_TRUE(fs::exists(dir / ("out_" + std::string(30, '0') + "7.exr")));
    EXPECT_TRUE(fs::exists(dir / "out_007.exr"));
}

TEST(CliLimits, OutputsAndStatsMayNotNameAnInput) {
    const Case cases[] = {
        {"render scene.yaml --stats scene.yaml",
         "error: option --stats \"scene.yaml\": is an input of the scene ({dir}/scene.yaml); "
         "refusing to replace it (expected a file the render does not read)\n"},
        {"render scene.yaml -o out.exr --stats ./sub/../parts.yaml",
         "error: option --stats \"./sub/../parts.yaml\": is an input of the scene "
         "({dir}/parts.yaml); refusing to replace it (expected a file the render does not "
         "read)\n"},
        {"render scene.yaml --frames 1-3 -o out_#.exr --stats scen#.yaml",
         "error: option --stats \"scen1.yaml\": is an input of the scene ({dir}/scen1.yaml); "
         "refusing to replace it (expected a file the render does not read)\n"},
        {"export-pov scene.yaml -o scene.yaml",
         "error: output \"scene.yaml\": is an input of the scene ({dir}/scene.yaml); refusing "
         "to replace it (expected a file the render does not read)\n"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const fs::path dir = scene_dir("inputs");
        fs::create_directories(dir / "sub");
        // For the frame case: scen1.yaml is included by scene.yaml.
        std::ofstream(dir / "scen1.yaml") << "lights: []\n";
        std::ofstream(dir / "scene.yaml", std::ios::app) << "";
        if (std::string(c.args).find("scen#") != std::string::npos)
            std::ofstream(dir / "scene.yaml")
                << "glint: 1\ninclude: [parts.yaml, scen1.yaml]\nimage: {resolution: [8, 8], "
                   "spp: 1}\n";
        const std::string before_scene = [&] {
            std::ifstream in(dir / "scene.yaml");
            return std::string{std::istreambuf_iterator<char>(in), {}};
        }();
        const Cli r = run_glint(dir, c.args);
        EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
        std::string expected = c.message;
        const std::string canonical = fs::canonical(dir).string();
        for (std::size_t at = expected.find("{dir}"); at != std::string::npos;
             at = expected.find("{dir}", at))
            expected.replace(at, 5, canonical);
        EXPECT_EQ(r.stderr_text, expected);
        std::ifstream in(dir / "scene.yaml");
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before_scene);
        EXPECT_FALSE(fs::exists(dir / "out.exr"));
        EXPECT_FALSE(fs::exists(dir / "out_1.exr"));
    }
}

// A glTF file's external buffer is an input too: an output (here --stats) naming it is refused
// before the render, and the buffer is left as it was (issue 17: the input list lacked glTF
// buffers).
TEST(CliLimits, OutputsMayNotNameABufferOfAGltfShape) {
    const fs::path dir = scene_dir("gltf-buffer");
    // One triangle: three float32 positions, 36 bytes (glTF 2.0 §3.6 buffers, §3.7 accessors).
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    {
        std::ofstream bin(dir / "tri.bin", std::ios::binary);
        bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
    }
    std::ofstream(dir / "tri.gltf")
        << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
"nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
  "min": [0, 0, 0], "max": [1, 1, 0]}],
"bufferViews": [{"buffer": 0, "byteLength": 36}],
"buffers": [{"uri": "tri.bin", "byteLength": 36}]})";
    std::ofstream(dir / "parts.yaml") << "shapes: [{type: gltf, file: tri.gltf}]\n";
    // (--stats: an image output must end in an image extension, which .bin does not.)
    const Cli r = run_glint(dir, "render scene.yaml -o out.exr --stats tri.bin");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
    const std::string canonical = fs::canonical(dir).string();
    EXPECT_EQ(r.stderr_text, "error: option --stats \"tri.bin\": is an input of the scene (" +
                                 canonical +
                                 "/tri.bin); refusing to replace it (expected a file the render "
                                 "does not read)\n");
    EXPECT_EQ(fs::file_size(dir / "tri.bin"), sizeof positions);
    // The same scene with any other output name renders (the buffer was read, not refused).
    EXPECT_EQ(run_glint(dir, "render scene.yaml -o out.exr").exit_code, 0);
}
