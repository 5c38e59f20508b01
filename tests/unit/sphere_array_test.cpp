// The spheres shape (docs/scene-format.md "spheres"): an array renders exactly as the same
// spheres written one by one, inline or from a binary side-car; the side-car's bytes are
// little-endian binary64; bad elements are reported with their place; depth at 8x8 against the
// closed-form hit distance.
#include "glint/io/pov_export.h"
#include "glint/scene/sphere_array.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

using namespace glint;

namespace {

const std::string k_head = "glint: 1\n"
                           "image: {resolution: [32, 24]}\n"
                           "camera: {position: [0, 0, 6], look_at: [0, 0, 0], fov: 40}\n"
                           "materials: {m: {type: hall, color: [0.8, 0.5, 0.3]}}\n"
                           "lights: [{type: point, position: [3, 4, 5]}]\n";

const std::string k_singles =
    "shapes:\n"
    "  - {type: sphere, center: [-1.2, 0.1, 0], radius: 0.7, material: m}\n"
    "  - {type: sphere, center: [0.3, -0.4, -0.5], radius: 0.9, material: m}\n"
    "  - {type: sphere, center: [1.4, 0.6, 0.25], radius: 0.45, material: m}\n";

const std::vector<double> k_xyzr = {-1.2, 0.1, 0.0, 0.7, 0.3,  -0.4,
                                    -0.5, 0.9, 1.4, 0.6, 0.25, 0.45};

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("glint-spheres-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::create_directories(dir);
    return dir;
}

void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

Film render_file(const std::filesystem::path& scene) {
    const SceneDesc desc = load_scene(scene.string(), {}, test::builtin_registry());
    auto rs = build_render_scene(desc, test::builtin_registry(), accel_options_for(desc.quality));
    return render(*rs, RenderOptions{}).film;
}

void expect_identical(const Film& a, const Film& b) {
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)), 0);
    int lit = 0;
    for (float v : a.rgb) lit += v > 0.0f;
    EXPECT_GT(lit, 300); // the spheres cover a good part of the 32x24 image
}

// Every diagnostic of a scene that must fail, formatted.
std::vector<std::string> errors_of(const std::string& yaml) {
    try {
        (void)test::scene_desc(yaml);
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {"(no error)"};
}

std::vector<std::string> file_errors_of(const std::filesystem::path& scene, ErrorKind* kind) {
    try {
        (void)load_scene(scene.string(), {}, test::builtin_registry());
    } catch (const Error& e) {
        if (kind) *kind = e.kind();
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {"(no error)"};
}

} // namespace

TEST(SphereArray, InlineRendersBitIdenticallyToSingleSpheres) {
    const Film singles = test::render_film(k_head + k_singles);
    // Flat lists (the fast reader) and a list of triples (yaml-cpp) give the same spheres.
    const Film flat = test::render_film(
        k_head + "shapes:\n  - type: spheres\n    material: m\n"
                 "    centers: [-1.2, 0.1, 0, 0.3, -0.4, -0.5,\n              1.4, 0.6, 0.25]\n"
                 "    radii: [0.7, 0.9, 0.45]\n");
    const Film nested = test::render_film(
        k_head + "shapes:\n  - {type: spheres, material: m, centers: [[-1.2, 0.1, 0], "
                 "[0.3, -0.4, -0.5], [1.4, 0.6, 0.25]], radii: [0.7, 0.9, 0.45]}\n");
    expect_identical(singles, flat);
    expect_identical(singles, nested);
}

TEST(SphereArray, OneRadiusForAll) {
    const SceneDesc d = test::scene_desc(
        k_head + "shapes: [{type: spheres, centers: [0, 0, 0, 1, 2, 3], radius: 0.25}]\n");
    ASSERT_EQ(d.shapes.size(), 1u);
    ASSERT_TRUE(is_sphere_array(d.shapes[0]));
    EXPECT_EQ(d.shapes[0].vertices, (std::vector<Vec3d>{Vec3d(0, 0, 0), Vec3d(1, 2, 3)}));
    EXPECT_EQ(d.shapes[0].uvs, (std::vector<double>{0.25, 0.25}));
}

TEST(SphereArray, SidecarBytesAreLittleEndianBinary64AndRoundTrip) {
    const auto dir = scratch("bytes");
    const std::string path = (dir / "s.f64").string();
    const std::vector<double> values = {1.0, -2.5, 0.1, 1e-300, 3.0, 4.0, 5.0, 6.0};
    ASSERT_EQ(write_sphere_sidecar(path, values), "");
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), 64u);
    // 1.0 is 0x3FF0000000000000, least significant byte first; -2.5 is 0xC004000000000000.
    const std::vector<unsigned char> one = {0, 0, 0, 0, 0, 0, 0xF0, 0x3F};
    const std::vector<unsigned char> minus = {0, 0, 0, 0, 0, 0, 0x04, 0xC0};
    EXPECT_EQ(std::vector<unsigned char>(bytes.begin(), bytes.begin() + 8), one);
    EXPECT_EQ(std::vector<unsigned char>(bytes.begin() + 8, bytes.begin() + 16), minus);
    std::vector<double> back;
    ASSERT_EQ(read_sphere_sidecar(path, 4, back), "");
    ASSERT_EQ(back.size(), values.size());
    EXPECT_EQ(std::memcmp(back.data(), values.data(), values.size() * sizeof(double)), 0);
    EXPECT_EQ(read_sphere_sidecar(path, 3, back),
              "size 64 bytes is not a whole number of spheres (expected a non-zero multiple of "
              "24: 3 little-endian float64 per sphere)");
    std::filesystem::remove_all(dir);
}

TEST(SphereArray, SidecarRendersBitIdenticallyToSingleSpheres) {
    const auto dir = scratch("render");
    ASSERT_EQ(write_sphere_sidecar((dir / "three.f64").string(), k_xyzr), "");
    write_text(dir / "array.yaml", k_head +
                                       "shapes: [{type: spheres, material: m, data: three.f64, "
                                       "layout: [x, y, z, r], count: 3}]\n");
    write_text(dir / "singles.yaml", k_head + k_singles);
    expect_identical(render_file(dir / "singles.yaml"), render_file(dir / "array.yaml"));
    // x, y, z only, with one radius.
    std::vector<double> xyz;
    for (std::size_t i = 0; i < k_xyzr.size(); i += 4)
        xyz.insert(xyz.end(), &k_xyzr[i], &k_xyzr[i + 3]);
    ASSERT_EQ(write_sphere_sidecar((dir / "xyz.f64").string(), xyz), "");
    write_text(dir / "xyz.yaml", k_head + "shapes: [{type: spheres, material: m, data: xyz.f64, "
                                          "layout: [x, y, z], radius: 0.5}]\n");
    const SceneDesc d = load_scene((dir / "xyz.yaml").string(), {}, test::builtin_registry());
    EXPECT_EQ(d.shapes[0].uvs, (std::vector<double>{0.5, 0.5, 0.5}));
    EXPECT_EQ(d.shapes[0].vertices[2], Vec3d(1.4, 0.6, 0.25));
    std::filesystem::remove_all(dir);
}

TEST(SphereArray, InlineErrorsNameTheNumber) {
    const std::string scene = k_head + "shapes:\n  - type: spheres\n"
                                       "    centers: [0, 0, 0, 1, 2e+16, 0]\n"
                                       "    radii: [0.5, -1]\n";
    EXPECT_EQ(errors_of(scene),
              (std::vector<std::string>{
                  "test.yaml:8:27: error: shapes[0] key \"centers\"[4]: sphere 1: y 2e+16 is "
                  "out of range (expected a coordinate within +-1e+15)",
                  "test.yaml:9:18: error: shapes[0] key \"radii\"[1]: sphere 1: radius -1 is "
                  "negative (expected a number > 0 and <= 1e+15)"}));
    // Not a number: the fast reader leaves the list to yaml-cpp, and the error is its usual one.
    EXPECT_EQ(
        errors_of(k_head + "shapes:\n  - {type: spheres, centers: [0, 0, zero], radius: 1}\n"),
        (std::vector<std::string>{
            "test.yaml:7:37: error: shapes[0] key \"centers\"[2]: not a number (expected a "
            "finite number, got \"zero\")"}));
    EXPECT_EQ(
        errors_of(k_head + "shapes:\n  - {type: spheres, centers: [0, 0, 0, 1], radius: 1}\n"),
        (std::vector<std::string>{
            "test.yaml:7:30: error: shapes[0] key \"centers\": not a whole number of "
            "centres (expected 3 numbers per sphere, got 4)"}));
}

TEST(SphereArray, SidecarErrorsNameTheFileAndTheSphere) {
    const auto dir = scratch("errors");
    std::vector<double> bad = k_xyzr;
    bad[7] = -1.0;         // sphere 1's radius
    bad[8] = std::nan(""); // sphere 2's x
    ASSERT_EQ(write_sphere_sidecar((dir / "bad.f64").string(), bad), "");
    write_text(dir / "bad.yaml", k_head + "shapes: [{type: spheres, data: bad.f64}]\n");
    const std::string at = (dir / "bad.yaml").string() + ":6:32: error: shapes[0] key \"data\": ";
    ErrorKind kind = ErrorKind::render;
    EXPECT_EQ(file_errors_of(dir / "bad.yaml", &kind),
              (std::vector<std::string>{
                  at + "bad.f64: sphere 1: radius -1 is negative (expected a number > 0 and <= "
                       "1e+15)",
                  at + "bad.f64: sphere 2: x is NaN (expected a finite number)"}));
    EXPECT_EQ(kind, ErrorKind::scene);

    write_text(dir / "count.yaml", k_head + "shapes: [{type: spheres, data: bad.f64, count: 4}]\n");
    const std::string at_count =
        (dir / "count.yaml").string() + ":6:32: error: shapes[0] key \"data\": ";
    EXPECT_EQ(
        file_errors_of(dir / "count.yaml", nullptr),
        (std::vector<std::string>{at_count + "bad.f64: holds 3 spheres (expected \"count\" 4, "
                                             "128 bytes)"}));
    std::ofstream(dir / "short.f64", std::ios::binary).write("12345678901", 11);
    write_text(dir / "short.yaml", k_head + "shapes: [{type: spheres, data: short.f64}]\n");
    const std::string at_short =
        (dir / "short.yaml").string() + ":6:32: error: shapes[0] key \"data\": ";
    EXPECT_EQ(file_errors_of(dir / "short.yaml", nullptr),
              (std::vector<std::string>{
                  at_short + "short.f64: size 11 bytes is not a whole number of spheres "
                             "(expected a non-zero multiple of 32: 4 little-endian float64 per "
                             "sphere)"}));
    write_text(dir / "missing.yaml", k_head + "shapes: [{type: spheres, data: none.f64}]\n");
    EXPECT_EQ(file_errors_of(dir / "missing.yaml", &kind),
              (std::vector<std::string>{(dir / "missing.yaml").string() +
                                        ":6:32: error: shapes[0] key \"data\": "
                                        "side-car \"" +
                                        (dir / "none.f64").string() + "\" does not exist"}));
    EXPECT_EQ(kind, ErrorKind::missing_file);
    std::filesystem::remove_all(dir);
}

TEST(SphereArray, DepthAtEightByEightIsTheClosedFormHitDistance) {
    // One sphere of radius 1 at the origin seen by an orthographic camera from z = 5: a pixel
    // centre at (x, y) with x² + y² < 1 sees it at depth 5 − √(1 − x² − y²).
    const RenderResult r = test::render_result(
        "glint: 1\nimage: {resolution: [8, 8], aovs: [depth]}\n"
        "camera: {type: orthographic, height: 2.5, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: spheres, centers: [0, 0, 0], radii: [1]}]\n"
        "lights: [{type: point, position: [0, 0, 5]}]\n");
    const FilmLayer& z = r.film.layers.at(0);
    int hits = 0;
    for (int py = 0; py < 8; ++py)
        for (int px = 0; px < 8; ++px) {
            const double x = (px + 0.5) / 8.0 * 2.5 - 1.25, y = 1.25 - (py + 0.5) / 8.0 * 2.5;
            const double rr = x * x + y * y;
            if (rr < 1.0) {
                EXPECT_NEAR(z.at(8, px, py)[0], 5.0 - std::sqrt(1.0 - rr), 1e-5) << px << "," << py;
                ++hits;
            } else {
                EXPECT_EQ(z.at(8, px, py)[0], 0.0f);
            }
        }
    EXPECT_EQ(hits, 32);
}

TEST(SphereArray, ExportPovWritesOneUnionOfPlainSpheres) {
    const PovExport e = export_pov(test::scene_desc(
        k_head + "shapes: [{type: spheres, material: m, centers: [0, 0, 0, 1, 2, 3], "
                 "radii: [0.5, 0.25], transform: [{translate: [1, 0, 0]}]}]\n"));
    const std::size_t at = e.sdl.find("union {\n  sphere { <0, 0, 0>, 0.5 }\n  sphere { <1, 2, "
                                      "3>, 0.25 }\n  matrix <");
    EXPECT_NE(at, std::string::npos) << e.sdl;
    EXPECT_NE(e.sdl.find("texture {", at), std::string::npos);
}

TEST(SphereArray, IsOneObjectAndCanBeInstanced) {
    // Two spheres of one array and, moved by an instance 3 to the left, the same array from a
    // definition: objectId 1 on both of the first, 2 on both of the copy; the depth of the
    // copy's sphere centres matches the closed form (radius 0.5 at z = 0 seen from z = 5).
    const RenderResult r = test::render_result(
        "glint: 1\nimage: {resolution: [8, 8], aovs: [depth, object_id]}\n"
        "camera: {type: orthographic, height: 8, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "definitions: {pair: {type: spheres, centers: [1.5, 1.5, 0, 1.5, -1.5, 0], "
        "radius: 0.5}}\n"
        "shapes:\n  - {type: spheres, centers: [1.5, 1.5, 0, 1.5, -1.5, 0], radius: 0.5}\n"
        "  - {type: instance, of: pair, transform: [{translate: [-3, 0, 0]}]}\n"
        "lights: [{type: point, position: [0, 0, 5]}]\n");
    const FilmLayer& z = r.film.layers.at(0);
    const FilmLayer& id = r.film.layers.at(1);
    // Pixel (c, r) centre: x = (c + 0.5) − 4, y = 4 − (r + 0.5); (5, 2) is (1.5, 1.5).
    const double depth = 5.0 - std::sqrt(0.25);
    EXPECT_EQ(id.at(8, 5, 2)[0], 1.0f);
    EXPECT_EQ(id.at(8, 5, 5)[0], 1.0f);
    EXPECT_EQ(id.at(8, 2, 2)[0], 2.0f);
    EXPECT_EQ(id.at(8, 2, 5)[0], 2.0f);
    EXPECT_EQ(id.at(8, 4, 4)[0], 0.0f);
    const int centres[4][2] = {{5, 2}, {5, 5}, {2, 2}, {2, 5}};
    for (const auto& p : centres)
        EXPECT_NEAR(z.at(8, p[0], p[1])[0], depth, 1e-5) << p[0] << "," << p[1];
}

TEST(SphereArray, PlacesAfterAFastListOnItsLineAreThoseOfTheFile) {
    // The fast lists are cut out of the text yaml-cpp reads: what follows them on their last line
    // is still reported where the file has it (columns counted in the text below).
    const std::string line7 =
        "  - {type: spheres, centers: [0, 0, 0, 1, 1, 1], radii: [1, -2], material: nope}";
    const std::string line8 = "  - {type: spheres, centers: [0, 0, 0,";
    const std::string line9 = "    5, 6], radius: 0, bad: 1}";
    auto col = [](const std::string& line, const std::string& what) {
        return std::to_string(line.find(what) + 1);
    };
    EXPECT_EQ(
        errors_of(k_head + "shapes:\n" + line7 + "\n" + line8 + "\n" + line9 + "\n"),
        (std::vector<std::string>{
            "test.yaml:7:" + col(line7, "nope") +
                ": error: shapes[0] key \"material\": unknown material \"nope\" (expected one "
                "of: m)",
            "test.yaml:7:" + col(line7, "-2") +
                ": error: shapes[0] key \"radii\"[1]: sphere 1: radius -2 is negative "
                "(expected a number > 0 and <= 1e+15)",
            "test.yaml:9:" + col(line9, "0,") +
                ": error: shapes[1] key \"radius\": out of range (expected a number > 0 and <= "
                "1e+15, got 0)",
            "test.yaml:8:" + col(line8, "[") +
                ": error: shapes[1] key \"centers\": not a whole number of centres (expected 3 "
                "numbers per sphere, got 5)",
            "test.yaml:9:" + col(line9, "bad") +
                ": error: shapes[1] key \"bad\": unknown (expected one of: centers, data, "
                "material, radii, radius, transform, type, visibility)"}));
}
