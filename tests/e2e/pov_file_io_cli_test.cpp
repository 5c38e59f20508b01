// POV-Ray file I/O through the CLI (docs/povray-import.md "File I/O"): a scene that writes
// renders without a file appearing, with the one log line per file; a data file it reads is an
// input, so an output naming it is refused as for includes (issue 17's rule).
#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

using glint::test::Cli;
using glint::test::glint_command;
using glint::test::run_glint_command;

Cli run_glint(const fs::path& dir, const std::string& args) {
    return run_glint_command("cd '" + dir.string() + "' && timeout 60 " + glint_command() + args);
}

} // namespace

TEST(PovFileIoCli, AWritingSceneRendersAndLeavesNoFile) {
    const fs::path dir = glint::test::scratch_dir("glint-pov-fileio-cli-", "write");
    std::ofstream(dir / "w.pov") << "#version 3.7;\n"
                                    "#fopen F \"made.txt\" write\n"
                                    "#write (F, 0.5)\n"
                                    "#fclose F\n"
                                    "#fopen F \"made.txt\" read\n"
                                    "#read (F, R)\n"
                                    "camera { location -3*z look_at 0 }\n"
                                    "light_source { -9*z, 1 }\n"
                                    "sphere { 0, R pigment { rgb 1 } }\n";
    const Cli r = run_glint(dir, "render w.pov -o out.exr --width 8 --height 8 --progress none");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_TRUE(fs::exists(dir / "out.exr"));
    EXPECT_FALSE(fs::exists(dir / "made.txt"));
    EXPECT_NE(r.stderr_text.find("w.pov:2:1: #fopen: \"made.txt\": 3 bytes kept in memory for "
                                 "this parse, not written to disk (a scene never writes files)"),
              std::string::npos)
        << r.stderr_text;
}

TEST(PovFileIoCli, OutputsMayNotNameADataFileTheSceneReads) {
    const fs::path dir = glint::test::scratch_dir("glint-pov-fileio-cli-", "input");
    std::ofstream(dir / "radius.txt") << "0.5\n";
    std::ofstream(dir / "s.pov") << "#version 3.7;\n"
                                    "#fopen F \"radius.txt\" read\n"
                                    "#read (F, R)\n"
                                    "camera { location -3*z look_at 0 }\n"
                                    "sphere { 0, R pigment { rgb 1 } }\n";
    const Cli r = run_glint(dir, "render s.pov -o out.exr --stats radius.txt -q");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: option --stats \"radius.txt\": is an input of the scene (" +
                                 fs::canonical(dir).string() +
                                 "/radius.txt); refusing to replace it (expected a file the "
                                 "render does not read)\n");
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
    std::ifstream in(dir / "radius.txt");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "0.5\n");
}
