// glint render --bare-embree through the real CLI: the frame is rendered plainly (the image and
// the rate compared), then again recording every query, and the recording is traced through
// bare Embree. The recording render must make the same ray tree as the plain one (its ray
// counters are compared and reported as same_rays), and the plain render's image is the output.
#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using glint::test::Cli;
using glint::test::glint_command;
using glint::test::run_glint_command;

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";

Cli run_glint(const std::string& args) {
    return run_glint_command(glint_command() + args + " --progress none");
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The number after "KEY": in the stats JSON (flat enough for a search).
double number_after(const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return -1.0;
    return std::stod(json.substr(at + key.size() + 4));
}

} // namespace

TEST(BareEmbree, ComparesThePlainRenderOverTheSameQueries) {
    const fs::path dir = glint::test::scratch_dir("glint-bare-embree-", "same");
    const std::string exr = (dir / "b.exr").string(), plain = (dir / "p.exr").string();
    const std::string stats = (dir / "b.json").string();
    const Cli r =
        run_glint("render " + k_scene + " --width 32 --height 24 --spp 1 --threads 2 -o " + exr +
                  " --bare-embree --stats " + stats);
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    const std::string json = read_text(stats);
    EXPECT_NE(json.find("\"same_rays\": true"), std::string::npos) << json;
    // Every counted ray that reached Embree is one recorded query: camera (1 sample per
    // pixel, 32 x 24 pixels), shadow and secondary rays, less those rejected before Embree.
    EXPECT_EQ(number_after(json, "camera"), 32.0 * 24.0);
    EXPECT_EQ(number_after(json, "queries"),
              number_after(json, "camera") + number_after(json, "shadow") +
                  number_after(json, "secondary") - number_after(json, "invalid"));
    EXPECT_GT(number_after(json, "shadow"), 0.0);
    EXPECT_GT(number_after(json, "recording_render_seconds"), 0.0);
    EXPECT_NE(r.stderr_text.find("of that rate (the recording render took"), std::string::npos)
        << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find("warning"), std::string::npos) << r.stderr_text;
    // The written image is the plain render's: identical to a render without --bare-embree.
    ASSERT_EQ(run_glint("render " + k_scene + " --width 32 --height 24 --spp 1 --threads 2 -q -o " +
                        plain)
                  .exit_code,
              0);
    const Cli d = run_glint("diff " + exr + " " + plain + " --threshold 0 --max-fraction 0");
    EXPECT_EQ(d.exit_code, 0) << d.stderr_text;
    fs::remove_all(dir);
}
