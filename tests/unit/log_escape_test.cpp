// Untrusted strings in log lines (issue 17): a scene name with a newline or an ANSI escape must
// not forge a log line or reach the terminal raw; the logger escapes control characters.
#include "hostile_input.h"

#include <algorithm>

using namespace glint;
namespace fs = std::filesystem;

TEST(LogEscaping, ControlCharactersInSceneStringsAreEscapedInTheLog) {
    // A material name with a newline and an ANSI escape: one error line, no raw escape.
    const fs::path dir = test::hostile_dir("escape");
    const fs::path file = dir / "forge.yaml";
    test::write_text(file, "glint: 1\nshapes: [{type: sphere, material: \"x\\nglint: info: "
                           "forged\\e[31m\"}]\n");
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find('\x1b'), std::string::npos) << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("x\\nglint: info: forged\\x1b[31m"), std::string::npos)
        << r.stderr_text;
}
