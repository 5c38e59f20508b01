// The test binaries run LeakSanitizer's check when the tests are done rather than at exit, for
// the reason src/cli/leak_check.h gives for the CLI: at exit the threads of TBB, OpenImageIO and
// the libraries it loads are ending, and one ending under LSan's tracer can crash it. A global
// environment's TearDown runs after the last test, with those threads alive and idle.
#include "cli/leak_check.h"

#include <gtest/gtest.h>

namespace {

class LeakCheckEnvironment : public ::testing::Environment {
  public:
    void TearDown() override { glint::cli::check_leaks_before_exit(); }
};

// gtest takes ownership; adding an environment from a global initializer is documented
// ("Global Set-Up and Tear-Down", GoogleTest advanced guide).
[[maybe_unused]] ::testing::Environment* const k_leak_check =
    ::testing::AddGlobalTestEnvironment(new LeakCheckEnvironment);

} // namespace
