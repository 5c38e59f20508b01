// Each test process writes its temporary files into a folder of its own, removed when its tests
// pass: TMPDIR is set to it before the first test, so std::filesystem::temp_directory_path()
// (which reads TMPDIR, [fs.op.temp.dir.path]) in the tests, and in the glint processes they start,
// lands there. Without it the suite left about 1,500 folders in /tmp per run. A failing test's
// files are kept for a post-mortem, and the folder is named on stderr.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

class PrivateTmpdirEnvironment : public ::testing::Environment {
  public:
    void SetUp() override {
        const char* outer = std::getenv("TMPDIR");
        had_outer_ = outer != nullptr;
        if (outer) outer_ = outer;
        std::string pattern = std::string(outer && *outer ? outer : "/tmp") + "/glint-test-XXXXXX";
        if (::mkdtemp(pattern.data()) == nullptr) return; // the tests use the outer one then
        dir_ = pattern;
        ::setenv("TMPDIR", dir_.c_str(), 1);
    }
    void TearDown() override {
        if (dir_.empty()) return;
        // The outer TMPDIR back first: what runs at exit (a static's destructor cleaning up its
        // files) must not meet a folder that is gone.
        if (had_outer_)
            ::setenv("TMPDIR", outer_.c_str(), 1);
        else
            ::unsetenv("TMPDIR");
        if (!::testing::UnitTest::GetInstance()->Passed()) {
            std::fprintf(stderr, "the failed tests' files are kept in %s\n", dir_.c_str());
            return;
        }
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }

  private:
    std::string dir_;
    bool had_outer_ = false;
    std::string outer_;
};

[[maybe_unused]] ::testing::Environment* const k_private_tmpdir =
    ::testing::AddGlobalTestEnvironment(new PrivateTmpdirEnvironment);

} // namespace
