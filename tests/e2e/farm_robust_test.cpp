// What a farm job leaves on disk when things go wrong, through the real binary: --skip-existing
// trusts only outputs that read back complete; a damaged checkpoint is moved aside instead of
// failing every retry; checkpoints are never taken for finished frames; a signal after a frame
// was rendered no longer throws it away; a stop between frames says what was written.
#include "glint/core/sha256.h"
#include "glint/image/exr_file.h"

#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/glass.yaml";
const std::string k_small = " --width 32 --height 18 --progress none ";
// About a second a frame on one thread: long enough to act while it renders.
const std::string k_big = " --width 400 --height 225 --spp 2 --threads 1 --progress none ";

// A glint process whose stderr is a pipe read here.
struct Child {
    pid_t pid = -1;
    int err = -1;     // read end of its stderr
    int filler = -1;  // a non-blocking write end of the same pipe (its own file description)
    std::string text; // stderr read so far
};

Child spawn(const std::string& args) {
    Child c;
    int fds[2];
    if (::pipe(fds) != 0) return c;
    ::fcntl(fds[0], F_SETPIPE_SZ, 4096); // one page: easy to fill
    c.filler = ::open(("/proc/self/fd/" + std::to_string(fds[1])).c_str(), O_WRONLY | O_NONBLOCK);
    c.pid = ::fork();
    if (c.pid == 0) {
        ::dup2(fds[1], STDERR_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        const std::string cmd = "exec " + std::string(GLINT_BINARY) + " " + args;
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(fds[1]);
    c.err = fds[0];
    return c;
}

// Reads stderr until it contains `needle` (or ends).
bool read_until(Child& c, const std::string& needle) {
    char buf[4096];
    while (c.text.find(needle) == std::string::npos) {
        const ssize_t n = ::read(c.err, buf, sizeof buf);
        if (n <= 0) return false;
        c.text.append(buf, static_cast<std::size_t>(n));
    }
    return true;
}

// Reads the rest of stderr (the filler bytes removed) and returns the exit status.
int finish(Child& c) {
    if (c.filler >= 0) ::close(c.filler);
    c.filler = -1;
    char buf[4096];
    for (ssize_t n; (n = ::read(c.err, buf, sizeof buf)) > 0;)
        c.text.append(buf, static_cast<std::size_t>(n));
    ::close(c.err);
    c.text.erase(std::remove(c.text.begin(), c.text.end(), '\x01'), c.text.end());
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run(const std::string& args, std::string* err = nullptr) {
    Child c = spawn(args);
    const int code = finish(c);
    if (err) *err = c.text;
    return code;
}

// True once the child's main thread sits in write(2, ...): the kernel says so in
// /proc/PID/syscall ("<number> <first argument> ...").
bool blocked_writing_stderr(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/syscall");
    long number = -1;
    std::string fd;
    in >> number >> fd;
    return number == SYS_write && fd == "0x2";
}

// Sends `sig` to a render after its frame is rendered but before any output is written: its
// stderr is filled once it started rendering, so its next log line (the render summary) blocks
// until the signal has arrived. Returns the exit status; `err` gets stderr.
int signal_after_render(const std::string& args, int sig, std::string& err) {
    Child c = spawn(args);
    if (!read_until(c, "info: rendering")) return finish(c);
    const char one = '\x01';
    while (::write(c.filler, &one, 1) == 1) {
    }
    for (int i = 0; i < 6000 && !blocked_writing_stderr(c.pid); ++i) // up to 60 s
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ::kill(c.pid, sig);
    const int code = finish(c);
    err = c.text;
    return code;
}

fs::path fresh_dir(const std::string& name) {
    return test::scratch_dir("glint_farm_robust_", name);
}

void truncate_to(const fs::path& file, std::uintmax_t size) {
    fs::resize_file(file, size);
}

bool has(const std::string& text, const std::string& needle) {
    return text.find(needle) != std::string::npos;
}

bool finite_and_complete_exr(const fs::path& file) {
    const ExrImage image = read_exr_file(file.string());
    for (float v : image.film.rgb)
        if (!std::isfinite(v)) return false;
    const auto it = image.attributes.find("glint:complete");
    return it != image.attributes.end() && it->second == "1";
}

} // namespace

TEST(FarmRobust, SkipExistingRendersDamagedOutputsAgain) {
    const fs::path dir = fresh_dir("skip");
    const std::string outs = " -o " + (dir / "f.#.exr").string() + " -o " +
                             (dir / "g.#.png").string() + " -o " + (dir / "h.#.jpg").string();
    ASSERT_EQ(run("render " + k_scene + k_small + "--frames 1-4" + outs), 0);
    truncate_to(dir / "f.1.exr", fs::file_size(dir / "f.1.exr") / 2); // header intact
    truncate_to(dir / "g.2.png", 50);                                 // a stub
    truncate_to(dir / "h.3.jpg", fs::file_size(dir / "h.3.jpg") - 100);
    const auto untouched = fs::last_write_time(dir / "g.4.png");
    std::string err;
    ASSERT_EQ(run("render " + k_scene + k_small + "--frames 1-4 --skip-existing" + outs, &err), 0);
    EXPECT_TRUE(has(err, "info: frame 4: complete outputs exist, skipped")) << err;
    for (const char* frame : {"frame 1:", "frame 2:", "frame 3:"})
        EXPECT_FALSE(has(err, std::string("info: ") + frame + " complete outputs exist")) << err;
    EXPECT_TRUE(has(err, "info: wrote " + (dir / "f.1.exr").string())) << err;
    EXPECT_TRUE(has(err, "info: wrote " + (dir / "g.2.png").string())) << err;
    EXPECT_TRUE(has(err, "info: wrote " + (dir / "h.3.jpg").string())) << err;
    EXPECT_EQ(fs::last_write_time(dir / "g.4.png"), untouched);
    // A frame rendered again is the frame (the scene is not animated).
    EXPECT_EQ(fs::file_size(dir / "f.1.exr"), fs::file_size(dir / "f.4.exr"));
    EXPECT_EQ(fs::file_size(dir / "g.2.png"), fs::file_size(dir / "g.4.png"));
    EXPECT_EQ(fs::file_size(dir / "h.3.jpg"), fs::file_size(dir / "h.4.jpg"));
    // An EXR of another size is no output of this frame either.
    ASSERT_EQ(run("render " + k_scene + " --width 16 --height 9 --progress none -o " +
                  (dir / "f.4.exr").string()),
              0);
    ASSERT_EQ(run("render " + k_scene + k_small + "--frame 4 --skip-existing" + outs, &err), 0);
    EXPECT_FALSE(has(err, "skipped")) << err;
    fs::remove_all(dir);
}

TEST(FarmRobust, CorruptCheckpointIsMovedAsideAndTheFrameRendered) {
    const fs::path dir = fresh_dir("corrupt");
    const std::string out = (dir / "r.exr").string(), cp = out + ".checkpoint.exr";
    { std::ofstream(cp) << "half a checkpoint"; }
    std::string err;
    ASSERT_EQ(run("render " + k_scene + k_small + "--resume -o " + out, &err), 0) << err;
    EXPECT_TRUE(has(err, "warning: " + cp + ": corrupt (image \"" + cp + "\": cannot be read ("))
        << err;
    EXPECT_TRUE(has(err, "); moved to " + cp + ".corrupt, rendering from scratch\n")) << err;
    EXPECT_FALSE(fs::exists(cp));
    std::ifstream aside(cp + ".corrupt");
    std::string kept;
    std::getline(aside, kept);
    EXPECT_EQ(kept, "half a checkpoint");
    EXPECT_TRUE(finite_and_complete_exr(out));
    fs::remove_all(dir);
}

TEST(FarmRobust, CheckpointWithNonFinitePixelsIsRejected) {
    // A checkpoint of this 16x16 frame (one 32-pixel tile, finished) whose settings match but
    // which holds an Inf: resuming from it would put the Inf into the output.
    const fs::path dir = fresh_dir("inf");
    const std::string scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";
    const std::string out = (dir / "r.exr").string(), cp = out + ".checkpoint.exr";
    Film film(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) film.set_pixel(x, y, Color(0.5f));
    film.set_pixel(3, 4, Color(std::numeric_limits<float>::infinity()));
    // The settings name the scene by content: SHA-256 over its one input file's SHA-256.
    std::ifstream in(scene, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    Sha256 file, all;
    file.update(bytes.str());
    all.update(file.hex() + "\n");
    ExrWriteSettings s;
    s.attributes = {
        {"glint:checkpoint", "1"},
        {"glint:frame_settings", "scene sha256:" + all.hex() + " frame 0 16x16 spp 1 seed 0"},
        {"glint:tiles_done", "1"}};
    write_exr_file(cp, film, s);
    std::string err;
    ASSERT_EQ(run("render " + scene + " --width 16 --height 16 --spp 1 --progress none " +
                      "--resume -o " + out,
                  &err),
              0)
        << err;
    EXPECT_TRUE(has(err, "warning: " + cp + ": corrupt (it holds non-finite pixels); moved to " +
                             cp + ".corrupt, rendering from scratch\n"))
        << err;
    EXPECT_TRUE(finite_and_complete_exr(out));
    fs::remove_all(dir);
}

TEST(FarmRobust, ACheckpointIsNoCompleteOutput) {
    const fs::path dir = fresh_dir("cpmerge");
    const std::string out = (dir / "r.exr").string(), cp = out + ".checkpoint.exr";
    Child c = spawn("render " + k_scene + k_big + "-o " + out);
    ASSERT_TRUE(read_until(c, "info: rendering"));
    ::kill(c.pid, SIGUSR1); // the render stops at its next tile

    ASSERT_EQ(finish(c), 75) << c.text;
    ASSERT_TRUE(fs::exists(cp)) << c.text;
    const auto attributes = read_exr_attributes(cp);
    EXPECT_EQ(attributes.count("glint:complete"), 0u);
    EXPECT_EQ(attributes.at("glint:checkpoint"), "1");
    std::string err;
    EXPECT_EQ(run("merge -o " + (dir / "m.exr").string() + " " + cp, &err), 2);
    EXPECT_TRUE(has(err, "error: tile \"" + cp +
                             "\": a checkpoint of an unfinished render, not a complete glint "
                             "output\n"))
        << err;
    EXPECT_FALSE(fs::exists(dir / "m.exr"));
    fs::remove_all(dir);
}

TEST(FarmRobust, Sigusr1AfterTheRenderWritesTheFinishedFrame) {
    const fs::path dir = fresh_dir("usr1late");
    const std::string out = (dir / "r.exr").string();
    std::string err;
    EXPECT_EQ(signal_after_render("render " + k_scene + k_big + "-o " + out, SIGUSR1, err), 0)
        << err;
    EXPECT_TRUE(has(err, "info: wrote " + out + "\n")) << err;
    EXPECT_TRUE(has(err, "info: signal 10 arrived after frame 0 was rendered: its outputs were "
                         "written first\n"))
        << err;
    EXPECT_TRUE(finite_and_complete_exr(out));
    EXPECT_FALSE(fs::exists(out + ".checkpoint.exr")) << "no checkpoint of a finished frame";
    fs::remove_all(dir);
}

TEST(FarmRobust, SigtermAfterTheRenderWritesEveryOutputOfTheFrame) {
    const fs::path dir = fresh_dir("termlate");
    const std::string exr = (dir / "r.exr").string(), png = (dir / "r.png").string();
    std::string err;
    EXPECT_EQ(
        signal_after_render("render " + k_scene + k_big + "-o " + exr + " -o " + png, SIGTERM, err),
        0)
        << err;
    EXPECT_TRUE(has(err, "info: wrote " + exr + "\n")) << err;
    EXPECT_TRUE(has(err, "info: wrote " + png + "\n")) << err;
    EXPECT_TRUE(has(err, "info: signal 15 arrived after frame 0 was rendered: its outputs were "
                         "written first\n"))
        << err;
    EXPECT_TRUE(finite_and_complete_exr(exr));
    EXPECT_TRUE(fs::exists(png));
    fs::remove_all(dir);
}

TEST(FarmRobust, SigtermBetweenFramesSaysWhatWasWritten) {
    const fs::path dir = fresh_dir("termframes");
    const std::string first = (dir / "f.1.exr").string();
    Child c = spawn("render " + k_scene + k_big + "--frames 1-2 -o " + (dir / "f.#.exr").string());
    ASSERT_TRUE(read_until(c, "info: wrote " + first + "\n")) << c.text;
    ::kill(c.pid, SIGTERM); // frame 2 takes about a second to render
    EXPECT_EQ(finish(c), 143) << c.text;
    EXPECT_TRUE(has(c.text, "error: interrupted by signal 15; frame 2 not written; written "
                            "before: " +
                                first + "\n"))
        << c.text;
    EXPECT_TRUE(finite_and_complete_exr(first));
    EXPECT_FALSE(fs::exists(dir / "f.2.exr"));
    fs::remove_all(dir);
}
