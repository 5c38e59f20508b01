// The `pbr` material through the material contract alone: closed forms at normal incidence, the
// energy it returns over every light direction, and its mirror lobe.
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "material_probe.h"
#include "pbr_reference.h"
#include "test_scene.h"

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
// the highlight π·F·D·V = F/(4α²) = 0.16. The coupled diffuse part (Kelemen & Szirmay-Kalos
// 2001) is base·(1 − E(1))²/(1 − Ē), E from Karis's fit at roughness 0.5, Ē its cosine-weighted
// mean. (pbr tabulates Ē by the midpoint rule on 256 points: 1e-4 relative.)
TEST(PbrMaterial, NormalIncidenceMatchesTheClosedForm) {
    const auto m = pbr("base_color: 0.5, metallic: 0, roughness: 0.5");
    test::FixedLights lights({test::light_from(Vec3f(0, 0, 1), Color(2.0f))});
    const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0, 0, 1)), lights);
    const double f = 0.04, alpha = 0.25;
    const double e = test::karis_albedo(f, 1.0, 1.0, 0.5), e_mean = test::mean_albedo(f, 1.0, 0.5);
    const double expected =
        2.0 * (f / (4.0 * alpha * alpha) + (1.0 - e) * (1.0 - e) / (1.0 - e_mean) * 0.5);
    EXPECT_NEAR(s.local[0], expected, 1e-4 * expected);
    EXPECT_NEAR(s.local[2], expected, 1e-4 * expected);
    EXPECT_EQ(lights.m_shadow_queries, 1);
}

// KHR_materials_specular's specularFactor 0 removes the dielectric's lobe (F0_d = F90 = 0):
// what is left is Lambert's base·I·(N·L), for any light and view, and nothing is mirrored.
TEST(PbrMaterial, SpecularZeroIsLambertian) {
    const auto m = pbr("base_color: [0.6, 0.3, 0.15], metallic: 0, roughness: 0.4, specular: 0");
    for (const Vec3f& l : {Vec3f(0, 0, 1), Vec3f(0.6f, 0, 0.8f), Vec3f(-0.99f, 0, 0.1f)}) {
        test::FixedLights lights({test::light_from(l, Color(2.0f))});
        const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0.5, 0.2, 1)), lights);
        const double n_l = l.normalized().z;
        test::expect_color(s.local, 0.6 * 2 * n_l, 0.3 * 2 * n_l, 0.15 * 2 * n_l, 1e-6);
        EXPECT_EQ(s.lobes.size(), 0u);
    }
}

// KHR_materials_specular: F0_d = min(F0·specular_color, 1)·specular and F90 = specular, so at
// normal incidence a polished dielectric mirrors F0_d per band.
TEST(PbrMaterial, SpecularColourScalesTheDielectricF0) {
    const auto m =
        pbr("base_color: 0, metallic: 0, roughness: 0, specular: 0.5, specular_color: [1, 2, 50]");
    test::FixedLights none({});
    const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0, 0, 1)), none);
    ASSERT_EQ(s.lobes.size(), 1u);
    EXPECT_NEAR(s.lobes[0].weight[0], 0.04 * 0.5, 1e-7);
    EXPECT_NEAR(s.lobes[0].weight[1], 0.08 * 0.5, 1e-7);
    EXPECT_NEAR(s.lobes[0].weight[2], 1.0 * 0.5, 1e-7); // min(0.04·50, 1)
}

// Emission is returned as it is, on top of what is reflected (none here: no lights, black base).
TEST(PbrMaterial, EmissionIsAdded) {
    const auto m = pbr("base_color: 0, roughness: 1, emission: [2, 1, 0.5]");
    test::FixedLights none({});
    const test::Shaded s = test::shade(*m, test::hit_on_plane(Vec3d(0, 0, 1)), none);
    test::expect_color(s.local, 2.0, 1.0, 0.5, 0.0);
}

// The coupled diffuse term off the normal (highlights switched off): with ior 1, F0 = 0 and
// F90 = 1, so E(μ) is Schlick's (1 − μ)⁵ where the fit is below it, and the light returned is
// I·(N·L)·(1 − E(N·L))(1 − E(N·V))/(1 − Ē) (pbr_reference.h): brighter than Lambert's
// I·(N·L) near the normal, darker at grazing angles, the same in total. (The exact Lambertian
// is `specular: 0`, above.)
TEST(PbrMaterial, CoupledDiffuseMatchesTheClosedForm) {
    const auto m = pbr("base_color: 1, metallic: 0, roughness: 1, ior: 1");
    const Vec3f l = Vec3f(0.6f, 0.0f, 0.8f);
    test::FixedLights lights({test::light_from(l)});
    lights.m_terms.highlights = false;
    const Vec3d v = Vec3d(0, 0.3, 1).normalized();
    const test::Shaded s = test::shade(*m, test::hit_on_plane(v), lights);
    const double expected = 0.8 * test::coupled_diffuse(0.0, 1.0, 0.8, v.z, 1.0);
    EXPECT_NEAR(s.local[1], expected, 1e-5 * expected);
    EXPECT_GT(expected, 0.8); // near the normal, above Lambert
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

// The other direction: a light from a fixed direction, the light returned summed over every view
// direction, ∫ f cosθ_v dω_v. For a reciprocal BRDF this is the same integral as above; the
// previous diffuse weight 1 − E(N·V) was not reciprocal and returned 1.155 of what arrives for a
// light at 85° on a white dielectric of roughness 0.3 (1.11 at 75°). The coupled diffuse term
// returns 1 − E(N·L) of it, what the lobe leaves.
double albedo_from_light(const Material& m, const Vec3f& to_light) {
    const int n_theta = 256, n_phi = 128;
    double sum = 0.0;
    for (int i = 0; i < n_theta; ++i) {
        const double theta = (i + 0.5) * (k_pi / 2) / n_theta;
        for (int j = 0; j < n_phi; ++j) {
            const double phi = (j + 0.5) * 2 * k_pi / n_phi;
            const Vec3d v(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                          std::cos(theta));
            test::FixedLights lights({test::light_from(to_light)});
            const test::Shaded s = test::shade(m, test::hit_on_plane(v), lights);
            // The material returns π·f·I·(N·L).
            sum +=
                s.local[1] / (k_pi * to_light.normalized().z) * std::cos(theta) * std::sin(theta);
        }
    }
    return sum * (k_pi / 2 / n_theta) * (2 * k_pi / n_phi);
}

TEST(PbrMaterial, NeverReturnsMoreThanArrivesFromALight) {
    for (const char* metallic : {"0", "0.5", "1"}) {
        for (const char* roughness : {"0.3", "0.6", "1"}) {
            const auto m = pbr(std::string("base_color: 1, metallic: ") + metallic +
                               ", roughness: " + roughness);
            for (const double light_deg : {0.0, 45.0, 75.0, 85.0}) {
                const double t = light_deg * k_pi / 180.0;
                const double a = albedo_from_light(*m, Vec3f(static_cast<float>(std::sin(t)), 0.0f,
                                                             static_cast<float>(std::cos(t))));
                EXPECT_LE(a, 1.02) << "metallic " << metallic << " roughness " << roughness
                                   << " light " << light_deg;
                EXPECT_GT(a, 0.25) << "metallic " << metallic << " roughness " << roughness
                                   << " light " << light_deg;
            }
        }
    }
    // A white dielectric lit head-on returns what arrives, to the fit's accuracy.
    const auto m = pbr("base_color: 1, metallic: 0, roughness: 0.6");
    EXPECT_NEAR(albedo_from_light(*m, Vec3f(0, 0, 1)), 1.0, 0.02);
}

// Alpha (glTF §3.9.4): blend returns alpha × the opaque response and lets 1 − alpha through
// unbent (a transmission lobe along the incoming ray that uses no depth, and the shadow filter);
// mask is all or nothing at the cutoff.
TEST(PbrMaterial, AlphaBlendAndMask) {
    const std::string surface =
        "base_color: [0.8, 0.4, 0.2], metallic: 0, roughness: 1, specular: 0";
    const auto opaque = pbr(surface);
    const auto blend = pbr(surface + ", alpha_mode: blend, alpha: 0.25");
    const Vec3f l(0.6f, 0.0f, 0.8f);
    const ShadingHit hit = test::hit_on_plane(Vec3d(0.2, 0.1, 1));
    test::FixedLights lights_a({test::light_from(l)}), lights_b({test::light_from(l)});
    const test::Shaded o = test::shade(*opaque, hit, lights_a);
    const test::Shaded b = test::shade(*blend, hit, lights_b);
    test::expect_color(b.local, 0.25 * o.local[0], 0.25 * o.local[1], 0.25 * o.local[2], 1e-7);
    ASSERT_EQ(b.lobes.size(), 1u);
    EXPECT_EQ(b.lobes[0].kind, Lobe::Kind::transmission);
    EXPECT_FALSE(b.lobes[0].crosses);
    EXPECT_FALSE(b.lobes[0].uses_depth);
    test::expect_color(b.lobes[0].weight, 0.75, 0.75, 0.75, 0.0);
    EXPECT_NEAR((b.lobes[0].direction - hit.direction).length(), 0.0, 1e-15);
    EXPECT_TRUE(blend->transmits());
    EXPECT_FALSE(opaque->transmits());
    test::expect_color(blend->shadow_filter(hit.point, Crossing{}), 0.75, 0.75, 0.75, 0.0);

    const auto cut = pbr(surface + ", alpha_mode: mask, alpha: 0.4, alpha_cutoff: 0.5");
    test::FixedLights lights_c({test::light_from(l)});
    const test::Shaded c = test::shade(*cut, hit, lights_c);
    test::expect_color(c.local, 0, 0, 0, 0.0);
    ASSERT_EQ(c.lobes.size(), 1u);
    test::expect_color(c.lobes[0].weight, 1, 1, 1, 0.0);
    EXPECT_EQ(lights_c.m_shadow_queries, 0); // nothing there to light
    test::expect_color(cut->shadow_filter(hit.point, Crossing{}), 1, 1, 1, 0.0);
    const auto kept = pbr(surface + ", alpha_mode: mask, alpha: 0.5, alpha_cutoff: 0.5");
    test::FixedLights lights_k({test::light_from(l)});
    const test::Shaded k = test::shade(*kept, hit, lights_k);
    test::expect_color(k.local, o.local[0], o.local[1], o.local[2], 0.0);
    EXPECT_EQ(k.lobes.size(), 0u);
    test::expect_color(kept->shadow_filter(hit.point, Crossing{}), 0, 0, 0, 0.0);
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
