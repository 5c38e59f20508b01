// Layered textures (the povray material's `layers`, POV-Ray's "Layered Textures"): the
// composition rule measured against POV-Ray 3.7 (docs/povray-compat.md "Layered textures") as a
// closed form on a flat lit plane, the shadow through layers, the SDL reader's mapping, and a
// layered scene rendered by both renderers at the QA tolerance.
#include "glint/image/compare.h"
#include "glint/image/working_space.h"
#include "glint/io/pov_import.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

// An orthographic view straight down -z onto the plane z = 0, lit head-on by a directional light
// of intensity 1 (N·L = 1, and the mirrored view ray is the light direction: a Phong term is its
// coefficient), ambient light 1, background B = (0.1, 0.2, 0.3) seen in mirror reflections.
Color plane_seen(const std::string& material) {
    return test::render_film(
               "glint: 1\nimage: {resolution: [3, 3]}\n"
               "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
               "background: [0.1, 0.2, 0.3]\n"
               "materials: {m: " +
               material +
               "}\n"
               "integrator: {type: whitted, ambient: 1}\n"
               "shapes: [{type: plane, normal: [0, 0, 1], material: m}]\n"
               "lights: [{type: directional, direction: [0, 0, -1], intensity: 1}]\n")
        .pixel(1, 1);
}

int run(const std::string& command) {
    return WEXITSTATUS(std::system((command + " >/dev/null 2>&1").c_str()));
}

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("glint-layers-" + name + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

// Base C_b = (0.2, 0.4, 0.6), k_a 0.1, k_d 0.6, reflection 0.5; on it a layer C_t = (1, 0.5,
// 0.25) with filter f 0.3 and transmit t 0.2, k_a 0.3, k_d 0.2, phong 1 (size 1), reflection
// 0.3. The measured rule: I = C_t·(1 − f − t)·(k_a + k_d) + phong + (f·C_t + t)·C_b·(k_a + k_d)
// + (0.5 + 0.3)·B: each layer shaded with its own finish, the base seen through f·C_t + t, the
// reflections of both layers added unattenuated.
TEST(Layers, EachLayerIsShadedWithItsOwnFinishAndShowsTheOneBelowThroughFilterAndTransmit) {
    const Color seen = plane_seen(
        "{type: povray, pigment: [0.2, 0.4, 0.6], ambient: 0.1, diffuse: 0.6, reflection: 0.5, "
        "layers: [[0, {type: povray_layer, pigment: [1, 0.5, 0.25], filter: 0.3, transmit: 0.2, "
        "ambient: 0.3, diffuse: 0.2, phong: 1, phong_size: 1, reflection: 0.3}]]}");
    const double ct[3] = {1.0, 0.5, 0.25}, cb[3] = {0.2, 0.4, 0.6}, bg[3] = {0.1, 0.2, 0.3};
    for (int b = 0; b < 3; ++b) {
        const double top = ct[b] * (1.0 - 0.3 - 0.2) * (0.3 + 0.2) + 1.0;
        const double below = (0.3 * ct[b] + 0.2) * cb[b] * (0.1 + 0.6);
        EXPECT_NEAR(seen[b], top + below + 0.8 * bg[b], 2e-6) << "band " << b;
    }
}

// The same rule against POV-Ray's own numbers, rendered with `povray +FE` (half floats) on
// the same view without the phong and with filter 0, transmit 0.5 (docs/povray-compat.md):
// base reflection 0.5 and top reflection 0.3 gave (0.399902, 0.425049, 0.512695); three layers
// (a third, rgbf <0.5, 1, 0.5, 0.4>, k_a 0.2, k_d 0.4, no reflections) (0.244019, 0.466064,
// 0.234497).
TEST(Layers, MatchPovRaysMeasuredPixels) {
    const std::string base = "{type: povray, pigment: [0.2, 0.4, 0.6], ambient: 0.1, diffuse: 0.6";
    const std::string top = "[0, {type: povray_layer, pigment: [1, 0.5, 0.25], transmit: 0.5, "
                            "ambient: 0.3, diffuse: 0.2";
    test::expect_color(
        plane_seen(base + ", reflection: 0.5, layers: [" + top + ", reflection: 0.3}]]}"), 0.399902,
        0.425049, 0.512695, 5e-4);
    test::expect_color(plane_seen(base + ", layers: [" + top +
                                  "}], [0, {type: povray_layer, pigment: [0.5, 1, 0.5], filter: "
                                  "0.4, ambient: 0.2, diffuse: 0.4}]]}"),
                       0.244019, 0.466064, 0.234497, 5e-4);
}

// A shadow ray through a layered surface is multiplied by every layer's f·C + t (measured:
// layers rgbt <0.2, 0.4, 0.6, 0.5> and rgbft <1, 0.5, 0.25, 0.3, 0.2> over a white k_d 1
// floor gave 0.25, 0.175049, 0.137451 in POV-Ray).
TEST(Layers, AShadowThroughLayersIsTheProductOfTheirFilters) {
    const Film film = test::render_film(
        "glint: 1\nimage: {resolution: [3, 3]}\n"
        "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "materials:\n"
        "  floor: {type: povray, pigment: 1, ambient: 0, diffuse: 1}\n"
        "  sheet: {type: povray, pigment: [0.2, 0.4, 0.6], transmit: 0.5, layers: [[0, {type: "
        "povray_layer, pigment: [1, 0.5, 0.25], filter: 0.3, transmit: 0.2}]]}\n"
        "integrator: {type: whitted, ambient: 1}\n"
        "shapes:\n"
        "  - {type: plane, normal: [0, 0, 1], material: floor}\n"
        "  - {type: plane, normal: [0, 0, 1], point: [0, 0, 1], material: sheet, visibility: "
        "{camera: false}}\n"
        "lights: [{type: directional, direction: [0, 0, -1], intensity: 1}]\n");
    const Color c = film.pixel(1, 1);
    test::expect_color(c, 0.5 * (0.3 * 1.0 + 0.2), 0.5 * (0.3 * 0.5 + 0.2),
                       0.5 * (0.3 * 0.25 + 0.2), 2e-6);
    test::expect_color(c, 0.25, 0.175049, 0.137451, 5e-4);
}

// `texture {…} texture {…}` on an object, and a declared layered texture, become the povray
// material's `layers` (bottom first), and no longer an unsupported feature.
TEST(Layers, PovLayeredTexturesBecomeLayers) {
    const fs::path dir = scratch("import");
    std::ofstream(dir / "l.pov")
        << "#version 3.7;\n"
           "#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } "
           "finish { phong 1 } }\n"
           "plane { y, 0 texture { T } texture { pigment { rgbf <0, 1, 0, 0.25> } } }\n";
    const ir::NodePtr doc = load_pov_file((dir / "l.pov").string(), {}, nullptr);
    const ir::Node& materials = *doc->find("materials")->value;
    ASSERT_EQ(materials.entries.size(), 1u);
    const ir::Node& m = *materials.entries[0].value;
    const ir::Node& layers = *m.find("layers")->value;
    ASSERT_EQ(layers.items.size(), 2u);
    const ir::Node& first = *layers.items[0]->items.at(1);
    const ir::Node& second = *layers.items[1]->items.at(1);
    EXPECT_EQ(first.find("type")->value->scalar, "povray_layer");
    EXPECT_EQ(std::stod(first.find("transmit")->value->scalar), 0.5);
    EXPECT_EQ(std::stod(first.find("phong")->value->scalar), 1.0);
    EXPECT_EQ(std::stod(second.find("filter")->value->scalar), 0.25);
    EXPECT_EQ(std::stod(second.find("phong")->value->scalar), 0.0);
}

// A layered scene with highlights, reflection, a pattern layer and a transparent base over a
// floor, read as .pov by glint and rendered by POV-Ray 3.7, at the QA tolerance (99.5 % of
// pixels within 1e-3, RMSE ≤ 1e-3), 32×24.
TEST(Layers, ALayeredSceneRendersLikePovRay) {
    const fs::path dir = scratch("qa");
    const fs::path scene = fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "pov" / "layers.pov";
    ASSERT_EQ(run(std::string(GLINT_BINARY) + " render " + scene.string() + " -o " +
                  (dir / "glint.exr").string() + " --width 32 --height 24 -q --progress none"),
              0);
    ASSERT_EQ(run("cd " + dir.string() + " && povray +I" + scene.string() + " +O" +
                  (dir / "pov.exr").string() + " +W32 +H24 -D -A -GA +FE"),
              0);
    const Film a = read_linear_image((dir / "glint.exr").string(), GLINT_OCIO_CONFIG);
    const Film b = read_linear_image((dir / "pov.exr").string(), GLINT_OCIO_CONFIG);
    const DiffMetrics m = compare_images(a, b, DiffTolerance{});
    EXPECT_TRUE(m.pass) << "rmse " << m.rmse << ", fraction over " << m.fraction_over;
}

// A layer whose pattern colours differ in transmit (stones.inc, woods.inc) keeps them as a
// filter_transmit texture: the same pattern with (f, t, 0) colours. Through a flat layer of
// `gradient x` from rgbt <1, 1, 1, 1> to rgbt <0, 0, 0, 0.2> (triangle wave) over a black
// emitting base, at x = 0.25 (v = 0.25, t = 0.8), only the layer's own 0.7·(1 − t)·C is seen.
TEST(Layers, FilterAndTransmitVaryingAlongAPatternComeFromTheirOwnTexture) {
    const fs::path dir = scratch("varying");
    std::ofstream(dir / "v.pov")
        << "#version 3.7;\n"
           "global_settings { assumed_gamma 1.0 ambient_light rgb 1 }\n"
           "camera { orthographic location <0.25, 5, 0> sky z look_at <0.25, 0, 0> right x*0.01 "
           "up z*0.01 }\n"
           "light_source { <0.25, 100, 0> color rgb 1 parallel point_at <0.25, 0, 0> }\n"
           "plane { y, 0 texture { pigment { rgb 0 } }\n"
           "  texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbt <0, 0, 0, "
           "0.2>] } } finish { ambient 0.1 diffuse 0.6 } } }\n";
    const ir::NodePtr doc = load_pov_file((dir / "v.pov").string(), {}, nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    const ir::Node& layer = *m.find("layers")->value->items.at(0)->items.at(1);
    ASSERT_NE(layer.find("filter_transmit"), nullptr);
    ASSERT_EQ(run(std::string(GLINT_BINARY) + " render " + (dir / "v.pov").string() + " -o " +
                  (dir / "v.exr").string() + " --width 1 --height 1 -q --progress none"),
              0);
    const Film f = read_linear_image((dir / "v.exr").string(), GLINT_OCIO_CONFIG);
    const double t = 1.0 - 0.8 * 0.25, c = 1.0 - 0.25; // transmit and colour at v = 0.25
    test::expect_color(f.pixel(0, 0), 0.7 * (1.0 - t) * c, 0.7 * (1.0 - t) * c, 0.7 * (1.0 - t) * c,
                       1e-5);
}
