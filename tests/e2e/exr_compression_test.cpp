// EXR compression and channels through the real CLI (--compression, --no-alpha, --half): the
// header read back with OpenEXR says what was asked, lossless methods give identical pixels,
// and a bad method is a usage error. tools/bench writes glint's side of the POV-Ray comparison
// this way, as POV-Ray 3.7's +FE does (half, ZIP, R, G, B; docs/performance.md).
#include "run_glint.h"
#include "scratch_dir.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using glint::test::Cli;
using glint::test::glint_command;
using glint::test::run_glint_command;

const std::string k_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";

Cli run_glint(const std::string& args) {
    return run_glint_command(glint_command() + args + " -q");
}

struct Header {
    Imf::Compression compression = Imf::NUM_COMPRESSION_METHODS;
    std::vector<std::string> channels;
    std::vector<Imf::PixelType> types;
    std::vector<float> red; // the R channel, as float
};

Header read_header(const std::string& path) {
    Imf::InputFile in(path.c_str());
    Header h;
    h.compression = in.header().compression();
    for (auto c = in.header().channels().begin(); c != in.header().channels().end(); ++c) {
        h.channels.push_back(c.name());
        h.types.push_back(c.channel().type);
    }
    const Imath::Box2i dw = in.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, height = dw.max.y - dw.min.y + 1;
    h.red.assign(static_cast<std::size_t>(w) * height, -1.0f);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(h.red.data()), sizeof(float),
                              sizeof(float) * w));
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    return h;
}

} // namespace

TEST(ExrCompression, DefaultIsZipWithCoverageAlphaInFloat) {
    const fs::path dir = glint::test::scratch_dir("glint-exr-compression-", "default");
    const std::string exr = (dir / "a.exr").string();
    ASSERT_EQ(run_glint("render " + k_scene + " --width 8 --height 6 -o " + exr).exit_code, 0);
    const Header h = read_header(exr);
    EXPECT_EQ(h.compression, Imf::ZIP_COMPRESSION);
    EXPECT_EQ(h.channels, (std::vector<std::string>{"A", "B", "G", "R"})); // OpenEXR sorts them
    for (Imf::PixelType t : h.types) EXPECT_EQ(t, Imf::FLOAT);
    fs::remove_all(dir);
}

TEST(ExrCompression, PovRayFormatIsHalfZipWithoutAlpha) {
    // What `povray +FE` writes (measured with oiiotool --info -v: 3 channels, half, "zip").
    const fs::path dir = glint::test::scratch_dir("glint-exr-compression-", "pov");
    const std::string exr = (dir / "p.exr").string();
    ASSERT_EQ(run_glint("render " + k_scene +
                        " --width 8 --height 6 --half --compression zip:4 --no-alpha -o " + exr)
                  .exit_code,
              0);
    const Header h = read_header(exr);
    EXPECT_EQ(h.compression, Imf::ZIP_COMPRESSION);
    EXPECT_EQ(h.channels, (std::vector<std::string>{"B", "G", "R"}));
    for (Imf::PixelType t : h.types) EXPECT_EQ(t, Imf::HALF);
    fs::remove_all(dir);
}

TEST(ExrCompression, EveryLosslessMethodKeepsThePixels) {
    const fs::path dir = glint::test::scratch_dir("glint-exr-compression-", "lossless");
    const std::pair<const char*, Imf::Compression> methods[] = {{"none", Imf::NO_COMPRESSION},
                                                                {"rle", Imf::RLE_COMPRESSION},
                                                                {"zips:9", Imf::ZIPS_COMPRESSION},
                                                                {"zip:9", Imf::ZIP_COMPRESSION},
                                                                {"piz", Imf::PIZ_COMPRESSION}};
    const std::string base = (dir / "zip1.exr").string();
    ASSERT_EQ(run_glint("render " + k_scene + " --width 16 --height 9 -o " + base).exit_code, 0);
    const std::vector<float> expected = read_header(base).red;
    for (const auto& [name, method] : methods) {
        const std::string exr = (dir / (std::string(name).substr(0, 4) + ".exr")).string();
        ASSERT_EQ(run_glint("render " + k_scene + " --width 16 --height 9 --compression " + name +
                            " -o " + exr)
                      .exit_code,
                  0)
            << name;
        const Header h = read_header(exr);
        EXPECT_EQ(h.compression, method) << name;
        EXPECT_EQ(h.red, expected) << name; // bit for bit: every method here is lossless
    }
    fs::remove_all(dir);
}

TEST(ExrCompression, UnknownMethodOrLevelIsAUsageError) {
    for (const char* bad : {"zip:0", "zip:10", "zip:", "piz:4", "dwaa", "ZIP"}) {
        const Cli r = run_glint("render " + k_scene + " --compression " + bad + " -o x.exr");
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(r.stderr_text, "error: option --compression \"" + std::string(bad) +
                                     "\": expected one of none, rle, zips[:LEVEL], "
                                     "zip[:LEVEL], piz (LEVEL 1 to 9)\n")
            << bad;
    }
}
