// EXR files whose header claims more than the file holds (issue 17; found by fuzz_exr): every
// reader of an EXR (glint diff here; merge and --resume read through the same function) refuses
// them with exit 2 and a message naming what the header claims, before allocating it. The
// render runs under a 400 MB address-space cap, which the claimed sizes exceed: before the
// checks, the same files ended in std::bad_alloc (exit 1, "internal") or took gigabytes.
#include "run_glint.h"
#include "scratch_dir.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using glint::test::Cli;
using glint::test::CliOutput;
using glint::test::glint_command;
using glint::test::run_capturing_stdout;
using glint::test::run_glint_command;

// The 400 MB cap; not under AddressSanitizer, whose shadow memory needs far more address space
// (the messages are checked there all the same).
#if defined(__SANITIZE_ADDRESS__)
const std::string k_memory_cap;
#else
const std::string k_memory_cap = "ulimit -v 400000; ";
#endif

std::vector<char> read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<char>& b) {
    std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

// The offset of the int32 size that follows attribute `name` of type `type` in the header.
std::size_t size_field_of(const std::vector<char>& b, const std::string& name,
                          const std::string& type) {
    const std::string key = name + std::string(1, '\0') + type + std::string(1, '\0');
    const auto it = std::search(b.begin(), b.end(), key.begin(), key.end());
    EXPECT_NE(it, b.end()) << name;
    return static_cast<std::size_t>(it - b.begin()) + key.size();
}

void put_int(std::vector<char>& b, std::size_t at, std::int32_t v) {
    std::memcpy(&b[at], &v, 4); // EXR is little-endian, as this machine
}

// A glint EXR of 8x6 pixels (with the options `extra`, e.g. an AOV), and `glint diff` of a
// patched copy against it, capped at 400 MB.
Cli diff_patched(const std::string& name, void (*patch)(std::vector<char>&), fs::path& bad,
                 const std::string& extra = "") {
    const fs::path dir = glint::test::scratch_dir("glint-exr-hostile-", name);
    const fs::path good = dir / "good.exr";
    bad = dir / "bad.exr";
    EXPECT_EQ(run_glint_command(glint_command() + "render '" + GLINT_SOURCE_DIR +
                                "/scenes/default.yaml' --width 8 --height 6 -q " + extra + " -o '" +
                                good.string() + "'")
                  .exit_code,
              0);
    std::vector<char> bytes = read_bytes(good);
    patch(bytes);
    write_bytes(bad, bytes);
    return run_glint_command(k_memory_cap + glint_command() + "diff '" + bad.string() + "' '" +
                             good.string() + "'");
}

TEST(ExrHostile, AnAttributeLargerThanTheFileIsRefusedBeforeItIsRead) {
    fs::path bad;
    const Cli r = diff_patched(
        "attribute",
        [](std::vector<char>& b) {
            put_int(b, size_field_of(b, "glint:frame_settings", "string"), 1886601604);
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    const std::size_t left =
        fs::file_size(bad) - (size_field_of(read_bytes(bad), "glint:frame_settings", "string") + 4);
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (attribute \"glint:frame_settings\" claims "
                                 "1886601604 bytes; the file has " +
                                 std::to_string(left) + " left)\n");
}

TEST(ExrHostile, AWindowMoreThanTheFileCanHoldIsRefused) {
    fs::path bad;
    const Cli r = diff_patched(
        "window",
        [](std::vector<char>& b) {
            // Both windows 2^20 x 96: 1e8 pixels of R, G, B, A from a file of about 2 KB (6
            // ZIP chunks of 16 lines whose offsets OpenEXR reads from the bytes that follow), so
            // only glint's check stands between the header and 1.6 GB of buffers.
            for (const char* w : {"dataWindow", "displayWindow"}) {
                const std::size_t at = size_field_of(b, w, "box2i") + 4;
                put_int(b, at + 8, (1 << 20) - 1);
                put_int(b, at + 12, 95);
            }
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (the header claims 100663296 pixels of 4 "
                                 "channels, more than " +
                                 std::to_string(fs::file_size(bad)) + " bytes can hold)\n");
}

TEST(ExrHostile, AWindowBeyondTheImageLimitIsRefused) {
    fs::path bad;
    const Cli r = diff_patched(
        "limit",
        [](std::vector<char>& b) {
            const std::size_t at = size_field_of(b, "displayWindow", "box2i") + 4;
            put_int(b, at + 8, 65535);
            put_int(b, at + 12, 65535);
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (a window of 4294967296 pixels; glint reads "
                                 "at most 268435456)\n");
}

} // namespace

namespace {

TEST(ExrHostile, AFixedSizeAttributeOfAnotherSizeIsRefused) {
    // OpenEXR reads a box2i's 16 bytes and parses what follows as further attributes; a size of
    // 528 made it take 9.4 s and 1.8 GB (found by fuzz_exr).
    fs::path bad;
    const Cli r = diff_patched(
        "fixed",
        [](std::vector<char>& b) { put_int(b, size_field_of(b, "displayWindow", "box2i"), 528); },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (attribute \"displayWindow\" of type box2i "
                                 "has 528 bytes, not 16)\n");
}

TEST(ExrHostile, AnUnknownCompressionMethodIsRefused) {
    // The method's byte went into OpenEXR's enum unchecked: UBSan's invalid enum value (found by
    // fuzz_exr with 115).
    fs::path bad;
    const Cli r = diff_patched(
        "method",
        [](std::vector<char>& b) { b[size_field_of(b, "compression", "compression") + 4] = 115; },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (attribute \"compression\": compression "
                                 "method 115 does not exist)\n");
}

TEST(ExrHostile, AHeaderWithoutADisplayWindowIsRefused) {
    // OpenEXR puts its default 64 x 64 window in place of a missing one, so the size checks had
    // nothing to compare: a 484-byte file with a data window of 8 x 16,646,145 pixels and no
    // display window cost 5.2 GB and 11 s (found by fuzz_exr). Here: the display window renamed
    // (an attribute OpenEXR keeps and ignores) and a data window of 2^20 x 96, whose buffers
    // exceed the 400 MB cap.
    fs::path bad;
    const Cli r = diff_patched(
        "display",
        [](std::vector<char>& b) {
            const std::size_t window = size_field_of(b, "dataWindow", "box2i") + 4;
            put_int(b, window + 8, (1 << 20) - 1);
            put_int(b, window + 12, 95);
            const std::string name = "displayWindow";
            const auto at = std::search(b.begin(), b.end(), name.begin(), name.end());
            ASSERT_NE(at, b.end());
            *(at + static_cast<std::ptrdiff_t>(name.size()) - 1) = 'X';
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (the header has no displayWindow)\n");
}

TEST(ExrHostile, AHugeDisplayWindowCostsOnlyTheDataWindowUntilTheFrameIsNeeded) {
    // A display window of 16384 x 16384 pixels (2^28, the image limit) around the 8 x 6 data
    // window of a valid file. Every reader allocated the display window, 3.2 GB of colour and
    // coverage (found by fuzz_exr: a 592-byte file with a 1656 x 131073 display window cost
    // glint diff 2.56 GB); now only what the file holds is read, and the frame is allocated where
    // a command needs it, after the sizes and the tiles' coverage are checked. Under the 400 MB
    // cap: a diff against an 8 x 6 image and a merge of this one tile are refused for what they
    // are, and a diff with itself compares without filling the frame in.
    fs::path bad;
    const Cli diff = diff_patched(
        "display-window",
        [](std::vector<char>& b) {
            const std::size_t at = size_field_of(b, "displayWindow", "box2i") + 4;
            put_int(b, at + 8, 16383);
            put_int(b, at + 12, 16383);
        },
        bad);
    EXPECT_EQ(diff.exit_code, 2) << diff.stderr_text;
    EXPECT_EQ(diff.stderr_text, "error: images differ in size: 16384x16384 and 8x6\n");
#if !defined(__SANITIZE_ADDRESS__) // 2^28 pixels compared: 3 s, and 80 s under ASan
    // Compared with itself it is 2^28 pixels, almost all of them outside what the file holds, and
    // the comparison runs over them without filling them in.
    const CliOutput same = run_capturing_stdout(k_memory_cap + glint_command() + "diff '" +
                                                bad.string() + "' '" + bad.string() + "' 2>&1");
    EXPECT_EQ(same.exit_code, 0) << same.output;
    EXPECT_EQ(same.output.substr(0, same.output.find('\n')), "16384x16384") << same.output;
#endif
    const Cli merge =
        run_glint_command(k_memory_cap + glint_command() + "merge -o '" +
                          (bad.parent_path() / "frame.exr").string() + "' '" + bad.string() + "'");
    EXPECT_EQ(merge.exit_code, 2) << merge.stderr_text;
    EXPECT_EQ(merge.stderr_text,
              "error: glint merge: pixel 8,0 is in no tile (the frame is incomplete)\n");
    EXPECT_FALSE(fs::exists(bad.parent_path() / "frame.exr"));
#if !defined(__SANITIZE_ADDRESS__)
    // A conversion asks for the whole frame, 4 GB of colour and coverage: under the cap that is a
    // resource limit (exit 5), not an internal error, and nothing is written.
    const fs::path png = bad.parent_path() / "frame.png";
    const Cli convert = run_glint_command(k_memory_cap + glint_command() + "convert '" +
                                          bad.string() + "' -o '" + png.string() + "'");
    EXPECT_EQ(convert.exit_code, 5) << convert.stderr_text;
    EXPECT_TRUE(
        convert.stderr_text.starts_with("error: out of memory: an allocation failed (peak "))
        << convert.stderr_text;
    EXPECT_FALSE(fs::exists(png));
#endif
}

TEST(ExrHostile, AHeaderWithoutACompressionIsRefused) {
    // OpenEXR assumes ZIP for a header without its required compression, and the size check had
    // no method to bound the data window by: a 375-byte file of a 7,077,896 x 6 data window cost
    // 841 MB and 4.9 s, over 20 s under ASan (found by fuzz_exr; the file is in
    // tests/fuzz/regressions/exr). Here: the compression's name and type changed, and a data
    // window of 2^20 x 96, whose buffers exceed the 400 MB cap.
    fs::path bad;
    const Cli r = diff_patched(
        "compression",
        [](std::vector<char>& b) {
            for (const char* w : {"dataWindow", "displayWindow"}) {
                const std::size_t at = size_field_of(b, w, "box2i") + 4;
                put_int(b, at + 8, (1 << 20) - 1);
                put_int(b, at + 12, 95);
            }
            // "compression\0compression\0" becomes "compressioX\0compressioX\0": an attribute
            // of an unknown type, which OpenEXR keeps and ignores, as in the fuzzer's file.
            const std::size_t size = size_field_of(b, "compression", "compression");
            b[size - 14] = 'X';
            b[size - 2] = 'X';
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (the header has no compression)\n");
}

TEST(ExrHostile, ALayerListNamingAChannelTwiceIsRefused) {
    // glint's list of AOV layers ("glint:layers": channels by ',', layers by ';') names each
    // channel once; a list naming one N times made every reader allocate N buffers of the data
    // window, which the file's size does not bound.
    fs::path bad;
    const Cli r = diff_patched(
        "layers",
        [](std::vector<char>& b) {
            const std::string list = "N.X,N.Y,N.Z";
            const auto at = std::search(b.begin(), b.end(), list.begin(), list.end());
            ASSERT_NE(at, b.end());
            *(at + 6) = 'X'; // N.X,N.X,N.Z
        },
        bad, "--aov normal");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text,
              "error: image \"" + bad.string() +
                  "\": cannot be read (its layer list names channel \"N.X\" twice)\n");
}

TEST(ExrHostile, AWindowOfTwoToTheSixtyFourPixelsIsCountedExactly) {
    // Windows from -2^31 to 2^31 - 1 on both axes: 2^64 pixels, one past a 64-bit integer. The
    // count overflowed (UBSan signed overflow, found by fuzz_exr; in a release build it wrapped
    // to 0 and the message said the window was empty).
    fs::path bad;
    const Cli r = diff_patched(
        "two-to-the-64",
        [](std::vector<char>& b) {
            for (const char* w : {"dataWindow", "displayWindow"}) {
                const std::size_t at = size_field_of(b, w, "box2i") + 4;
                put_int(b, at, INT32_MIN);
                put_int(b, at + 4, INT32_MIN);
                put_int(b, at + 8, INT32_MAX);
                put_int(b, at + 12, INT32_MAX);
            }
        },
        bad);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                 "\": cannot be read (a window of 18446744073709551616 pixels; "
                                 "glint reads at most 268435456)\n");
}

TEST(ExrHostile, ADataWindowFarFromTheOriginIsReadWithoutPointerOverflow) {
    // tests/fuzz/regressions/exr/window-origin-pointer-overflow.exr (found by fuzz_exr): a
    // 15421 x 1 data window at (1010565120, 1010580540). Its frame buffer's base, pixel (0, 0),
    // lay so far before the buffer that forming the pointer overflowed the address space (UBSan:
    // pointer-overflow in the ASan suite's reads); now it is formed in integers. The pixels are
    // then what OpenEXR refuses.
    const std::string file = std::string(GLINT_SOURCE_DIR) +
                             "/tests/fuzz/regressions/exr/window-origin-pointer-overflow.exr";
    const Cli r =
        run_glint_command(k_memory_cap + glint_command() + "diff '" + file + "' '" + file + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "error: image \"" + file +
                                 "\": cannot be read (Error reading pixel data from image file \"" +
                                 file + "\". Unexpected data block y coordinate.)\n");
}

// DWAA and DWAB had no bound (the check was skipped): a header of either could claim 2^28
// pixels from a few bytes. Here the window of AWindowMoreThanTheFileCanHoldIsRefused, with the
// compression byte set to each (8, 9): 1e8 pixels of 4 channels exceed even DWA's 66,048:1.
TEST(ExrHostile, ADwaWindowMoreThanTheFileCanHoldIsRefused) {
    for (const char method : {char{8}, char{9}}) {
        static char chosen = 0;
        chosen = method;
        fs::path bad;
        const Cli r = diff_patched(
            std::string("dwa-") + std::to_string(method),
            [](std::vector<char>& b) {
                for (const char* w : {"dataWindow", "displayWindow"}) {
                    const std::size_t at = size_field_of(b, w, "box2i") + 4;
                    put_int(b, at + 8, (1 << 20) - 1);
                    put_int(b, at + 12, 95);
                }
                b[size_field_of(b, "compression", "compression") + 4] = chosen;
            },
            bad);
        EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
        EXPECT_EQ(r.stderr_text, "error: image \"" + bad.string() +
                                     "\": cannot be read (the header claims 100663296 pixels of "
                                     "4 channels, more than " +
                                     std::to_string(fs::file_size(bad)) + " bytes can hold)\n");
    }
}

// The bound must not refuse what DWA really does: an RGBA half image of one colour, the most
// it compresses, comes out at about 4,000:1 in DWAB (2048 x 256), beyond deflate's 1032:1, and
// is read as any other.
TEST(ExrHostile, ADwabImageOfOneColourBeyondDeflatesRatioIsRead) {
    const fs::path dir = glint::test::scratch_dir("glint-exr-hostile-", "dwab-flat");
    const fs::path flat = dir / "flat.exr";
    const int width = 2048, height = 256;
    OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::HALF);
    spec.attribute("compression", "dwab");
    std::vector<float> pixels(static_cast<std::size_t>(width) * height * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = i % 4 == 3 ? 1.0f : 0.5f;
    auto out = OIIO::ImageOutput::create(flat.string());
    ASSERT_TRUE(out && out->open(flat.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    ASSERT_TRUE(out->close());
    const double ratio =
        static_cast<double>(pixels.size()) * 2.0 / static_cast<double>(fs::file_size(flat));
    EXPECT_GT(ratio, 1032.0); // the case DWA's own bound is for
    const Cli r =
        run_glint_command(glint_command() + "diff '" + flat.string() + "' '" + flat.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "");
}

} // namespace
