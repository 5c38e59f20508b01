// Stops are prompt everywhere (issue 17, README "Farm"): a signal or --time-limit ends the load
// (an endless POV-Ray #while, an include-heavy YAML scene), `glint check` and a tile of 16384
// spp, with the documented exit code, the exact message and no file left. Each case would end
// differently if the stage did not poll the stop (the loop runs to its step limit: exit 2; the
// check or the tile finishes: exit 0), so no test needs a timing threshold; a 60 s hang guard
// kills a run that never ends.
#include "glint/image/compare.h"

#include "scratch_dir.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace glint;
namespace OIIO = OIIO_NAMESPACE;
namespace fs = std::filesystem;

namespace {

struct Stopped {
    int code = -1;       // exit code, 128 + n when killed by signal n, -1 when the guard fired
    std::string error;   // the last line of stderr
    std::string stderr_; // all of it
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// True once `pid` catches SIGTERM and SIGUSR1 (/proc/PID/status "SigCgt", proc(5)): glint's
// handlers are installed, so a signal from now on is glint's to handle, wherever it lands.
bool handlers_installed(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("SigCgt:", 0) != 0) continue;
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        return (mask >> (SIGTERM - 1) & 1) && (mask >> (SIGUSR1 - 1) & 1);
    }
    return false;
}

// Runs glint with `args`; once its handlers are installed (and, if `wait_for` is not empty,
// once its stderr holds that text) sends `sig` (0: none). Kills it after 60 s.
Stopped run_glint(const std::string& args, int sig, const std::string& wait_for,
                  const fs::path& dir) {
    const fs::path log = dir / "stderr.txt";
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string cmd =
            "exec " + std::string(GLINT_BINARY) + " " + args + " >/dev/null 2>" + log.string();
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    auto waited = [&] { return std::chrono::steady_clock::now() - start; };
    bool sent = sig == 0;
    int status = 0;
    while (true) {
        if (waitpid(pid, &status, WNOHANG) == pid) break;
        if (waited() > std::chrono::seconds(60)) { // hang guard, not a timing assertion
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            Stopped s;
            s.stderr_ = slurp(log);
            return s;
        }
        if (!sent && handlers_installed(pid) &&
            (wait_for.empty() || slurp(log).find(wait_for) != std::string::npos)) {
            kill(pid, sig);
            sent = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    Stopped s;
    s.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    s.stderr_ = slurp(log);
    fs::remove(log);
    std::string text = s.stderr_;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    s.error = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    return s;
}

// A #while that never ends: without a stop it would run to the reader's 10 M-step limit (exit 2).
fs::path endless_pov(const fs::path& dir) {
    const fs::path pov = dir / "endless.pov";
    std::ofstream(pov) << "camera { location <0, 0, -5> look_at <0, 0, 0> }\n"
                          "#declare I = 0;\n"
                          "#while (1)\n"
                          "  #declare I = I + 1;\n"
                          "#end\n"
                          "sphere { <0, 0, 0>, 1 pigment { rgb 1 } }\n";
    return pov;
}

// 999 includes of a file of 1 MB: the reader parses about a gigabyte of YAML unless stopped.
fs::path include_heavy_yaml(const fs::path& dir) {
    {
        std::ofstream big(dir / "big.yaml");
        big << "glint: 1\n";
        const std::string line(100, 'x');
        for (int i = 0; i < 10'000; ++i) big << "# " << line << "\n";
    }
    const fs::path top = dir / "heavy.yaml";
    std::ofstream out(top);
    out << "glint: 1\nimage: {width: 32, height: 24}\n"
           "camera: {position: [0, 0, -5], look_at: [0, 0, 0]}\ninclude:\n";
    for (int i = 0; i < 999; ++i) out << "  - big.yaml\n";
    out << "shapes:\n  - {type: sphere, center: [0, 0, 0], radius: 1}\n";
    return top;
}

// One pixel of 65536 spp lit by 2000 point lights: about 131 M shadow rays, tens of seconds
// unless the pixel is stopped.
fs::path many_lights_yaml(const fs::path& dir) {
    const fs::path scene = dir / "lights.yaml";
    std::ofstream out(scene);
    out << "glint: 1\nimage: {resolution: [4, 4]}\n"
           "camera: {position: [0, 0, -5], look_at: [0, 0, 0]}\n"
           "shapes:\n  - {type: sphere, center: [0, 0, 0], radius: 1}\nlights:\n";
    for (int i = 0; i < 2000; ++i)
        out << "  - {type: point, position: [" << i * 0.001 << ", 5, -5], intensity: 0.0005}\n";
    return scene;
}

// Only the log file of a run is allowed in the folder (and it is removed): no output, no
// temporary, no checkpoint.
std::vector<std::string> files_except(const fs::path& dir, const std::vector<std::string>& keep) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
    }
    return out;
}

const std::string k_glass = std::string(GLINT_SOURCE_DIR) + "/scenes/glass.yaml";

} // namespace

TEST(PromptStop, SigtermEndsAnEndlessPovWhile) {
    const fs::path dir = test::scratch_dir("glint_stop_", "pov_term");
    endless_pov(dir);
    const Stopped s =
        run_glint("render " + (dir / "endless.pov").string() + " -o " + (dir / "x.exr").string(),
                  SIGTERM, "", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"endless.pov"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

TEST(PromptStop, Sigusr1DuringLoadSaysNoCheckpoint) {
    const fs::path dir = test::scratch_dir("glint_stop_", "pov_usr1");
    endless_pov(dir);
    const Stopped s =
        run_glint("render " + (dir / "endless.pov").string() + " -o " + (dir / "x.exr").string(),
                  SIGUSR1, "", dir);
    EXPECT_EQ(s.code, 75) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by SIGUSR1 before frame 0 was rendered: no "
                       "checkpoint written; no output written")
        << s.stderr_;
    EXPECT_EQ(files_except(dir, {"endless.pov"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

TEST(PromptStop, TimeLimitEndsAnEndlessPovWhile) {
    const fs::path dir = test::scratch_dir("glint_stop_", "pov_time");
    endless_pov(dir);
    const Stopped s = run_glint("render " + (dir / "endless.pov").string() + " --time-limit 1 -o " +
                                    (dir / "x.exr").string(),
                                0, "", dir);
    EXPECT_EQ(s.code, 5) << s.stderr_;
    EXPECT_EQ(s.error, "error: time limit of 1 reached; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"endless.pov"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

// --time-limit holds for every command that reads a scene, not only render and check: export-pov
// and import-pov ran an endless #while to its iteration limit (exit 2 after about 10 s).
TEST(PromptStop, TimeLimitEndsExportPovAndImportPov) {
    const fs::path dir = test::scratch_dir("glint_stop_", "pov_commands_time");
    endless_pov(dir);
    for (const std::string command : {"export-pov", "import-pov"}) {
        const Stopped s = run_glint(command + " " + (dir / "endless.pov").string() +
                                        " --time-limit 1 -o " + (dir / "x.out").string(),
                                    0, "", dir);
        EXPECT_EQ(s.code, 5) << command << s.stderr_;
        EXPECT_EQ(s.error, "error: time limit of 1 reached; no output written") << s.stderr_;
        EXPECT_EQ(files_except(dir, {"endless.pov"}), std::vector<std::string>{});
    }
    fs::remove_all(dir);
}

TEST(PromptStop, SigtermEndsAnIncludeHeavyYamlLoad) {
    const fs::path dir = test::scratch_dir("glint_stop_", "yaml_term");
    const fs::path scene = include_heavy_yaml(dir);
    const Stopped s =
        run_glint("render " + scene.string() + " -o " + (dir / "x.exr").string(), SIGTERM, "", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"big.yaml", "heavy.yaml"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

TEST(PromptStop, SigtermEndsGlintCheck) {
    const fs::path dir = test::scratch_dir("glint_stop_", "check_term");
    const fs::path scene = include_heavy_yaml(dir);
    const Stopped s = run_glint("check " + scene.string(), SIGTERM, "", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(s.stderr_.find(": ok ("), std::string::npos) << s.stderr_;
    EXPECT_EQ(files_except(dir, {"big.yaml", "heavy.yaml"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

// One 32×32 tile of 16384 spp (about 12 s on one thread): before sample-granular polling it
// always finished and wrote its output (exit 0).
TEST(PromptStop, SigtermStopsWithinASingleTileOf16384Spp) {
    const fs::path dir = test::scratch_dir("glint_stop_", "tile_term");
    const Stopped s = run_glint("render " + k_glass +
                                    " --width 32 --height 32 --spp 16384 --threads 1 "
                                    "--progress none -o " +
                                    (dir / "x.exr").string(),
                                SIGTERM, "info: rendering", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {}), std::vector<std::string>{});
    fs::remove_all(dir);
}

// SIGUSR1 inside the only tile: the checkpoint records no finished tile (the interrupted one is
// not claimed), and --resume renders the frame to the same bits as an uninterrupted render.
// 4×4 pixels of 4096 spp (under a second) keep the two complete renders short.
TEST(PromptStop, Sigusr1WithinATileCheckpointsAndResumesToTheSameBits) {
    const fs::path dir = test::scratch_dir("glint_stop_", "tile_usr1");
    const std::string common =
        "render " + k_glass + " --width 4 --height 4 --spp 4096 --threads 1 --progress none ";
    const std::string out = (dir / "r.exr").string();
    const Stopped s = run_glint(common + "-o " + out, SIGUSR1, "info: rendering", dir);
    EXPECT_EQ(s.code, 75) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by SIGUSR1: checkpoint " + out +
                           ".checkpoint.exr written; rerun with --resume to continue")
        << s.stderr_;
    EXPECT_FALSE(fs::exists(out));
    ASSERT_TRUE(fs::exists(out + ".checkpoint.exr"));
    ASSERT_EQ(run_glint(common + "--resume -o " + out, 0, "", dir).code, 0);
    EXPECT_FALSE(fs::exists(out + ".checkpoint.exr"));
    ASSERT_EQ(run_glint(common + "-o " + (dir / "ref.exr").string(), 0, "", dir).code, 0);
    const Film a = read_linear_image(out, GLINT_OCIO_CONFIG);
    const Film b = read_linear_image((dir / "ref.exr").string(), GLINT_OCIO_CONFIG);
    EXPECT_EQ(a.width, 4);
    EXPECT_TRUE(a.rgb == b.rgb);
    fs::remove_all(dir);
}

// export-pov and import-pov read the scene as render does, so a signal stops them as it stops a
// render's load. Before they passed the stop on, the #while ran to the reader's step limit
// (exit 2, "too many steps").
TEST(PromptStop, SigtermEndsExportPovAndImportPov) {
    const fs::path dir = test::scratch_dir("glint_stop_", "export_term");
    endless_pov(dir);
    for (const std::string& command : {std::string("export-pov"), std::string("import-pov")}) {
        const Stopped s = run_glint(command + " " + (dir / "endless.pov").string() + " -o " +
                                        (dir / "x.out").string(),
                                    SIGTERM, "", dir);
        EXPECT_EQ(s.code, 143) << command << ": " << s.stderr_;
        EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written")
            << command << ": " << s.stderr_;
        EXPECT_EQ(files_except(dir, {"endless.pov"}), std::vector<std::string>{}) << command;
    }
    fs::remove_all(dir);
}

// --pixel renders one pixel through the same estimator as a frame: a signal stops it within a
// sample and nothing is printed. Before, the pixel ran to its end and printed (exit 0).
TEST(PromptStop, SigtermStopsASinglePixelOf65536Spp) {
    const fs::path dir = test::scratch_dir("glint_stop_", "pixel_term");
    const fs::path scene = many_lights_yaml(dir);
    const Stopped s = run_glint("render " + scene.string() + " --pixel 2,2 --spp 65536", SIGTERM,
                                "info: plugins loaded", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"lights.yaml"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

// --max-memory is asked before a scene file's text is read: a 192 MB file under a 160M limit is
// refused before it is read, while the peak is still below the limit (12 MiB in release, about
// 100 MiB under AddressSanitizer), and the message says so (it used to claim the limit was
// "exceeded" at a peak of a few MiB). The file is sparse: nothing reads it when the refusal works.
TEST(PromptStop, MaxMemoryRefusesAFileBeforeReadingIt) {
    const fs::path dir = test::scratch_dir("glint_stop_", "memory_ahead");
    const fs::path scene = dir / "large.yaml";
    std::ofstream(scene) << "glint: 1\n";
    fs::resize_file(scene, std::uintmax_t{192} << 20);
    const Stopped s = run_glint("check " + scene.string() + " --max-memory 160M", 0, "", dir);
    EXPECT_EQ(s.code, 5) << s.stderr_;
    const std::string head = "error: memory limit of 160M would be exceeded by the next "
                             "allocation (peak ";
    const std::string tail = " MiB so far); no output written";
    EXPECT_EQ(s.error.rfind(head, 0), 0u) << s.error;
    ASSERT_GT(s.error.size(), head.size() + tail.size()) << s.error;
    EXPECT_EQ(s.error.substr(s.error.size() - tail.size()), tail) << s.error;
    const int peak = std::stoi(s.error.substr(head.size()));
    EXPECT_LT(peak, 160) << s.error;
    fs::remove_all(dir);
}

// --max-memory is asked for a fast list's packed numbers (16 bytes each, fast_lists.h) before
// they are allocated: 31 M numbers written as "0," (63 MB of text, 503 MB packed) under a 420M
// limit are refused while the peak is still below it (131 MiB in release, 321 MiB under
// AddressSanitizer; without a limit the check peaks at 551 and 867 MiB), with the message of a
// refusal made ahead (the packed lists used to be allocated unasked, and the watchdog then
// reported the limit "exceeded").
TEST(PromptStop, MaxMemoryIsAskedBeforeAFastListIsPacked) {
    const fs::path dir = test::scratch_dir("glint_stop_", "memory_fast_list");
    const fs::path scene = dir / "spheres.yaml";
    {
        std::ofstream out(scene);
        out << "glint: 1\nshapes:\n  - {type: spheres, radii: [1], centers: [";
        const std::string chunk = [] {
            std::string c;
            for (int i = 0; i < 1024; ++i) c += "0,";
            return c;
        }();
        for (int i = 0; i < 30 * 1024 - 1; ++i) out << chunk;
        out << "0, 0, 0]}\n";
    }
    const Stopped s = run_glint("check " + scene.string() + " --max-memory 420M", 0, "", dir);
    EXPECT_EQ(s.code, 5) << s.stderr_;
    const std::string head = "error: memory limit of 420M would be exceeded by the next "
                             "allocation (peak ";
    ASSERT_EQ(s.error.rfind(head, 0), 0u) << s.error;
    const int peak = std::stoi(s.error.substr(head.size()));
    EXPECT_LT(peak, 420) << s.error;
    fs::remove_all(dir);
}

// --max-memory counts glint's own peak. Linux keeps getrusage's ru_maxrss across execve, so a
// glint that a large process forks and execs (this test, holding 256 MiB, as a farm wrapper
// might) used to take its parent's peak for its own and stop at once (exit 5, "peak 300 MiB").
TEST(PromptStop, MaxMemoryCountsOnlyGlintsOwnPeak) {
    const fs::path dir = test::scratch_dir("glint_stop_", "memory_own");
    std::vector<char> ballast(std::size_t{256} << 20);
    for (std::size_t i = 0; i < ballast.size(); i += 4096) ballast[i] = 1; // resident
    const Stopped s = run_glint("render " + std::string(GLINT_SOURCE_DIR) +
                                    "/scenes/default.yaml --width 16 --height 9 --max-memory 200M "
                                    "--progress none -o " +
                                    (dir / "x.exr").string(),
                                0, "", dir);
    EXPECT_EQ(s.code, 0) << s.stderr_;
    EXPECT_TRUE(fs::exists(dir / "x.exr"));
    EXPECT_EQ(ballast[4096], 1);
    fs::remove_all(dir);
}

// A 4096x4096 texture takes seconds to convert (decode, OCIO, make_texture's MIP levels): a
// SIGTERM sent as soon as the handlers are installed lands before or inside the conversion.
// Without a stop inside the conversion it would finish and put its entry into the cache; with
// it, nothing is left: no entry, no temporary, no output.
void write_noise_png(const fs::path& file) {
    std::vector<unsigned char> grey(4096 * 4096 * 3);
    for (std::size_t i = 0; i < grey.size(); ++i)
        grey[i] = static_cast<unsigned char>((i * 2654435761u) >> 24); // not compressible
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(4096, 4096, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, grey.data()));
    out->close();
}

TEST(PromptStop, SigtermDuringATextureConversionLeavesNoEntry) {
    const fs::path dir = test::scratch_dir("glint_stop_", "texture_term");
    write_noise_png(dir / "big.png");
    std::ofstream(dir / "big.yaml")
        << "glint: 1\nimage: {resolution: [32, 24]}\n"
           "camera: {position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "materials: {m: {type: hall, color: {type: image, file: big.png}}}\n"
           "shapes: [{type: sphere, center: [0, 0, 0], radius: 1, material: m}]\n";
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const Stopped s =
        run_glint("render " + (dir / "big.yaml").string() + " -o " + (dir / "x.exr").string(),
                  SIGTERM, "", dir);
    ::unsetenv("XDG_CACHE_HOME");
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"big.png", "big.yaml", "cache"}), std::vector<std::string>{});
    // Entries, their records and temporaries (the source's content-hash record may be left:
    // it is true whether or not the conversion finished).
    std::vector<std::string> cached;
    std::error_code ec;
    const fs::path folder = dir / "cache" / "glint" / "textures";
    for (const fs::path& sub : {folder, folder / "meta"})
        for (const auto& e : fs::directory_iterator(sub, ec))
            if (e.is_regular_file()) cached.push_back(e.path().filename().string());
    EXPECT_EQ(cached, std::vector<std::string>{});
    fs::remove_all(dir);
}

// `glint maketx -o` stopped during its conversion (decode, colour conversion, or the MIP levels'
// banded write: image/oiio/mip_texture.h) says which signal, as a render does, and leaves
// neither FILE nor a temporary (before, the message was the stage's bare "error: stopped").
TEST(PromptStop, SigtermDuringMaketxNamesTheSignalAndWritesNothing) {
    const fs::path dir = test::scratch_dir("glint_stop_", "maketx_term");
    write_noise_png(dir / "big.png");
    const Stopped s =
        run_glint("maketx " + (dir / "big.png").string() + " -o " + (dir / "t.exr").string(),
                  SIGTERM, "", dir);
    EXPECT_EQ(s.code, 143) << s.stderr_;
    EXPECT_EQ(s.error, "error: interrupted by signal 15; no output written") << s.stderr_;
    EXPECT_EQ(files_except(dir, {"big.png"}), std::vector<std::string>{});
    fs::remove_all(dir);
}

// glint maketx takes --max-memory as a render does (it ignored it, and --time-limit): the
// conversion of a 4096 x 4096 texture asks for 32 bytes a pixel (512 MiB) before decoding, which
// a 400M limit refuses at once.
TEST(PromptStop, MaxMemoryRefusesATextureConversionBeforeDecoding) {
    const fs::path dir = test::scratch_dir("glint_stop_", "maketx_memory");
    write_noise_png(dir / "big.png");
    const Stopped s = run_glint("maketx " + (dir / "big.png").string() + " -o " +
                                    (dir / "t.exr").string() + " --max-memory 400M",
                                0, "", dir);
    EXPECT_EQ(s.code, 5) << s.stderr_;
    const std::string head = "error: memory limit of 400M would be exceeded by the next "
                             "allocation (peak ";
    const std::string tail = " MiB so far); no output written";
    EXPECT_EQ(s.error.rfind(head, 0), 0u) << s.error;
    ASSERT_GT(s.error.size(), head.size() + tail.size()) << s.error;
    EXPECT_EQ(s.error.substr(s.error.size() - tail.size()), tail) << s.error;
    EXPECT_EQ(files_except(dir, {"big.png"}), std::vector<std::string>{});
    fs::remove_all(dir);
}
