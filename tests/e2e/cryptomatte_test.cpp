// Cryptomatte (docs/aovs.md "Cryptomatte"): MurmurHash3_x86_32 against published test vectors,
// the float conversion's exponent clamp, and a render of two polygons sharing an edge at 5/16 of
// a pixel: ranked ids, coverages equal to the sample fractions, the header's manifest, --half,
// tiles and merge, and oiiotool's listing.
#include "glint/core/murmur3.h"
#include "glint/image/cryptomatte.h"
#include "glint/image/exr_file.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <vector>

using namespace glint;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(const std::string& cmd, const fs::path& err) {
    const int status = std::system((cmd + " 2>" + err.string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_glint(const std::string& args, const fs::path& err) {
    return run(std::string(GLINT_BINARY) + " " + args, err);
}

const FilmLayer* layer(const Film& f, const std::string& first_channel) {
    for (const FilmLayer& l : f.layers)
        if (l.channels.front() == first_channel) return &l;
    return nullptr;
}

// The test's own reading of the specification's conversion: the hash's bits with the exponent
// clamped to [1, 254].
std::uint32_t expected_bits(std::uint32_t h) {
    const std::uint32_t e = (h >> 23) & 0xffu;
    const std::uint32_t clamped = e == 0 ? 1 : e == 255 ? 254 : e;
    return (h & 0x807fffffu) | (clamped << 23);
}

} // namespace

TEST(Cryptomatte, MurmurHash3MatchesPublishedVectors) {
    // SMHasher's MurmurHash3_x86_32 with the vectors quoted across implementations (e.g. the
    // Python mmh3 package's tests; "hello" also in the issue's brief).
    EXPECT_EQ(murmur3_x86_32("", 0), 0u);
    EXPECT_EQ(murmur3_x86_32("", 1), 0x514e28b7u);
    EXPECT_EQ(murmur3_x86_32("hello", 0), 0x248bfa47u);
    EXPECT_EQ(murmur3_x86_32("Hello, world!", 1234), 0xfaf6cdb3u);
    EXPECT_EQ(murmur3_x86_32("The quick brown fox jumps over the lazy dog", 0), 0x2e4ff723u);
    // The Cryptomatte Specification's manifest example: the ids of "bunny" and "default".
    EXPECT_EQ(hex8(cryptomatte_bits(cryptomatte_id("bunny"))), "13851a76");
    EXPECT_EQ(hex8(cryptomatte_bits(cryptomatte_id("default"))), "42c9679f");
    EXPECT_EQ(hex8(cryptomatte_bits(cryptomatte_id("bunny_porcelain_mat"))), "b24b26d4");
}

TEST(Cryptomatte, FloatConversionClampsTheExponent) {
    for (std::uint32_t h : {0u, 0x007fffffu, 0x80000001u, 0x7f800000u, 0xffffffffu, 0x3f800000u}) {
        const float f = cryptomatte_float(h);
        EXPECT_EQ(cryptomatte_bits(f), expected_bits(h)) << std::hex << h;
        EXPECT_TRUE(std::isnormal(f)) << std::hex << h;
    }
    EXPECT_EQ(cryptomatte_bits(cryptomatte_float(0)), 0x00800000u);
    EXPECT_EQ(cryptomatte_bits(cryptomatte_float(0xffffffffu)), 0xff7fffffu);
    EXPECT_EQ(cryptomatte_bits(cryptomatte_float(0x3f800000u)), 0x3f800000u); // 1.0f unchanged
    EXPECT_EQ(cryptomatte_key("CryptoObject"),
              hex8(murmur3_x86_32("CryptoObject", 0)).substr(0, 7));
}

TEST(Cryptomatte, RanksIdsByTheirShareOfTheSamples) {
    // Orthographic, 32×24 pixels, 1/16 of a unit wide each (docs: aov_test.cpp's k_ortho): the
    // polygons meet at x = 5/256, 5/16 of pixel 16's width. With 16 correlated multi-jittered
    // samples each 1/16-wide column of a pixel holds one sample, so shape 0 (left) gets 5 of 16
    // and shape 1 (right) 11 of 16.
    const fs::path dir = test::scratch_dir("glint_crypto_", "render");
    const fs::path scene = dir / "s.yaml", err = dir / "err.txt";
    std::ofstream(scene)
        << "glint: 1\n"
           "camera: {type: orthographic, height: 1.5, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "integrator: {type: whitted, ambient: 0.5}\n"
           "materials: {left_mat: {type: hall, color: [1, 0, 0], diffuse: 1},\n"
           "            right_mat: {type: hall, color: [0, 1, 0], diffuse: 1}}\n"
           "image: {resolution: [32, 24], spp: 16, aovs: [crypto_object, crypto_material]}\n"
           "shapes:\n"
           "  - {type: polygon, material: left_mat, vertices: [[-3, -3, 0], [0.01953125, -3, "
           "0], [0.01953125, 3, 0], [-3, 3, 0]]}\n"
           "  - {type: polygon, material: right_mat, vertices: [[0.01953125, -3, 0], [3, -3, "
           "0], [3, 3, 0], [0.01953125, 3, 0]]}\n";
    const std::string base = "render " + scene.string() + " -q --progress none ";
    ASSERT_EQ(run_glint(base + "--half -o " + (dir / "c.exr").string(), err), 0) << slurp(err);
    const ExrImage image = read_exr_file((dir / "c.exr").string());
    const Film& f = image.film;
    const FilmLayer* obj = layer(f, "CryptoObject00.R");
    const FilmLayer* mat = layer(f, "CryptoMaterial00.R");
    ASSERT_NE(obj, nullptr);
    ASSERT_NE(mat, nullptr);
    ASSERT_EQ(obj->channels.size(), 12u);
    EXPECT_EQ(obj->channels[4], "CryptoObject01.R");
    EXPECT_EQ(obj->channels[11], "CryptoObject02.A");

    // The ids, hashed here from the names docs/aovs.md gives them; 32-bit despite --half.
    auto id = [](const std::string& name) {
        std::uint32_t bits = expected_bits(murmur3_x86_32(name, 0));
        float v;
        std::memcpy(&v, &bits, 4);
        return v;
    };
    for (int y : {0, 7, 23}) {
        const float* o = obj->at(f.width, 16, y);
        EXPECT_EQ(o[0], id("shapes[1]")) << y;
        EXPECT_EQ(o[1], 11.0f / 16.0f) << y;
        EXPECT_EQ(o[2], id("shapes[0]")) << y;
        EXPECT_EQ(o[3], 5.0f / 16.0f) << y;
        for (int c = 4; c < 12; ++c) EXPECT_EQ(o[c], 0.0f) << y << " " << c;
        EXPECT_EQ(o[1] + o[3], 1.0f);
        const float* m = mat->at(f.width, 16, y);
        EXPECT_EQ(m[0], id("right_mat")) << y;
        EXPECT_EQ(m[1], 11.0f / 16.0f) << y;
        EXPECT_EQ(m[2], id("left_mat")) << y;
        EXPECT_EQ(m[3], 5.0f / 16.0f) << y;
        // Inside one polygon: one id with coverage 1.
        const float* inside = obj->at(f.width, 15, y);
        EXPECT_EQ(inside[0], id("shapes[0]"));
        EXPECT_EQ(inside[1], 1.0f);
        EXPECT_EQ(inside[2], 0.0f);
        EXPECT_EQ(inside[3], 0.0f);
    }
    EXPECT_EQ(id("hello"), cryptomatte_float(0x248bfa47u)); // the published vector again

    // Header: name, hash, conversion and a manifest that maps every name to its id's hex.
    const std::string key = "cryptomatte/" + cryptomatte_key("CryptoObject") + "/";
    const std::string mkey = "cryptomatte/" + cryptomatte_key("CryptoMaterial") + "/";
    EXPECT_EQ(image.attributes.at(key + "name"), "CryptoObject");
    EXPECT_EQ(image.attributes.at(key + "hash"), "MurmurHash3_32");
    EXPECT_EQ(image.attributes.at(key + "conversion"), "uint32_to_float32");
    EXPECT_EQ(image.attributes.at(mkey + "name"), "CryptoMaterial");
    std::ofstream(dir / "manifests.json") << "[" << image.attributes.at(key + "manifest") << ","
                                          << image.attributes.at(mkey + "manifest") << "]";
    // The JSON parsed by Python's json module, each entry checked against the hex of the id.
    auto hex = [&](const std::string& name) {
        std::uint32_t b;
        const float v = id(name);
        std::memcpy(&b, &v, 4);
        char s[9];
        std::snprintf(s, sizeof s, "%08x", b);
        return std::string(s);
    };
    const std::string expect = "[{'shapes[0]': '" + hex("shapes[0]") + "', 'shapes[1]': '" +
                               hex("shapes[1]") + "'}, {'<default>': '" + hex("<default>") +
                               "', 'left_mat': '" + hex("left_mat") + "', 'right_mat': '" +
                               hex("right_mat") + "'}]";
    ASSERT_EQ(run("python3 -c \"import json,sys; print(json.load(open(sys.argv[1])))\" " +
                      (dir / "manifests.json").string() + " >" + (dir / "json.txt").string(),
                  err),
              0)
        << slurp(err);
    EXPECT_EQ(slurp(dir / "json.txt"), expect + "\n");

    // oiiotool lists the layers and the metadata.
    ASSERT_EQ(
        run("oiiotool --info -v " + (dir / "c.exr").string() + " >" + (dir / "info.txt").string(),
            err),
        0);
    const std::string info = slurp(dir / "info.txt");
    const std::vector<std::string> listed = {"CryptoObject00.R", "CryptoObject02.A",
                                             "CryptoMaterial01.B", key + "manifest", mkey + "name"};
    for (const std::string& s : listed)
        EXPECT_NE(info.find(s), std::string::npos) << s << "\n" << info;

    // Tiles merged: the same layers bit for bit, and the metadata carried.
    ASSERT_EQ(run_glint(base + "--tile 0/2 -o " + (dir / "t0.exr").string(), err), 0) << slurp(err);
    ASSERT_EQ(run_glint(base + "--tile 1/2 -o " + (dir / "t1.exr").string(), err), 0) << slurp(err);
    ASSERT_EQ(run_glint("merge -q -o " + (dir / "m.exr").string() + " " +
                            (dir / "t0.exr").string() + " " + (dir / "t1.exr").string(),
                        err),
              0)
        << slurp(err);
    const ExrImage merged = read_exr_file((dir / "m.exr").string());
    ASSERT_EQ(merged.film.layers.size(), 2u);
    EXPECT_EQ(merged.film.layers[0].data, obj->data);
    EXPECT_EQ(merged.film.layers[1].data, mat->data);
    for (const auto& [k, v] : image.attributes)
        if (k.starts_with("cryptomatte/")) {
            EXPECT_EQ(merged.attributes.at(k), v) << k;
        }

    // --aov-files: one file per type, holding its metadata; the beauty file has none.
    ASSERT_EQ(run_glint(base + "--aov-files -o " + (dir / "split.exr").string(), err), 0)
        << slurp(err);
    const ExrImage split = read_exr_file((dir / "split.exr").string());
    const ExrImage objects = read_exr_file((dir / "split.CryptoObject.exr").string());
    EXPECT_EQ(split.attributes.count(key + "name"), 0u);
    EXPECT_EQ(objects.attributes.at(key + "name"), "CryptoObject");
    EXPECT_EQ(objects.attributes.count(mkey + "name"), 0u);
    ASSERT_EQ(objects.film.layers.size(), 1u);
    EXPECT_EQ(objects.film.layers[0].data, obj->data);
    EXPECT_TRUE(fs::exists(dir / "split.CryptoMaterial.exr"));
}
