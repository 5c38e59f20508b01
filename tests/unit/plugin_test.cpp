// The plugin loader and parameter validation: exact error texts for broken plugin files, wrong
// kinds, unknown types and unknown parameters; lazy loading; schema-driven defaults.
#include "glint/plugin/plugin_abi.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "material_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

using namespace glint;

namespace {

const std::string k_test_plugins = GLINT_TEST_PLUGIN_DIR;
const std::string k_plugins = GLINT_PLUGIN_DIR;

std::vector<std::string> errors_of(const std::string& yaml, const PluginRegistry& registry) {
    try {
        validate_scene(*parse_yaml_text(yaml, "p.yaml"), registry);
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {};
}

std::vector<std::string> errors_of(const std::string& yaml) {
    PluginRegistry registry({k_test_plugins, k_plugins});
    return errors_of(yaml, registry);
}

} // namespace

TEST(Plugins, WrongAbiVersionNamesTheFile) {
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: bad_abi}}\n"),
              std::vector<std::string>{
                  "p.yaml:2:23: error: material \"a\" key \"type\": material type \"bad_abi\": "
                  "plugin \"" +
                  k_test_plugins +
                  "/bad_abi.so\": built for plugin ABI version 999 "
                  "(expected 11; rebuild it against this glint)"});
}

TEST(Plugins, TypeMustMatchTheFileName) {
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {b: {type: misnamed}}\n"),
              std::vector<std::string>{
                  "p.yaml:2:23: error: material \"b\" key \"type\": material type \"misnamed\": "
                  "plugin \"" +
                  k_test_plugins +
                  "/misnamed.so\": declares type \"something_else\" "
                  "(expected \"misnamed\", its file name)"});
}

TEST(Plugins, LibraryWithoutEntryPoint) {
    EXPECT_EQ(
        errors_of("glint: 1\nmaterials: {g: {type: not_a_plugin}}\n"),
        std::vector<std::string>{
            "p.yaml:2:23: error: material \"g\" key \"type\": material type \"not_a_plugin\": "
            "plugin \"" +
            k_test_plugins +
            "/not_a_plugin.so\": not a glint plugin (no .note.glint section; it was not "
            "loaded)"});
}

TEST(Plugins, WrongKind) {
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {c: {type: point}}\n"),
              std::vector<std::string>{
                  "p.yaml:2:23: error: material \"c\" key \"type\": material type \"point\": "
                  "plugin \"" +
                  k_plugins + "/point.so\": is a light plugin (expected a material)"});
}

TEST(Plugins, UnknownTypeListsTheWorkingOnes) {
    // Broken files in the folder are skipped in the list, not reported instead of it.
    const std::string expected = "p.yaml:2:23: error: material \"e\" key \"type\": unknown "
                                 "material type \"velvet\" (expected one of: hall, pbr, povray)";
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {e: {type: velvet}}\n"),
              std::vector<std::string>{expected});
    // A path is never a type name.
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {e: {type: ../lib/hall}}\n")[0],
              "p.yaml:2:23: error: material \"e\" key \"type\": unknown material type "
              "\"../lib/hall\" (expected one of: hall, pbr, povray)");
    EXPECT_EQ(errors_of("glint: 1\nlights: [{type: sun}]\n")[0],
              "p.yaml:2:17: error: lights[0] key \"type\": unknown light type \"sun\" (expected "
              "one of: directional, point, spot)");
}

TEST(Plugins, UnknownParameterAndBadValues) {
    EXPECT_EQ(errors_of("glint: 1\nmaterials:\n  d: {type: hall, colour: 0.5, ior: 0, fresnel: "
                        "glossy}\n"),
              (std::vector<std::string>{
                  "p.yaml:3:49: error: material \"d\" key \"fresnel\": unknown value \"glossy\" "
                  "(expected one of: dielectric, conductor, schlick, constant)",
                  "p.yaml:3:37: error: material \"d\" key \"ior\": out of range (expected a number "
                  "in [0.001, 1000], got 0)",
                  "p.yaml:3:19: error: material \"d\" key \"colour\": unknown (expected one of: "
                  "color, colorspace, diffuse, eta, exponent, fresnel, ior, k, normal, preset, "
                  "reflectance, "
                  "specular, "
                  "transmission, transmission_exponent, transmittance, type)"}));
    EXPECT_EQ(
        errors_of("glint: 1\nlights: [{type: directional, direction: [0, 0, 0]}]\n")[0],
        "p.yaml:2:41: error: lights[0] key \"direction\": zero vector (expected a direction)");
    EXPECT_EQ(errors_of("glint: 1\nintegrator: {max_depth: 2.5}\n")[0],
              "p.yaml:2:25: error: integrator key \"max_depth\": out of range (expected an integer "
              "in [0, 256], got 2.5)");
}

TEST(Plugins, LoadedOnFirstUseOnly) {
    PluginRegistry registry({k_plugins});
    EXPECT_TRUE(registry.loaded_files().empty());
    // Every shape names its material, so the default material (hall) is never made.
    validate_scene(*parse_yaml_text("glint: 1\nmaterials: {m: {type: povray}}\n"
                                    "shapes: [{type: sphere, material: m}]\n",
                                    "p.yaml"),
                   registry);
    EXPECT_EQ(registry.loaded_files(),
              (std::vector<std::string>{k_plugins + "/povray.so", k_plugins + "/whitted.so"}));
    // A shape without a material takes the default one, which is hall's.
    validate_scene(
        *parse_yaml_text("glint: 1\nlights: [{type: spot}]\nshapes: [{type: sphere}]\n", "p.yaml"),
        registry);
    EXPECT_EQ(registry.loaded_files(),
              (std::vector<std::string>{k_plugins + "/povray.so", k_plugins + "/whitted.so",
                                        k_plugins + "/spot.so", k_plugins + "/hall.so"}));
}

TEST(Plugins, PresetsFillOnlyWhatTheSceneDidNotWrite) {
    PluginRegistry registry({k_plugins});
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {w: {type: hall, preset: glass, ior: 1.33}}\n",
                         "p.yaml"),
        registry);
    const PluginDesc& m = s.materials.at(1);
    EXPECT_TRUE(m.params.given("ior"));
    EXPECT_FALSE(m.params.given("transmission"));
    const auto material =
        registry.find(PluginKind::material, "hall")->make_material(m.params, CreateContext{});
    ASSERT_NE(material->interior(), nullptr);
    EXPECT_EQ(material->interior()->ior(), 1.33); // written
    EXPECT_TRUE(material->transmits());
    // At normal incidence from air: F = ((1.33 − 1)/(1.33 + 1))², a mirror lobe k_sr·F with
    // k_sr = 1 and a refracted lobe k_st·(1 − F) with k_st = 1 (both from the preset), and no
    // ambient light returned, since the preset's k_dr is 0.
    test::FixedLights lights({}, Color(1.0f));
    const test::Shaded s0 =
        test::shade(*material, test::hit_on_plane(Vec3d(0, 0, 1), 1.33), lights);
    const double f = std::pow((1.33 - 1.0) / (1.33 + 1.0), 2.0);
    EXPECT_EQ(s0.local, Color(0.0f));
    ASSERT_EQ(s0.lobes.size(), 2u);
    EXPECT_EQ(s0.lobes[0].kind, Lobe::Kind::reflection);
    EXPECT_NEAR(s0.lobes[0].weight[1], f, 1e-7);
    EXPECT_EQ(s0.lobes[1].kind, Lobe::Kind::transmission);
    EXPECT_TRUE(s0.lobes[1].crosses);
    EXPECT_NEAR(s0.lobes[1].weight[1], 1.0 - f, 1e-7);
}
