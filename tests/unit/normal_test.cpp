// Normal perturbation (POV-Ray's normal { }, reference manual §3.4.6.2; docs/scene-format.md
// "Normals"): the perturbed normals of ripples, waves and gradient-based patterns at chosen points
// against closed forms computed by hand (Python, from the formulas and POV-Ray's measured centres,
// not from glint's code), the shading of a povray material with a normal, and the error texts.
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "material_probe.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

const std::string k_plugins = GLINT_PLUGIN_DIR;

// The normal texture of material "m" in `materials` (YAML flow map of its parameters).
TexturePtr normal_of(const PluginRegistry& registry, const std::string& normal) {
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, normal: " + normal + "}}\n",
                         "n.yaml"),
        registry);
    const auto& desc = std::get<TextureDescPtr>(s.materials.at(1).params.value("normal"));
    return TexturePtr(registry.find(PluginKind::texture, desc->type)
                          ->make_texture(desc->params, CreateContext{}));
}

Vec3d perturbed(const Texture& t, const Vec3d& at, const Vec3d& n) {
    TextureContext c;
    c.position = at;
    return t.perturb(c, n);
}

void expect_vec(const Vec3d& v, double x, double y, double z, double tol = 1e-9) {
    EXPECT_NEAR(v.x, x, tol);
    EXPECT_NEAR(v.y, y, tol);
    EXPECT_NEAR(v.z, z, tol);
}

std::vector<std::string> errors_of(const std::string& yaml, const PluginRegistry& registry) {
    try {
        validate_scene(*parse_yaml_text(yaml, "n.yaml"), registry);
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {};
}

} // namespace

TEST(Normal, RipplesTiltTheNormalRadiallyAsPovRayDoes) {
    // One centre, c = (−0.604378, 0.492048, −0.626591) (POV-Ray's first, measured), at
    // P = (0.3, 0, 0.2) with N = +y and amount 0.5:
    // N' = normalize(N + 0.5·sin(2π(f·r + φ))·(P − c)/r), computed by hand.
    PluginRegistry registry({k_plugins});
    const Vec3d p(0.3, 0, 0.2), up(0, 1, 0);
    expect_vec(perturbed(*normal_of(registry, "{type: ripples, number_of_waves: 1}"), p, up),
               0.332408401694, 0.892860363163, 0.303817422765);
    expect_vec(perturbed(*normal_of(registry, "{type: ripples, number_of_waves: 1, frequency: 2, "
                                              "phase: 0.3}"),
                         p, up),
               -0.115398841379, 0.987703655464, -0.105473202239);
    // Scaled by 2: the centre at 2c and the ripples twice as wide, the depth unchanged
    // (POV-Ray measured: fitted amplitude 0.20000 for ripples 0.2 scale 2), so at 2P the normal
    // is the unscaled one at P.
    expect_vec(perturbed(*normal_of(registry, "{type: ripples, number_of_waves: 1, transform: "
                                              "[{scale: 2}]}"),
                         p * 2.0, up),
               0.332408401694, 0.892860363163, 0.303817422765);
}

TEST(Normal, WavesHaveAFrequencyFactorPerCentre) {
    // The first centre's factor s = 0.919116 (measured): N + 0.5·sin(2π·s·r)·(P − c)/(s·r), by
    // hand.
    PluginRegistry registry({k_plugins});
    expect_vec(perturbed(*normal_of(registry, "{type: waves, number_of_waves: 1}"),
                         Vec3d(0.3, 0, 0.2), Vec3d(0, 1, 0)),
               0.385566449317, 0.852731173573, 0.352403261587);
}

TEST(Normal, PigmentPatternsTiltByTheirGradientWithPovRaysScale) {
    PluginRegistry registry({k_plugins});
    const Vec3d up(0, 1, 0), at(0.5, 0, 0.3);
    // gradient x 10: N − (2/15)·10·x̂ = (−4/3, 1, 0), normalised (−0.8, 0.6, 0): POV-Ray lights
    // it from straight above at 0.6000.
    expect_vec(perturbed(*normal_of(registry, "{type: gradient, amount: 10}"), at, up), -0.8, 0.6,
               0);
    // Negative amounts invert the slope.
    expect_vec(perturbed(*normal_of(registry, "{type: gradient, amount: -10}"), at, up), 0.8, 0.6,
               0);
    // scale <2, 1, 1>: the slope halves, (−2/3, 1, 0) normalised (POV-Ray: 0.8320 from above).
    expect_vec(
        perturbed(
            *normal_of(registry, "{type: gradient, amount: 10, transform: [{scale: [2, 1, 1]}]}"),
            at * 2.0, up),
        -0.554700196225, 0.832050294338, 0);
    // marble (triangle wave): slope +2 on the first half of each unit, −2 on the second; POV-Ray
    // lights marble 1 from +x at 0.5010 and 0.8654, (1 ∓ 4/15)/√(1 + (4/15)²)/√2.
    const TexturePtr marble = normal_of(registry, "{type: marble, amount: 1}");
    const double k = 4.0 / 15.0, len = std::sqrt(1 + k * k);
    expect_vec(perturbed(*marble, Vec3d(0.25, 0, 0), up), -k / len, 1 / len, 0);
    expect_vec(perturbed(*marble, Vec3d(0.75, 0, 0), up), k / len, 1 / len, 0);
}

TEST(Normal, APovrayMaterialShadesEveryTermWithThePerturbedNormal) {
    // The plane z = 0 seen and lit from +z, gradient x 1.5: k = 0.2, N' = (−0.2, 0, 1)/√1.04.
    // Diffuse 1/√1.04; the mirror ray d − 2(d·N')N' = (−5/13, 0, 12/13).
    PluginRegistry registry({k_plugins});
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, pigment: 1, ambient: 0, "
                         "diffuse: 1, reflection: 0.5, normal: {type: gradient, amount: 1.5}}}\n",
                         "n.yaml"),
        registry);
    PluginDesc m = s.materials.at(1);
    auto& value = m.params.values().at("normal");
    const auto& desc = std::get<TextureDescPtr>(value);
    value = TexturePtr(registry.find(PluginKind::texture, desc->type)
                           ->make_texture(desc->params, CreateContext{}));
    const auto material =
        registry.find(PluginKind::material, "povray")->make_material(m.params, CreateContext{});
    test::FixedLights lights({test::light_from(Vec3f(0, 0, 1))});
    ShadingHit hit = test::hit_on_plane(Vec3d(0, 0, 1));
    hit.point.texture.position = Vec3d(0.5, 0.25, 0);
    const test::Shaded out = test::shade(*material, hit, lights);
    EXPECT_NEAR(out.local[0], 1.0 / std::sqrt(1.04), 1e-6);
    ASSERT_EQ(out.lobes.size(), 1u);
    EXPECT_NEAR(out.lobes[0].direction.x, -5.0 / 13.0, 1e-6);
    EXPECT_NEAR(out.lobes[0].direction.y, 0.0, 1e-6);
    EXPECT_NEAR(out.lobes[0].direction.z, 12.0 / 13.0, 1e-6);
}

TEST(Normal, APovrayMaterialTurnsAnInterpolatedNormalFacingAwayToFaceTheRay) {
    // POV-Ray turns the object normal to N·d ≤ 0 (povray-3.7.md §3.0), so an interpolated
    // normal that faces away from the ray at a smooth mesh's silhouette is mirrored: seen along
    // d = (0, 0, −1), N = (0.6, 0, −0.8) becomes (−0.6, 0, 0.8). Lit from +z: diffuse N·L = 0.8
    // (0 unturned); the mirror ray d − 2(d·N)N = (−0.96, 0, 0.28).
    PluginRegistry registry({k_plugins});
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, pigment: 1, ambient: 0, "
                         "diffuse: 1, reflection: 0.5}}\n",
                         "n.yaml"),
        registry);
    const auto material = registry.find(PluginKind::material, "povray")
                              ->make_material(s.materials.at(1).params, CreateContext{});
    test::FixedLights lights({test::light_from(Vec3f(0, 0, 1))});
    ShadingHit hit = test::hit_on_plane(Vec3d(0, 0, 1));
    hit.point.normal = Vec3f(0.6f, 0.0f, -0.8f);
    const test::Shaded out = test::shade(*material, hit, lights);
    EXPECT_NEAR(out.local[0], 0.8, 1e-6);
    ASSERT_EQ(out.lobes.size(), 1u);
    EXPECT_NEAR(out.lobes[0].direction.x, -0.96, 1e-6);
    EXPECT_NEAR(out.lobes[0].direction.y, 0.0, 1e-6);
    EXPECT_NEAR(out.lobes[0].direction.z, 0.28, 1e-6);
}

TEST(Normal, BadNormalsAreReportedWithTheirPosition) {
    PluginRegistry registry({k_plugins});
    EXPECT_EQ(
        errors_of("glint: 1\nmaterials:\n  a: {type: povray, normal: 0.5}\n"
                  "  b: {type: hall, normal: {type: checker}}\n"
                  "  c: {type: povray, normal: {type: ripples, number_of_waves: 11}}\n"
                  "  d: {type: povray, normal: {type: marble, accuracy: 0}}\n",
                  registry),
        (std::vector<std::string>{
            "n.yaml:3:29: error: material \"a\" key \"normal\": not a texture (expected a map "
            "with a type naming a pattern texture, got \"0.5\")",
            "n.yaml:4:27: error: material \"b\" key \"normal\": texture type \"checker\" "
            "perturbs no normal (expected a pattern texture such as ripples, bumps or marble)",
            "n.yaml:5:62: error: material \"c\" key \"normal\" key \"number_of_waves\": out of "
            "range (expected an integer in [1, 10], got 11)",
            "n.yaml:6:54: error: material \"d\" key \"normal\" key \"accuracy\": out of range "
            "(expected a number in [1e-09, 1000000], got 0)"}));
}
