// Failed writes through the real binary: a write that fails (here: the file size limit,
// RLIMIT_FSIZE, which makes write(2) fail with EFBIG exactly as a full disk fails with ENOSPC)
// exits 4 and leaves nothing under the final name and no temporary; temporaries are unique per
// writer; stale temporaries of dead writers are removed.
#include "image/temporary_file.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";
const std::string k_small = " --width 64 --height 36 --spp 1 --progress none ";

struct GlintRun {
    int code = -1;
    std::string err; // stderr
};

// Runs glint with `args` (split at spaces), stderr captured through a pipe (a pipe is not
// subject to the file size limit). `fsize_limit` > 0: RLIMIT_FSIZE in bytes, SIGXFSZ ignored,
// so that a write past it fails with EFBIG. `before_exec` runs in the child, given its PID.
template <typename BeforeExec>
GlintRun run_glint(const std::string& args, long long fsize_limit, BeforeExec&& before_exec) {
    int fds[2];
    if (::pipe(fds) != 0) return {};
    int go[2]; // the child waits until the parent has prepared for its PID
    if (::pipe(go) != 0) return {};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        ::close(go[1]);
        char c;
        if (::read(go[0], &c, 1) != 1) ::_exit(126);
        ::dup2(fds[1], STDERR_FILENO);
        if (fsize_limit > 0) {
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{static_cast<rlim_t>(fsize_limit), static_cast<rlim_t>(fsize_limit)};
            ::setrlimit(RLIMIT_FSIZE, &limit);
        }
        const std::string cmd = "exec " + std::string(GLINT_BINARY) + " " + args;
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(fds[1]);
    ::close(go[0]);
    before_exec(pid);
    if (::write(go[1], "x", 1) != 1) return {};
    ::close(go[1]);
    GlintRun r;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
        r.err.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

GlintRun run_glint(const std::string& args, long long fsize_limit = 0) {
    return run_glint(args, fsize_limit, [](pid_t) {});
}

fs::path fresh_dir(const std::string& name) {
    return glint::test::scratch_dir("glint_robust_", name);
}

std::vector<std::string> folder_names(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Renders NAME once without a limit to learn its size, then again into a folder of its own with
// the limit one byte below it: the very last write fails.
void expect_last_byte_failure_exits_four(const std::string& name) {
    const fs::path dir = fresh_dir("full_" + name);
    const fs::path ref = dir / "ref" / name;
    fs::create_directories(ref.parent_path());
    const GlintRun first_render = run_glint("render " + k_scene + k_small + "-o " + ref.string());
    ASSERT_EQ(first_render.code, 0) << first_render.err;
    const auto size = static_cast<long long>(fs::file_size(ref));
    const fs::path out = dir / "out" / name;
    fs::create_directories(out.parent_path());
    const GlintRun r = run_glint("render " + k_scene + k_small + "-o " + out.string(), size - 1);
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_NE(r.err.find("error: output \"" + out.string() + "\": cannot write (File too large)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(folder_names(out.parent_path()).empty()) << "no temporary left";
    fs::remove_all(dir);
}

} // namespace

TEST(RobustOutput, PngWriteFailureExitsFourLeavingNothing) {
    expect_last_byte_failure_exits_four("x.png");
}

TEST(RobustOutput, JpegWriteFailureExitsFourLeavingNothing) {
    // libjpeg's own error manager would call exit(1) here and leave its temporary behind.
    expect_last_byte_failure_exits_four("x.jpg");
}

TEST(RobustOutput, TiffWriteFailureExitsFourLeavingNothing) {
    expect_last_byte_failure_exits_four("x.tif");
}

TEST(RobustOutput, ExrWriteFailureExitsFourLeavingNothing) {
    expect_last_byte_failure_exits_four("x.exr");
}

TEST(RobustOutput, JpegTooLargeForLibjpegExitsFour) {
    const fs::path dir = fresh_dir("jpeg_large");
    const fs::path out = dir / "wide.jpg";
    const GlintRun r = run_glint("render " + k_scene + " --width 65501 --height 1 --spp 1 " +
                                 "--progress none -o " + out.string());
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_NE(r.err.find("error: output \"" + out.string() +
                         "\": 65501x1 is too large for JPEG (expected at most 65500 pixels a "
                         "side)"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(folder_names(dir).empty());
    fs::remove_all(dir);
}

TEST(RobustOutput, TemporaryNamesAreUniqueAcrossWritersWithOnePid) {
    // Another host on shared storage (or another PID namespace) whose writer has this PID and
    // is writing its temporary right now: glint must not write into that file nor rename it.
    const fs::path dir = fresh_dir("samepid");
    const fs::path out = dir / "x.exr";
    fs::path theirs;
    const auto occupy = [&](pid_t pid) {
        theirs = dir / (".x.tmp" + std::to_string(pid) + ".exr");
        std::ofstream(theirs) << "another writer's bytes";
    };
    const GlintRun r = run_glint("render " + k_scene + k_small + "-o " + out.string(), 0, occupy);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(contents(theirs), "another writer's bytes");
    EXPECT_NE(contents(out).substr(0, 4), "anot");
    EXPECT_EQ(folder_names(dir), (std::vector<std::string>{theirs.filename().string(), "x.exr"}));
    fs::remove_all(dir);
}

// Two writers of one output in one process (so with one PID, as two hosts' writers may have):
// each temporary is its own file, named ".x.tmp-<16 random hex digits>.exr" and reserved with
// O_EXCL, and neither writer's bytes reach the other's file.
TEST(RobustOutput, TwoWritersWithOnePidGetTheirOwnTemporaries) {
    const fs::path dir = fresh_dir("onepid");
    const std::string out = (dir / "x.exr").string();
    glint::TemporaryFile a(out), b(out);
    EXPECT_NE(a.name(), b.name());
    const std::regex name(R"(\.x\.tmp-[0-9a-f]{16}\.exr)");
    for (const glint::TemporaryFile* t : {&a, &b})
        EXPECT_TRUE(std::regex_match(fs::path(t->name()).filename().string(), name)) << t->name();
    a.write_all("first", 5);
    b.write_all("second", 6);
    b.commit();
    EXPECT_EQ(contents(out), "second");
    EXPECT_EQ(contents(a.name()), "first");
    a.commit();
    EXPECT_EQ(contents(out), "first");
    EXPECT_EQ(folder_names(dir), std::vector<std::string>{"x.exr"});
    fs::remove_all(dir);
}

TEST(RobustOutput, StaleTemporariesOfTheOutputAreRemoved) {
    const fs::path dir = fresh_dir("stale");
    const auto two_hours_ago = fs::file_time_type::clock::now() - std::chrono::hours(2);
    auto make = [&](const std::string& name, bool old) {
        std::ofstream(dir / name) << "left by a killed render";
        if (old) fs::last_write_time(dir / name, two_hours_ago);
    };
    make(".x.tmp4242.exr", true);               // the old naming scheme
    make(".x.tmp-0123456789abcdef.exr", true);  // a writer killed two hours ago
    make(".x.tmp-fedcba9876543210.exr", false); // may be a live writer: kept
    make(".y.tmp-0123456789abcdef.exr", true);  // another output's: not ours to judge
    make(".x.tmp-0123456789abcdef.png", true);  // x.png's, not x.exr's
    const GlintRun first_render =
        run_glint("render " + k_scene + k_small + "-o " + (dir / "x.exr").string());
    ASSERT_EQ(first_render.code, 0) << first_render.err;
    EXPECT_EQ(folder_names(dir), (std::vector<std::string>{
                                     ".x.tmp-0123456789abcdef.png", ".x.tmp-fedcba9876543210.exr",
                                     ".y.tmp-0123456789abcdef.exr", "x.exr"}));
    fs::remove_all(dir);
}

// A temporary's owner is known by its lock, not its age: an unlocked two-minute-old one is a
// dead writer's, a locked two-hour-old one a live writer's (here `flock` holding it).
TEST(RobustOutput, StaleMeansTheWriterIsGoneAsItsLockTells) {
    const fs::path dir = fresh_dir("stale-lock");
    auto make = [&](const std::string& name, std::chrono::seconds age) {
        std::ofstream(dir / name) << "left by a render";
        fs::last_write_time(dir / name, fs::file_time_type::clock::now() - age);
    };
    make(".x.tmp-00000000000000aa.exr", std::chrono::seconds(120));  // SIGKILLed: removed
    make(".x.tmp-00000000000000bb.exr", std::chrono::seconds(7200)); // live, locked: kept
    make(".x.tmp-00000000000000cc.exr", std::chrono::seconds(5));    // just created: kept
    // The live writer: a child process holding the lock until it is killed.
    const fs::path locked = dir / ".x.tmp-00000000000000bb.exr";
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t holder = ::fork();
    ASSERT_GE(holder, 0);
    if (holder == 0) {
        const int fd = ::open(locked.c_str(), O_RDONLY);
        const char ok = fd >= 0 && ::flock(fd, LOCK_EX) == 0 ? '1' : '0';
        (void)!::write(ready[1], &ok, 1);
        for (;;) ::pause();
    }
    struct Reap {
        pid_t pid;
        ~Reap() {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    } reap{holder};
    char ok = '0';
    ASSERT_EQ(::read(ready[0], &ok, 1), 1);
    ASSERT_EQ(ok, '1');
    const GlintRun first_render =
        run_glint("render " + k_scene + k_small + "-o " + (dir / "x.exr").string());
    ASSERT_EQ(first_render.code, 0) << first_render.err;
    EXPECT_EQ(folder_names(dir),
              (std::vector<std::string>{".x.tmp-00000000000000bb.exr",
                                        ".x.tmp-00000000000000cc.exr", "x.exr"}));
    ::close(ready[0]);
    ::close(ready[1]);
    fs::remove_all(dir);
}

// A render that fails while writing over an earlier output leaves that output as it was (the new
// file is written beside it and renamed into place only when complete): writing in place would
// truncate the good frame first. The second render is the same, with a file size limit of 512
// bytes that no image of this size fits in; for an EXR and a PNG.
TEST(RobustOutput, FailedRewriteLeavesThePreviousFileIntact) {
    for (const std::string name : {"frame.exr", "frame.png"}) {
        SCOPED_TRACE(name);
        const fs::path dir = fresh_dir("rewrite_" + name);
        const fs::path out = dir / name;
        const GlintRun first_render =
            run_glint("render " + k_scene + k_small + "-o " + out.string());
        ASSERT_EQ(first_render.code, 0) << first_render.err;
        const std::string before = contents(out);
        ASSERT_GT(before.size(), 512u);
        const GlintRun r = run_glint("render " + k_scene + k_small + "-o " + out.string(), 512);
        EXPECT_EQ(r.code, 4) << r.err;
        EXPECT_EQ(contents(out), before);
        EXPECT_EQ(folder_names(dir), std::vector<std::string>{name}) << "no temporary left";
        fs::remove_all(dir);
    }
}
