// The layered sky (texture sky_layers, POV-Ray's sky_sphere with several pigments, reference
// manual §3.4.3.4): the composition rule as a closed form, the SDL reader's mapping against the
// numbers POV-Ray 3.7.0.10 rendered for the same skies (+FE, so half floats: within 1e-3), the
// #version 3.6 rule, and the exact error texts for bad input.
#include "glint/core/error.h"
#include "glint/io/pov_import.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

// Background B = (0.1, 0.2, 0.3); bottom C_b = (0.2, 0.4, 0.6) with filter 0.5; on it C_t =
// (1, 0.5, 0.25) with filter 0.3, transmit 0.2 (the skies measured in docs/povray-compat.md).
const std::string k_two_layers =
    "  layers:\n"
    "    - [0, {type: povray_layer, pigment: [0.2, 0.4, 0.6], filter: 0.5}]\n"
    "    - [0, {type: povray_layer, pigment: [1, 0.5, 0.25], filter: 0.3, transmit: 0.2}]\n";

// The colour every camera ray sees (nothing to hit) under the sky `sky` (YAML block).
Color sky_seen(const std::string& sky) {
    return test::render_film("glint: 1\nimage: {resolution: [3, 3]}\n"
                             "camera: {position: [0, 0, 0], look_at: [0, 0, 1], fov: 40}\n"
                             "background: [0.1, 0.2, 0.3]\nsky:\n" +
                             sky)
        .pixel(1, 1);
}

fs::path write_pov(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("glint-sky-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

// The sky colour glint renders for a .pov file whose camera looks along +z.
Color pov_sky_seen(const std::string& text) {
    PovOptions small;
    small.width = 4;
    small.height = 3;
    const ir::NodePtr doc = load_pov_file(write_pov("s.pov", text).string(), small, nullptr);
    const SceneDesc desc = validate_scene(*doc, test::builtin_registry());
    auto scene =
        build_render_scene(desc, test::builtin_registry(), accel_options_for(desc.quality));
    return render(*scene, RenderOptions{}).film.pixel(1, 1);
}

std::string pov_sky(const std::string& version, const std::string& pigments) {
    return "#version " + version +
           ";\nglobal_settings { assumed_gamma 1 }\ncamera { location 0 look_at z }\n"
           "background { rgb <0.1, 0.2, 0.3> }\nsky_sphere {\n" +
           pigments + "}\n";
}

// The first diagnostic of building the scene (YAML) or "" if it builds.
std::string scene_error(const std::string& yaml) {
    try {
        (void)test::render_scene(yaml);
    } catch (const Error& e) {
        return e.diagnostics().empty() ? e.what() : e.diagnostics().front().format();
    }
    return "";
}

} // namespace

// I = (1 − f − t)·C + (f·C + t)·I_below, bottom first from the background.
TEST(SkyLayers, EachLayerShowsTheOneBelowThroughItsFilterAndTransmit) {
    const Color seen =
        sky_seen("  type: sky_layers\n  background: [0.1, 0.2, 0.3]\n" + k_two_layers);
    const double b[3] = {0.1, 0.2, 0.3}, cb[3] = {0.2, 0.4, 0.6}, ct[3] = {1.0, 0.5, 0.25};
    for (int i = 0; i < 3; ++i) {
        const double bottom = 0.5 * cb[i] + 0.5 * cb[i] * b[i];
        EXPECT_NEAR(seen[i], 0.5 * ct[i] + (0.3 * ct[i] + 0.2) * bottom, 2e-6) << "band " << i;
    }
    // A plain colour is an opaque layer: nothing below shows.
    const Color top = sky_seen("  type: sky_layers\n  layers: [[0, [0.5, 0.25, 1]]]\n");
    test::expect_color(top, 0.5, 0.25, 1.0);
}

// The same skies written in SDL: POV-Ray 3.7.0.10 rendered (0.555176, 0.333984, 0.2323) for
// the two layers, (0.150024, 0.300049, 0.449951) for the bottom alone with transmit 0.5 over the
// background, and (0.199951, 0.199951, 0.150024) for a filter-1 top over an opaque bottom.
TEST(SkyLayers, TheSdlReaderLayersASkySpheresPigmentsAsPovRayDoes) {
    constexpr double half = 1e-3; // POV-Ray's +FE output is half floats
    test::expect_color(pov_sky_seen(pov_sky("3.7", "pigment { rgbf <0.2, 0.4, 0.6, 0.5> }\n"
                                                   "pigment { rgbft <1, 0.5, 0.25, 0.3, 0.2> }\n")),
                       0.555176, 0.333984, 0.2323, half);
    test::expect_color(pov_sky_seen(pov_sky("3.7", "pigment { rgbt <0.2, 0.4, 0.6, 0.5> }\n")),
                       0.150024, 0.300049, 0.449951, half);
    test::expect_color(pov_sky_seen(pov_sky("3.7", "pigment { rgb <0.2, 0.4, 0.6> }\n"
                                                   "pigment { rgbf <1, 0.5, 0.25, 1> }\n")),
                       0.199951, 0.199951, 0.150024, half);
}

// Under #version 3.6 POV-Ray 3.7 lets an upper layer transmit where it filters (measured: f 0.3
// t 0.2 over rgb <0.2, 0.4, 0.6> gave (0.600098, 0.449951, 0.425049), as t 0.5 does), while the
// bottom layer still filters the background.
TEST(SkyLayers, UnderVersion36AnUpperLayersFilterTransmits) {
    constexpr double half = 1e-3;
    test::expect_color(pov_sky_seen(pov_sky("3.6", "pigment { rgb <0.2, 0.4, 0.6> }\n"
                                                   "pigment { rgbft <1, 0.5, 0.25, 0.3, 0.2> }\n")),
                       0.600098, 0.449951, 0.425049, half);
    test::expect_color(pov_sky_seen(pov_sky("3.6", "pigment { rgbf <0.2, 0.4, 0.6, 0.5> }\n")),
                       0.109985, 0.23999, 0.389893, half);
}

TEST(SkyLayers, BadInputIsReportedWhereItIsWritten) {
    // POV-Ray itself refuses an empty sky_sphere ("Cannot parse input").
    const fs::path empty = write_pov("e.pov", "#version 3.7;\nsky_sphere { }\n");
    try {
        (void)load_pov_file(empty.string(), {}, nullptr);
        ADD_FAILURE() << "an empty sky_sphere was accepted";
    } catch (const Error& e) {
        ASSERT_FALSE(e.diagnostics().empty());
        EXPECT_EQ(e.diagnostics().front().format(),
                  empty.string() +
                      ":2:1: error: sky_sphere without a pigment (expected at least one pigment)");
    }
    const std::string head = "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, 1]}\nsky:\n"
                             "  type: sky_layers\n  layers:\n";
    EXPECT_EQ(scene_error(head + "    - [0, {type: povray_layer, pigment: 1, phong: 1}]\n"),
              "test.yaml:6:11: error: layers: povray_layer parameter \"phong\" has no meaning in "
              "a sky (expected pigment, filter, transmit or filter_transmit)");
    EXPECT_EQ(scene_error(head + "    - [0, {type: checker}]\n"),
              "test.yaml:6:11: error: layers: texture type \"checker\" is not a sky layer "
              "(expected povray_layer or a colour)");
    EXPECT_EQ(scene_error("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, 1]}\n"
                          "sky: {type: sky_layers}\n"),
              "test.yaml:3:6: error: layers: empty (expected at least one layer)");
}

// A layer whose pattern takes POV-Ray's built-in map (wood) is opaque: it does not inherit the
// transmit of the layer below.
TEST(SkyLayers, ALayerWithABuiltInMapIsOpaque) {
    const ir::NodePtr doc =
        load_pov_file(write_pov("w.pov", pov_sky("3.7", "pigment { rgbt <0.2, 0.4, 0.6, 0.5> }\n"
                                                        "pigment { wood }\n"))
                          .string(),
                      {}, nullptr);
    const ir::Node& layers = *doc->find("sky")->value->find("layers")->value;
    ASSERT_EQ(layers.items.size(), 2u);
    EXPECT_EQ(layers.items[0]->items[1]->find("transmit")->value->scalar, "0.5");
    EXPECT_EQ(layers.items[1]->items[1]->find("transmit")->value->scalar, "0");
    EXPECT_EQ(layers.items[1]->items[1]->find("filter")->value->scalar, "0");
}

// A declared sky_sphere (skies.inc's S_Cloud1 …) named in another gives its pigments as the
// bottom layers: POV-Ray 3.7 rendered the two-layer sky above, (0.555176, 0.333984, 0.2323), for
// `#declare S = sky_sphere { bottom }` and `sky_sphere { S top }` too.
TEST(SkyLayers, ADeclaredSkySphereGivesItsPigmentsAsTheBottomLayers) {
    test::expect_color(
        pov_sky_seen(pov_sky("3.7", "S pigment { rgbft <1, 0.5, 0.25, 0.3, 0.2> }\n")
                         .insert(0, "#declare S = sky_sphere { pigment { rgbf <0.2, 0.4, 0.6, "
                                    "0.5> } }\n")),
        0.555176, 0.333984, 0.2323, 1e-3);
}
