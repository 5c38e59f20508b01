// The `pbr` material through the material contract alone: closed forms at normal incidence, the
// energy it returns over every light direction, and its mirror lobe.
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "material_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace glint {
namespace {

std::unique_ptr<Material> pbr(const std::string& params) {
    static PluginRegistry registry({GLINT_PLUGIN_DIR});
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: pbr, " + params + "}}\n", "p.yaml"),
        registry);
    return registry.find(PluginKind::material, "pbr")
        ->make_material(s.materials.at(1).params, CreateContext{});
}

// Light, view and normal all along +z: N·L = N·V = N·H = V·H = 1, so F = F0 = ((1.5 − 1)/2.5)²
// = 0.04; with α = 0.5² the GGX D = 1/(π α²) and the Smith visibility 1/(4 N·L N·V) = 1/4, so
// the highlight π·F·D·V = F/(4α²) = 0.16. The diffuse part is (1 − E)·base, E the lobe's
// albedo from Karis's fit at N·V = 1 and roughness 0.5: with r = (0.5, 0.02875, 0.754,
// −0.029), a004 = min(0.25, 2^−9.28)·0.5 + 0.02875, E = 0.04·(−1.04·a004 + 0.754) + 1.04·a004
// − 0.029, raised to Schlick's F(N·V) = F0 where the fit is below it.
TEST(PbrMaterial, NormalIncidenceMatchesTheClosedForm) {
    const auto m = pbr("base_color: 0.5, metallic: 0, roughness: 0.5");
    test::FixedLights lights({test::light_from(Vec3f(0, 0, 1), Color(2.0f))});
    const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0, 0, 1)), lights);
    const double f = 0.04, alpha = 0.25;
    const double a004 = std::pow(2.0, -9.28) * 0.5 + 0.02875;
    const double e = f * (-1.04 * a004 + 0.754) + 1.04 * a004 - 0.029;
    const double expected = 2.0 * (f / (4.0 * alpha * alpha) + (1.0 - std::max(e, f)) * 0.5);
    EXPECT_NEAR(s.local[0], expected, 1e-5 * expected);
    EXPECT_NEAR(s.local[2], expected, 1e-5 * expected);
    EXPECT_EQ(lights.m_shadow_queries, 1);
}

// A white diffuser returns I·(N·L) (hall's `color: 1`): pbr's dielectric diffuse term with
// F0 = 0 (ior 1) and a fully rough lobe (Karis's fit gives E = 0 there) is exactly that.
TEST(PbrMaterial, WhiteDielectricWithoutFresnelIsHallsWhiteDiffuser) {
    const auto m = pbr("base_color: 1, metallic: 0, roughness: 1, ior: 1");
    const Vec3f l = Vec3f(0.6f, 0.0f, 0.8f);
    test::FixedLights lights({test::light_from(l)});
    lights.m_terms.highlights = false;
    const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0, 0.3, 1)), lights);
    EXPECT_NEAR(s.local[1], 0.8, 1e-6);
}

// Directional albedo ∫ f cosθ dω = (1/π) ∫ L(ω) dω for a light of intensity 1 from each
// direction ω (the material returns π·f·I·cosθ), by the midpoint rule over the hemisphere.
double albedo(const Material& m, const Vec3d& to_viewer) {
    const int n_theta = 256, n_phi = 256;
    double sum = 0.0;
    for (int i = 0; i < n_theta; ++i) {
        const double theta = (i + 0.5) * (k_pi / 2) / n_theta;
        for (int j = 0; j < n_phi; ++j) {
            const double phi = (j + 0.5) * 2 * k_pi / n_phi;
            const Vec3f l(static_cast<float>(std::sin(theta) * std::cos(phi)),
                          static_cast<float>(std::sin(theta) * std::sin(phi)),
                          static_cast<float>(std::cos(theta)));
            test::FixedLights lights({test::light_from(l)});
            const test::Shaded s = test::shade(m, test::hit_on_plane(to_viewer), lights);
            sum += s.local[1] * std::sin(theta);
        }
    }
    return sum * (k_pi / 2 / n_theta) * (2 * k_pi / n_phi) / k_pi;
}

// Energy adds up: no roughness, metalness or view angle returns more than a white diffuser
// (albedo 1) under the same lights, within the 2 % that Karis's fit of the lobe's albedo may be
// off by. (The rough-metal failure this guards against: highlight exponent 0 gave rough metals
// 4–5× a white diffuser. The specification's 1 − F(V·H) diffuse weight fails it: 1.149 at 75°
// and roughness 0.3.) Single-scattering GGX loses energy as roughness grows (a white rough
// metal keeps about a third: Kulla & Conty, "Revisiting Physically Based Shading at
// Imageworks", SIGGRAPH 2017 course), hence the low floor.
TEST(PbrMaterial, NeverReturnsMoreEnergyThanAWhiteDiffuser) {
    for (const char* metallic : {"0", "1"}) {
        for (const char* roughness : {"0.3", "0.6", "1"}) {
            const auto m = pbr(std::string("base_color: 1, metallic: ") + metallic +
                               ", roughness: " + roughness);
            for (const double view_deg : {0.0, 45.0, 75.0}) {
                const double v = view_deg * k_pi / 180.0;
                const double a = albedo(*m, Vec3d(std::sin(v), 0.0, std::cos(v)));
                EXPECT_LE(a, 1.02) << "metallic " << metallic << " roughness " << roughness
                                   << " view " << view_deg;
                EXPECT_GT(a, 0.25) << "metallic " << metallic << " roughness " << roughness
                                   << " view " << view_deg;
            }
        }
    }
}

// A polished metal mirrors the scene with Schlick's F at N·V (F0 = base colour at normal
// incidence); a fully rough one has no mirror ray.
TEST(PbrMaterial, MirrorLobeFollowsRoughness) {
    test::FixedLights none({});
    const auto polished = pbr("base_color: [1, 0.5, 0.25], metallic: 1, roughness: 0");
    const test::Shaded s = test::shade(*polished, test::hit_on_plane(Vec3d(0, 0, 1)), none);
    ASSERT_EQ(s.lobes.size(), 1u);
    EXPECT_EQ(s.lobes[0].kind, Lobe::Kind::reflection);
    EXPECT_NEAR(s.lobes[0].weight[0], 1.0, 1e-6);
    EXPECT_NEAR(s.lobes[0].weight[1], 0.5, 1e-6);
    EXPECT_NEAR(s.lobes[0].weight[2], 0.25, 1e-6);
    EXPECT_NEAR(s.lobes[0].direction.z, 1.0, 1e-12);
    // At 60° Schlick gives F0 + (1 − F0)·0.5⁵.
    const double c = 0.5, m5 = std::pow(1.0 - c, 5.0);
    const test::Shaded g =
        test::shade(*polished, test::hit_on_plane(Vec3d(std::sqrt(1.0 - c * c), 0.0, c)), none);
    ASSERT_EQ(g.lobes.size(), 1u);
    EXPECT_NEAR(g.lobes[0].weight[2], 0.25 + 0.75 * m5, 1e-6);

    const auto rough = pbr("base_color: 1, metallic: 1, roughness: 1");
    EXPECT_EQ(test::shade(*rough, test::hit_on_plane(Vec3d(0, 0, 1)), none).lobes.size(), 0u);
    EXPECT_FALSE(rough->uses_uv());
    EXPECT_FALSE(rough->transmits());
    EXPECT_EQ(rough->shadow_filter(SurfacePoint{}, Crossing{}), Color(0.0f));
}

} // namespace
} // namespace glint
