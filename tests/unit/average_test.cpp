// The average pigment (plugins/texture/average.cpp, POV-Ray's `average`, reference manual
// §3.4.7.4.1): C = Σ wᵢ·Cᵢ / Σ wᵢ through the real plugin, its transform, and the SDL reader's
// weights (optional, default 1, scaled into [0, 1] and sorted) with the manual's example.
#include "glint/core/error.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

Color colour_at(const std::string& pigment, const Vec3d& at) {
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, pigment: " + pigment + "}}\n",
                         "p.yaml"),
        registry);
    const auto& desc = std::get<TextureDescPtr>(s.materials.at(1).params.value("pigment"));
    // The map's texture entries built as instantiation builds them (one level deep here).
    ParamValues params = desc->params;
    ColorMap map = params.color_map("color_map");
    for (ColorMapEntry& e : map)
        if (e.desc)
            e.texture = TexturePtr(registry.find(PluginKind::texture, e.desc->type)
                                       ->make_texture(e.desc->params, CreateContext{}));
    params.set("color_map", map);
    const TexturePtr t(
        registry.find(PluginKind::texture, desc->type)->make_texture(params, CreateContext{}));
    TextureContext c;
    c.position = at;
    return t->eval(c);
}

fs::path write_pov(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("glint-average-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

constexpr float k_tol = 1e-6f; // float colours

} // namespace

TEST(Average, IsTheWeightedMeanOfTheEntries) {
    // (0.25·<1, 0, 0> + 0.5·<0, 1, 0> + 1·<0, 0, 1>) / 1.75.
    const Color c = colour_at("{type: average, color_map: [[0.25, [1, 0, 0]], [0.5, [0, 1, 0]], "
                              "[1, [0, 0, 1]]]}",
                              Vec3d(0.3, 2, -1));
    EXPECT_NEAR(c[0], 0.25f / 1.75f, k_tol);
    EXPECT_NEAR(c[1], 0.5f / 1.75f, k_tol);
    EXPECT_NEAR(c[2], 1.0f / 1.75f, k_tol);
    // A texture entry: gradient x (v = frac(x)) from black to white, at x = 0.4 and x = 5.9,
    // averaged with weight 1 against white of weight 0.5: (v + 0.5) / 1.5.
    const std::string g = "{type: average, color_map: [[0.5, 1], [1, {type: gradient}]]}";
    EXPECT_NEAR(colour_at(g, Vec3d(0.4, 0, 0))[1], (0.4f + 0.5f) / 1.5f, k_tol);
    EXPECT_NEAR(colour_at(g, Vec3d(5.9, 0, 0))[1], (0.9f + 0.5f) / 1.5f, 1e-5f);
    // Its transform moves the entries: scale 2 makes the gradient's v = frac(x / 2).
    const std::string s =
        "{type: average, transform: [{scale: 2}], color_map: [[0.5, 1], [1, {type: gradient}]]}";
    EXPECT_NEAR(colour_at(s, Vec3d(0.4, 0, 0))[1], (0.2f + 0.5f) / 1.5f, k_tol);
    // Without a map: black and white of equal weight.
    EXPECT_NEAR(colour_at("{type: average}", Vec3d(0, 0, 0))[0], 0.5f, k_tol);
}

// The manual's example (weights 1, 2, 0.5 "divided by the total of the weights which ... is
// 3.5"), a fourth entry without a weight (1), and colours for pigments.
TEST(Average, TheSdlReaderTakesPovRayWeights) {
    const ir::NodePtr doc = load_pov_file(
        write_pov("a.pov", "#version 3.7;\nplane { y, 0 pigment { average pigment_map {\n"
                           "[1.0 rgb <1, 0, 0>] [2.0 rgb <0, 1, 0>] [0.5 rgb <0, 0, 1>]\n"
                           "[rgb <1, 1, 1>] } } }\n")
            .string(),
        {}, nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    const ir::Node& pigment = *m.find("pigment")->value;
    EXPECT_EQ(pigment.find("type")->value->scalar, "average");
    const ir::Node& map = *pigment.find("color_map")->value;
    ASSERT_EQ(map.items.size(), 4u);
    // Sorted by weight and divided by the largest, 2: 0.25 (blue), 0.5 (red), 0.5 (white, the
    // default weight 1, after red as written), 1 (green).
    EXPECT_EQ(map.items[0]->items[0]->scalar, "0.25");
    EXPECT_EQ(map.items[1]->items[0]->scalar, "0.5");
    EXPECT_EQ(map.items[2]->items[0]->scalar, "0.5");
    EXPECT_EQ(map.items[3]->items[0]->scalar, "1");
    EXPECT_EQ(map.items[0]->items[1]->items.at(2)->scalar, "1"); // blue
    EXPECT_EQ(map.items[1]->items[1]->items.at(0)->scalar, "1"); // red
    EXPECT_EQ(map.items[2]->items[1]->items.at(1)->scalar, "1"); // white
    EXPECT_EQ(map.items[3]->items[1]->items.at(1)->scalar, "1"); // green
}

TEST(Average, ANegativeWeightIsReported) {
    const fs::path bad =
        write_pov("n.pov", "#version 3.7;\nplane { y, 0 pigment { average pigment_map {\n"
                           "[1 rgb 1] [-0.5 rgb 0] } } }\n");
    try {
        (void)load_pov_file(bad.string(), {}, nullptr);
        ADD_FAILURE() << "a negative weight was accepted";
    } catch (const Error& e) {
        ASSERT_FALSE(e.diagnostics().empty());
        EXPECT_EQ(e.diagnostics().front().message,
                  "unsupported POV-Ray feature 'pigment average with a negative or zero weight "
                  "total' (1 use, first here)");
    }
}
