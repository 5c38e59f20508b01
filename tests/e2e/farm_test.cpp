// The render-farm CLI through the real binary: tiles merge into the whole frame bit for bit,
// frame templates, progress lines, signals, checkpoint and resume, skip-existing, stats.
#include "glint/image/compare.h"

#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/glass.yaml";

struct CliRun {
    int code = -1;
    std::string out;
};

CliRun run(const std::string& args, const std::string& env = "") {
    const fs::path err = test::unread_stderr_file();
    const std::string cmd =
        env + " " + std::string(GLINT_BINARY) + " " + args + " 2>'" + err.string() + "'";
    CliRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) r.out += buf;
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    test::show_sanitizer_report(args, err);
    return r;
}

fs::path fresh_dir(const std::string& name) {
    return test::scratch_dir("glint_farm_", name);
}

bool identical(const fs::path& a, const fs::path& b) {
    const Film fa = read_linear_image(a.string(), GLINT_OCIO_CONFIG);
    const Film fb = read_linear_image(b.string(), GLINT_OCIO_CONFIG);
    return fa.width == fb.width && fa.height == fb.height && fa.rgb == fb.rgb;
}

// Starts a render in the background and, once it has started rendering (its log says so),
// waits `delay` more, sends `sig` and returns the exit status. Waiting for the log rather than
// a fixed time keeps a slow start-up (a loaded CI machine) from receiving the signal before
// glint has installed its handlers.
int interrupted_render(const std::string& args, int sig, std::chrono::milliseconds delay) {
    const fs::path log =
        fs::temp_directory_path() / ("glint_farm_log_" + std::to_string(::getpid()));
    fs::remove(log);
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string cmd = std::string(GLINT_BINARY) + " " + args + " 2>" + log.string();
        execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    for (int i = 0; i < 600; ++i) { // up to 60 s for the render to start
        std::ifstream in(log);
        std::stringstream text;
        text << in.rdbuf();
        if (text.str().find("info: rendering") != std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::this_thread::sleep_for(delay);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    fs::remove(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

const std::string k_big = " --width 800 --height 450 --spp 4 --threads 1 --progress none ";
// A quarter of k_big: still over a second in a release build, so the signal at 300 ms lands
// mid-render, and the two complete renders of the test stay short under ASan (they took 277 s).
const std::string k_resumable = " --width 400 --height 225 --spp 4 --threads 1 --progress none ";

} // namespace

TEST(Farm, TilesMergeIntoTheWholeFrameBitForBit) {
    const fs::path dir = fresh_dir("tiles");
    const std::string common = k_scene + " --width 160 --height 90 --spp 2 --progress none ";
    ASSERT_EQ(run("render " + common + "-o " + (dir / "whole.exr").string()).code, 0);
    std::string tiles;
    for (int k = 0; k < 6; ++k) {
        const fs::path t = dir / ("t" + std::to_string(k) + ".exr");
        ASSERT_EQ(run("render " + common + "--tiles 3x2 --tile " + std::to_string(k) + " -o " +
                      t.string())
                      .code,
                  0);
        tiles += " " + t.string();
    }
    ASSERT_EQ(run("merge -o " + (dir / "merged.exr").string() + tiles).code, 0);
    EXPECT_TRUE(identical(dir / "whole.exr", dir / "merged.exr"));
    // Bands too (--tile K/N).
    ASSERT_EQ(run("render " + common + "--tile 1/3 -o " + (dir / "b1.exr").string()).code, 0);
    // A missing tile, an overlap and tiles of another render are refused.
    EXPECT_EQ(run("merge -o " + (dir / "m.exr").string() + " " + (dir / "t0.exr").string()).code,
              2);
    EXPECT_EQ(
        run("merge -o " + (dir / "m.exr").string() + tiles + " " + (dir / "t0.exr").string()).code,
        2);
    ASSERT_EQ(
        run("render " + common + "--seed 7 --tiles 3x2 --tile 0 -o " + (dir / "s0.exr").string())
            .code,
        0);
    std::string mixed = tiles;
    mixed.replace(mixed.find((dir / "t0.exr").string()), (dir / "t0.exr").string().size(),
                  (dir / "s0.exr").string());
    EXPECT_EQ(run("merge -o " + (dir / "m.exr").string() + mixed).code, 2);
    EXPECT_FALSE(fs::exists(dir / "m.exr"));
    fs::remove_all(dir);
}

TEST(Farm, FrameTemplatesAndChunks) {
    const fs::path dir = fresh_dir("frames");
    const std::string common = k_scene + " --width 32 --height 18 --progress none ";
    EXPECT_EQ(run("render " + common + "--frames 1-3 -o " + (dir / "f.exr").string()).code, 2);
    ASSERT_EQ(run("render " + common + "--frames 2-6x2,9 -o " + (dir / "f.####.exr").string() +
                  " -o " + (dir / "g.%03d.png").string())
                  .code,
              0);
    for (const char* name :
         {"f.0002.exr", "f.0004.exr", "f.0006.exr", "f.0009.exr", "g.002.png", "g.009.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "f.0003.exr"));
    // A scene without animation renders the same every frame.
    EXPECT_TRUE(identical(dir / "f.0002.exr", dir / "f.0009.exr"));
    fs::remove_all(dir);
}

TEST(Farm, ProgressLinesAreMonotonicAndParse) {
    const fs::path dir = fresh_dir("progress");
    const CliRun alf = run("render " + k_scene + " --width 160 --height 90 --progress alf -o " +
                           (dir / "a.exr").string());
    ASSERT_EQ(alf.code, 0);
    const std::regex deadline(".*ALF_PROGRESS ([0-9]+)%.*");
    std::istringstream lines(alf.out);
    std::string line;
    int last = -1, count = 0;
    while (std::getline(lines, line)) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(line, m, deadline)) << line;
        const int pct = std::stoi(m[1]);
        EXPECT_GT(pct, last);
        last = pct;
        ++count;
    }
    EXPECT_EQ(last, 100);
    EXPECT_GE(count, 2);
    const CliRun openjd =
        run("render " + k_scene + " --width 64 --height 36 --progress openjd -o " +
            (dir / "b.exr").string());
    EXPECT_NE(openjd.out.find("openjd_progress: 100.0"), std::string::npos) << openjd.out;
    fs::remove_all(dir);
}

TEST(Farm, SigtermStopsTheRenderLeavingNoFile) {
    const fs::path dir = fresh_dir("term");
    // (How fast it stops is a timing property, measured outside the unit tests: see the note.)
    const int code =
        interrupted_render("render " + k_scene + k_big + "-o " + (dir / "x.exr").string(), SIGTERM,
                           std::chrono::milliseconds(500));
    EXPECT_EQ(code, 143);
    EXPECT_TRUE(fs::is_empty(dir)) << "no final, temporary or checkpoint file";
    fs::remove_all(dir);
}

TEST(Farm, CheckpointOnSigusr1AndResumeGiveTheSameBits) {
    const fs::path dir = fresh_dir("resume");
    const std::string out = (dir / "r.exr").string();
    EXPECT_EQ(interrupted_render("render " + k_scene + k_resumable + "-o " + out, SIGUSR1,
                                 std::chrono::milliseconds(300)),
              75);
    EXPECT_FALSE(fs::exists(out));
    ASSERT_TRUE(fs::exists(out + ".checkpoint.exr"));
    ASSERT_EQ(run("render " + k_scene + k_resumable + "--resume -o " + out).code, 0);
    EXPECT_FALSE(fs::exists(out + ".checkpoint.exr"));
    ASSERT_EQ(run("render " + k_scene + k_resumable + "-o " + (dir / "ref.exr").string()).code, 0);
    EXPECT_TRUE(identical(out, dir / "ref.exr"));
    fs::remove_all(dir);
}

TEST(Farm, SkipExistingSkipsOnlyCompleteFrames) {
    const fs::path dir = fresh_dir("skip");
    const std::string common = k_scene + " --width 32 --height 18 --progress none ";
    ASSERT_EQ(run("render " + common + "--frames 1-2 -o " + (dir / "f.#.exr").string()).code, 0);
    // Frame 2 replaced by an incomplete file (no "complete" attribute): it must be rendered.
    { std::ofstream(dir / "f.2.exr") << "not an image"; }
    const auto t1 = fs::last_write_time(dir / "f.1.exr");
    ASSERT_EQ(
        run("render " + common + "--frames 1-2 --skip-existing -o " + (dir / "f.#.exr").string())
            .code,
        0);
    EXPECT_EQ(fs::last_write_time(dir / "f.1.exr"), t1);
    EXPECT_TRUE(identical(dir / "f.1.exr", dir / "f.2.exr"));
    fs::remove_all(dir);
}

TEST(Farm, StatsAndThreadsFromTheScheduler) {
    const fs::path dir = fresh_dir("stats");
    ASSERT_EQ(run("render " + k_scene +
                      " --width 48 --height 27 --spp 1 --progress none --frame 7 "
                      "-o " +
                      (dir / "f.####.exr").string() + " --stats " + (dir / "s.####.json").string(),
                  "SLURM_CPUS_PER_TASK=1")
                  .code,
              0);
    std::ifstream in(dir / "s.0007.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    EXPECT_NE(s.find("\"frame\": 7"), std::string::npos) << s;
    EXPECT_NE(s.find("\"threads\": 1"), std::string::npos) << s;
    EXPECT_NE(s.find("\"region\": [0, 0, 48, 27]"), std::string::npos) << s;
    EXPECT_NE(s.find("\"camera\": 1296"), std::string::npos) << s; // 48 × 27 × 1 spp
    EXPECT_NE(s.find("\"peak_memory_bytes\": "), std::string::npos) << s;
    EXPECT_NE(s.find("f.0007.exr"), std::string::npos) << s;
    fs::remove_all(dir);
}

TEST(Farm, AnimatedFramesRenderedInAChunkEqualSingleFrames) {
    const fs::path dir = fresh_dir("anim");
    const std::string scene = std::string(GLINT_SOURCE_DIR) + "/tests/data/anim.yaml";
    ASSERT_EQ(run("render " + scene + " --progress none --frames 1-9x4 -o " +
                  (dir / "a.####.exr").string())
                  .code,
              0);
    ASSERT_EQ(
        run("render " + scene + " --progress none --frame 5 -o " + (dir / "b.####.exr").string())
            .code,
        0);
    EXPECT_TRUE(identical(dir / "a.0005.exr", dir / "b.0005.exr"));
    EXPECT_FALSE(identical(dir / "a.0001.exr", dir / "a.0009.exr"));
    fs::remove_all(dir);
}

// An animation need not define frame 0: the scene is read at the first frame asked for. Like
// POV-Ray's portfolio scenes, this one indexes an array by frame_number - 1, which POV-Ray
// refuses at frame 0 too; glint read every scene at frame 0 first and refused frames 1 and 2.
TEST(Farm, AnAnimationNeedNotDefineFrameZero) {
    const fs::path dir = fresh_dir("frame_one");
    const fs::path scene = dir / "shade.pov";
    std::ofstream(scene) << "#version 3.7;\n"
                            "#declare Shade = array[2] {0.25, 0.75}\n"
                            "background { rgb Shade[frame_number - 1] }\n"
                            "camera { location <0, 0, -5> look_at <0, 0, 0> }\n";
    const std::string common = scene.string() + " --width 4 --height 3 --progress none ";
    ASSERT_EQ(run("render " + common + "--frames 1-2 -o " + (dir / "f.#.exr").string()).code, 0);
    ASSERT_EQ(run("render " + common + "--frame 2 -o " + (dir / "g.#.exr").string()).code, 0);
    EXPECT_FLOAT_EQ(read_linear_image((dir / "f.1.exr").string(), GLINT_OCIO_CONFIG).pixel(1, 1)[0],
                    0.25f);
    EXPECT_FLOAT_EQ(read_linear_image((dir / "f.2.exr").string(), GLINT_OCIO_CONFIG).pixel(1, 1)[0],
                    0.75f);
    EXPECT_TRUE(identical(dir / "f.2.exr", dir / "g.2.exr"));
    EXPECT_EQ(run("render " + common + "--frame 0 -o " + (dir / "h.#.exr").string()).code, 2);
    fs::remove_all(dir);
}

TEST(Farm, TimeAndMemoryLimitsFailCleanlyWithExitFive) {
    const fs::path dir = fresh_dir("limits");
    // A frame of about 7 s on one thread, stopped after 1 s.
    EXPECT_EQ(
        run("render " + k_scene + k_big + "--spp 16 --time-limit 1 -o " + (dir / "t.exr").string())
            .code,
        5);
    // Far below what loading the plugins and Embree already takes.
    EXPECT_EQ(
        run("render " + k_scene + k_big + "--max-memory 1M -o " + (dir / "m.exr").string()).code,
        5);
    EXPECT_TRUE(fs::is_empty(dir));
    EXPECT_EQ(run("render " + k_scene + " --time-limit 1x -o x.exr").code, 2);
    fs::remove_all(dir);
}
