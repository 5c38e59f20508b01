// A texture past the pixel limit (issue 17: a 16k x 16k PNG crashed inside the decoder) is
// refused from its header, before decoding (README "Limits").
#include "hostile_input.h"

using namespace glint;
namespace fs = std::filesystem;

TEST(TextureLimits, HugeTextureIsRefusedFromItsHeaderByRenderAndCheck) {
    // A 16384 x 16384 PNG (only its header: the limit is checked before decoding) crashed inside
    // the decoder; the limit is 2^26 pixels.
    const fs::path dir = test::hostile_dir("texture");
    // An IDAT of two bytes: libpng reads the header up to the first IDAT, never its data here.
    std::string png = test::png_up_to_idat_data(16384, 16384);
    test::append_be32(png, test::png_crc32("IDAT\x78\x01"));
    test::append_be32(png, 0);
    png += "IEND";
    test::append_be32(png, test::png_crc32("IEND"));
    test::write_text(dir / "huge.png", png);
    const fs::path file = dir / "huge.yaml";
    test::write_text(file, "glint: 1\nmaterials:\n  m: {type: hall, color: {type: image, file: "
                           "huge.png}}\nshapes: [{type: sphere, material: m}]\n");
    const fs::path out = dir / "huge.exr";
    const test::Cli r = test::run_glint("render '" + file.string() + "' -o '" + out.string() +
                                        "' --width 8 --height 8 -q");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() + ":3:26: error: image texture \"" +
                                 (dir / "huge.png").string() +
                                 "\": 16384x16384 pixels is too large (expected at most "
                                 "67108864 pixels, e.g. 8192x8192)\n");
    EXPECT_FALSE(fs::exists(out));
    // glint check reads the same header and refuses it the same way (README "What `glint
    // check` checks").
    const test::Cli c = test::run_glint("check '" + file.string() + "' -q");
    EXPECT_EQ(c.exit_code, 2) << c.stderr_text;
    EXPECT_EQ(c.stderr_text, r.stderr_text);
}
