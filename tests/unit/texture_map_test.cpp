// The povray material's texture_map (plugins/material/povray.cpp): each entry is a whole texture,
// shaded on its own, and a point between two entries returns (1 − t)·first + t·second of their
// light, lobes (their weights) and shadow filters, t by the colour map rule on the pattern's value
// (POV-Ray 3.7, measured: docs/povray-compat.md "Texture maps"). Closed forms against the same
// textures as materials of their own, through the material contract; and the errors of a wrong map.
#include "glint/plugin/instantiate.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "material_probe.h"

#include <gtest/gtest.h>

using namespace glint;

namespace {

const std::string k_plugins = GLINT_PLUGIN_DIR;

// Two textures as materials a and b, and m: gradient x over them, a at 0.2, b at 0.7 (so at
// x = 0.45 the weights are 0.5 and 0.5, at 0.3 they are 0.8 and 0.2).
const char* k_matte = "pigment: [0.9, 0.2, 0.1], ambient: 0.2, diffuse: 0.7";
const char* k_shiny = "pigment: [0.1, 0.6, 0.3], diffuse: 0.3, phong: 0.8, reflection: 0.5";
const char* k_glass = "pigment: [0.9, 0.9, 1], filter: 0.8, diffuse: 0.1";

std::string scene(const std::string& first, const std::string& second) {
    return "glint: 1\nmaterials:\n  a: {type: povray, ior: 1.5, " + first +
           "}\n  b: {type: povray, ior: 1.5, " + second +
           "}\n  m: {type: povray, ior: 1.5, texture_pattern: {type: gradient, direction: [1, 0, "
           "0]}, texture_map: [[0.2, {type: povray_layer, " +
           first + "}], [0.7, {type: povray_layer, " + second + "}]]}\n";
}

struct Built {
    PluginRegistry registry{{k_plugins}};
    ShadingObjects objects;
    explicit Built(const std::string& yaml)
        : objects(instantiate_plugins(validate_scene(*parse_yaml_text(yaml, "m.yaml"), registry),
                                      registry, CreateContext{})) {}
    const Material& at(std::size_t i) const { return *objects.materials.at(i); }
};

ShadingHit hit_at(double x) {
    ShadingHit h = test::hit_on_plane(Vec3d(0.3, 0.2, 1));
    h.point.texture.position = Vec3d(x, 0, 0);
    h.point.position = Vec3f(static_cast<float>(x), 0, 0);
    return h;
}

void expect_color(const Color& got, const Color& want, double tol = 1e-6) {
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(got[b], want[b], tol) << "band " << b;
}

std::string error_of(const std::string& yaml) {
    try {
        Built built(yaml);
    } catch (const Error& e) {
        return e.diagnostics().at(0).format();
    }
    return "";
}

} // namespace

TEST(TextureMap, APointBetweenTwoEntriesBlendsTheirWholeShading) {
    const Built b(scene(k_matte, k_shiny));
    test::FixedLights lights({test::light_from(Vec3f(0.2f, 0.5f, 1.0f))}, Color(0.3f));
    for (double x : {0.3, 0.45, 0.6}) {
        const double t = (x - 0.2) / 0.5;
        const ShadingHit hit = hit_at(x);
        const test::Shaded a = test::shade(b.at(1), hit, lights);
        const test::Shaded s = test::shade(b.at(2), hit, lights);
        const test::Shaded m = test::shade(b.at(3), hit, lights);
        expect_color(m.local, a.local * float(1 - t) + s.local * float(t));
        // The matte texture scatters nothing; the shiny one its reflection, at its share.
        ASSERT_EQ(a.lobes.size(), 0u);
        ASSERT_EQ(s.lobes.size(), 1u);
        ASSERT_EQ(m.lobes.size(), 1u) << x;
        expect_color(m.lobes[0].weight, s.lobes[0].weight * float(t));
        // The adaptive depth control sees the entry's own importance (POV-Ray's, measured).
        EXPECT_EQ(m.lobes[0].importance, s.lobes[0].importance);
        EXPECT_EQ(m.lobes[0].direction, s.lobes[0].direction);
    }
}

TEST(TextureMap, BelowTheFirstAndAboveTheLastEntryOneTextureHolds) {
    const Built b(scene(k_matte, k_shiny));
    test::FixedLights lights({test::light_from(Vec3f(0.2f, 0.5f, 1.0f))}, Color(0.3f));
    const test::Shaded a = test::shade(b.at(1), hit_at(0.1), lights);
    const test::Shaded m = test::shade(b.at(3), hit_at(0.1), lights);
    EXPECT_EQ(m.local, a.local);
    EXPECT_EQ(m.lobes.size(), 0u);
    const test::Shaded s = test::shade(b.at(2), hit_at(0.9), lights);
    const test::Shaded n = test::shade(b.at(3), hit_at(0.9), lights);
    EXPECT_EQ(n.local, s.local);
    ASSERT_EQ(n.lobes.size(), 1u);
    EXPECT_EQ(n.lobes[0].weight, s.lobes[0].weight);
}

TEST(TextureMap, AnEntrysNormalPerturbsItsOwnShading) {
    // The first entry with a gradient normal, shaded where it holds alone and half-way: as the
    // same texture as a material of its own (whose mirror ray the normal turns).
    const std::string bent = std::string(k_shiny) + ", normal: {type: gradient, amount: 1.5}";
    const Built b(scene(bent, k_matte));
    test::FixedLights lights({test::light_from(Vec3f(0.2f, 0.5f, 1.0f))}, Color(0.3f));
    for (double x : {0.1, 0.45}) {
        const double t = x < 0.2 ? 0.0 : (x - 0.2) / 0.5;
        const test::Shaded a = test::shade(b.at(1), hit_at(x), lights);
        const test::Shaded s = test::shade(b.at(2), hit_at(x), lights);
        const test::Shaded m = test::shade(b.at(3), hit_at(x), lights);
        expect_color(m.local, a.local * float(1 - t) + s.local * float(t));
        ASSERT_EQ(m.lobes.size(), 1u);
        EXPECT_EQ(m.lobes[0].direction, a.lobes[0].direction);
        EXPECT_NE(m.lobes[0].direction, reflect(hit_at(x).direction, Vec3d(0, 0, 1)));
    }
}

TEST(TextureMap, TwoTransmittingEntriesScatterFourLobesAndBlendTheirShadows) {
    // Glass under both entries: each refracts and reflects, so the blend carries four lobes;
    // the shadow filter f·C + t blends too.
    const Built b(scene(std::string(k_glass) + ", reflection: 0.1",
                        "pigment: [0.5, 1, 0.5], transmit: 0.6, reflection: 0.2"));
    test::FixedLights lights({test::light_from(Vec3f(0, 0, 1))});
    const double t = 0.5;
    const ShadingHit hit = hit_at(0.45);
    const test::Shaded a = test::shade(b.at(1), hit, lights);
    const test::Shaded s = test::shade(b.at(2), hit, lights);
    const test::Shaded m = test::shade(b.at(3), hit, lights);
    ASSERT_EQ(a.lobes.size(), 2u);
    ASSERT_EQ(s.lobes.size(), 2u);
    ASSERT_EQ(m.lobes.size(), 4u);
    for (std::size_t i = 0; i < 2; ++i) {
        expect_color(m.lobes[i].weight, a.lobes[i].weight * float(1 - t));
        expect_color(m.lobes[i + 2].weight, s.lobes[i].weight * float(t));
        EXPECT_EQ(m.lobes[i + 2].kind, s.lobes[i].kind);
    }
    EXPECT_TRUE(b.at(3).transmits());
    const Crossing crossing;
    expect_color(b.at(3).shadow_filter(hit.point, crossing),
                 b.at(1).shadow_filter(hit.point, crossing) * float(1 - t) +
                     b.at(2).shadow_filter(hit.point, crossing) * float(t));
}

TEST(TextureMap, TotalInternalReflectionStillReplacesItsOwnEntrysReflection) {
    // From inside glass past the critical angle both entries mirror at 100 % in place of their
    // reflection: each TIR lobe names the reflection after it, which moves with the second
    // entry's lobes.
    const Built b(scene(std::string(k_glass) + ", reflection: 0.1",
                        std::string(k_glass) + ", reflection: 0.3"));
    test::FixedLights lights({});
    ShadingHit hit = hit_at(0.45);
    hit.direction = Vec3d(0.8, 0, -0.6); // 53° from the normal; the critical angle is 41.8°
    hit.point.outgoing = to_float(-hit.direction);
    hit.crossing = Crossing{false, 1.0 / 1.5, 1.5};
    const test::Shaded m = test::shade(b.at(3), hit, lights);
    ASSERT_EQ(m.lobes.size(), 4u);
    EXPECT_EQ(m.lobes[0].replaces, 1);
    EXPECT_EQ(m.lobes[2].replaces, 3);
}

TEST(TextureMap, ABlockPatternPicksOneEntryWholePerCell) {
    // A checker of textures (POV-Ray's `checker texture {A} texture {B}`): 0 on color1's cells,
    // 1 on color2's, so the entries at 0 and 1 hold whole there; a hexagon's third cell picks
    // the entry at 1 (its cells are 0, 0.5 and 1), a brick's mortar the entry at 0.
    const std::string yaml =
        "glint: 1\nmaterials:\n  a: {type: povray, " + std::string(k_matte) +
        "}\n  b: {type: povray, " + k_shiny +
        "}\n  c: {type: povray, texture_pattern: {type: checker}, texture_map: [[0, "
        "{type: povray_layer, " +
        k_matte + "}], [1, {type: povray_layer, " + k_shiny +
        "}]]}\n  h: {type: povray, texture_pattern: {type: hexagon}, texture_map: [[0, 0], [0.5, "
        "0.5], [1, {type: povray_layer, " +
        k_shiny +
        "}]]}\n  k: {type: povray, texture_pattern: {type: brick}, texture_map: [[0, {type: "
        "povray_layer, " +
        k_matte + "}], [1, {type: povray_layer, " + k_shiny + "}]]}\n";
    const Built b(yaml);
    test::FixedLights lights({test::light_from(Vec3f(0.2f, 0.5f, 1.0f))}, Color(0.3f));
    const auto at = [&](std::size_t material, const Vec3d& p) {
        ShadingHit h = test::hit_on_plane(Vec3d(0.3, 0.2, 1));
        h.point.texture.position = p;
        return test::shade(b.at(material), h, lights);
    };
    const Vec3d even(0.5, 0.5, 0.5), odd(1.5, 0.5, 0.5);
    EXPECT_EQ(at(3, even).local, at(1, even).local);
    EXPECT_EQ(at(3, even).lobes.size(), 0u);
    EXPECT_EQ(at(3, odd).local, at(2, odd).local);
    EXPECT_EQ(at(3, odd).lobes.size(), 1u);
    // hexagon: color1 at the origin, color3 the hexagon centred at (1.5, 0, √3/2) (index 2).
    EXPECT_EQ(at(4, Vec3d(0, 0, 0)).lobes.size(), 0u);
    EXPECT_EQ(at(4, Vec3d(1.5, 0, 0.866)).local, at(2, Vec3d(1.5, 0, 0.866)).local);
    // brick (<8, 3, 4.5>, mortar 0.5): the top 0.5 of a course is mortar.
    EXPECT_EQ(at(5, Vec3d(1, 2.8, 1)).local, at(1, Vec3d(1, 2.8, 1)).local);
    EXPECT_EQ(at(5, Vec3d(1, 1.5, 1)).local, at(2, Vec3d(1, 1.5, 1)).local);
}

TEST(TextureMap, AWrongMapIsReportedAtTheMaterial) {
    const std::string head = "glint: 1\nmaterials:\n  m: {type: povray, ";
    EXPECT_EQ(error_of(head + "texture_map: [[0, 1], [1, 0]]}\n"),
              "m.yaml:3:6: error: texture_map needs a texture_pattern (what picks its entries)");
    EXPECT_EQ(error_of(head + "texture_pattern: {type: wood}}\n"),
              "m.yaml:3:6: error: texture_pattern needs a texture_map (the textures it picks)");
    EXPECT_EQ(error_of(head + "texture_pattern: {type: wood}, texture_map: [[0, 1]], phong: 1}\n"),
              "m.yaml:3:6: error: texture_map replaces the material's pigment, finish and normal; "
              "give \"phong\" in its entries");
    EXPECT_EQ(
        error_of(head + "texture_pattern: {type: constant, color: 1}, texture_map: [[0, 1]]}\n"),
        "m.yaml:3:6: error: texture_pattern: expected a pattern texture (gradient, wood, "
        "bozo, ...) or checker, hexagon or brick");
    EXPECT_EQ(error_of(head + "texture_pattern: {type: wood}, texture_map: [[0, {type: "
                              "gradient}]]}\n"),
              "m.yaml:3:70: error: texture_map: texture type \"gradient\" is not a POV-Ray "
              "texture (expected povray_layer or a colour)");
}
