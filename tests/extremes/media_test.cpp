// Dielectrics and absorbers at their extremes (numerics.md §3, §7 cases 12, 13, 19, 21): the
// camera inside glass, ior = 1 (invisible), ior = 1e3 (R0 = ((n−1)/(n+1))²), Beer–Lambert with
// Δ = 0, Δ = ∞ and Δ ≈ 1e15, transmittance 0 and 1. Values are closed forms.
#include "extremes.h"

#include "glint/render/fresnel.h"
#include "reference_geometry.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// Orthographic camera at z = 5 looking down −z over a 2×2 view, 33×33 pixels: pixel (16, 16)'s
// ray is the z axis.
const std::string k_ortho = "glint: 1\nimage: {resolution: [33, 33]}\n"
                            "camera: {type: orthographic, height: 2, position: [0, 0, 5], "
                            "look_at: [0, 0, 0]}\n";

// The exact unpolarised dielectric Fresnel reflectance in double (numerics.md §3; Hecht,
// Optics §4.6): η = n_t/n_i, cosθi ≥ 0.
double fresnel_reference(double cos_i, double eta) {
    const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5 * (rp * rp + rs * rs);
}

} // namespace

TEST(Media, CameraAtTheCentreOfAGlassSphereStartsInsideTheMedium) {
    // Every ray meets the wall at normal incidence from inside (η = 1/1.5, R = 0.04) and the
    // mirror ray returns through the centre to the opposite wall. With depth cap D and no
    // cut-off, the walls hit at depths 0..D−1 each transmit 0.96·0.04^k: L = 1 − 0.04^D. If the
    // camera were taken to be outside, the wall would be an ior-1 interface and L = 1 exactly.
    const std::string scene = R"(glint: 1
image: {resolution: [9, 9]}
camera: {position: [0, 0, 0], look_at: [0, 0, -1], fov: 60}
background: 1
materials: {g: {type: hall, preset: glass}}
shapes: [{type: sphere, radius: 10, material: g}]
)";
    for (int depth : {1, 2, 3}) {
        const RenderResult r =
            render_yaml(scene + "integrator: {type: whitted, max_depth: " + std::to_string(depth) +
                        ", adc_bailout: 0}\n");
        const double expected = 1.0 - std::pow(0.04, depth);
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 9; ++x)
                EXPECT_NEAR(r.film.pixel(x, y)[1], expected, 2e-6) << depth << " " << x << "," << y;
    }
    // The default cut-off (1/255): the second mirror ray (weight 0.04² = 0.0016) is not traced,
    // the transmitted ray behind the first (weight 0.0384) is: L = 0.96 + 0.04·0.96 = 0.9984.
    const RenderResult adc = render_yaml(scene);
    test::expect_color(adc.film.pixel(4, 4), 0.9984, 0.9984, 0.9984);
    test::expect_color(adc.film.pixel(0, 8), 0.9984, 0.9984, 0.9984);
}

TEST(Media, CameraInsideAnAbsorbingGlassSphere) {
    // The same with T = 0.5 per unit and r = 2, depth 2, no cut-off: the direct path travels 2
    // inside, the reflected one 2 + 4: L = 0.96·0.5² + 0.04·0.96·0.5⁶ = 0.2406.
    const RenderResult r = render_yaml(R"(glint: 1
image: {resolution: [5, 5]}
camera: {position: [0, 0, 0], look_at: [0, 0, -1], fov: 60}
background: 1
materials: {g: {type: hall, preset: glass, transmittance: 0.5}}
shapes: [{type: sphere, radius: 2, material: g}]
integrator: {type: whitted, max_depth: 2, adc_bailout: 0}
)");
    const double expected = 0.96 * 0.25 + 0.04 * 0.96 * std::pow(0.5, 6);
    test::expect_color(r.film.pixel(2, 2), expected, expected, expected);
}

TEST(Media, IorOneSphereIsInvisible) {
    // numerics.md §7 case 12: a clear glass sphere of ior 1 over a lit checker floor, with a
    // second, opaque sphere behind it; the image equals the scene without it to 1e-6 (F = 0,
    // no bending, T^Δ = 1, shadow rays pass with k_st·(1 − F) = 1).
    const std::string base = R"(glint: 1
image: {resolution: [64, 48]}
camera: {position: [0, 1.2, 5], look_at: [0, 0.6, 0], fov: 45}
background: [0.2, 0.3, 0.4]
materials:
  floor: {type: hall, color: {type: checker, color1: [0.9, 0.9, 0.9], color2: [0.1, 0.2, 0.1], size: 0.5}}
  red: {type: hall, color: [0.8, 0.1, 0.1]}
  clear: {type: hall, preset: glass, ior: 1}
lights: [{type: point, position: [-4, 6, 4], intensity: 1}]
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0.6, 0.5, -2], radius: 0.5, material: red}
)";
    const RenderResult without = render_yaml(base);
    const RenderResult with = render_yaml(
        base + "  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: clear}\n");
    EXPECT_LE(max_abs_diff(without.film, with.film), 1e-6);
    EXPECT_GT(with.stats.rays.secondary, 500u); // the sphere covers ~1/6 of the image
    EXPECT_EQ(nonfinite_values(with.film), 0u);
}

TEST(Media, Ior1000MirrorReflectsR0AtNormalIncidence) {
    // numerics.md §3: R0(η = 1000) = ((η − 1)/(η + 1))² = 0.996008.
    const RenderResult r = render_yaml(k_ortho + R"(background: 1
materials: {m: {type: hall, diffuse: 0, specular: 1, ior: 1000}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
)");
    const double r0 = std::pow(999.0 / 1001.0, 2);
    EXPECT_NEAR(r0, 0.996008, 1e-6);
    test::expect_color(r.film.pixel(16, 16), r0, r0, r0, 1e-6);
    test::expect_color(r.film.pixel(0, 32), r0, r0, r0, 1e-6);
}

TEST(Media, Ior1000AtObliqueAnglesMatchesTheExactFresnel) {
    // A perspective view of an ior-1000 floor under background 1: each pixel is F(θ, 1000) for
    // its own angle of incidence, against the double reference, to 1e-6 (this covers 60°–89.5°,
    // towards the Brewster dip at 89.943° where Schlick is off by 0.5).
    const RenderResult r = render_yaml(R"(glint: 1
image: {resolution: [16, 64]}
camera: {position: [0, 1, 0], look_at: [0, 0.35, -1], fov: 60}
background: 1
materials: {m: {type: hall, diffuse: 0, specular: 1, ior: 1000}}
shapes: [{type: plane, material: m}]
)");
    const SceneDesc desc = test::scene_desc(R"(glint: 1
image: {resolution: [16, 64]}
camera: {position: [0, 1, 0], look_at: [0, 0.35, -1], fov: 60}
)");
    const test::ReferenceCamera camera(desc.camera, 16, 64, desc.camera.position);
    int floor_pixels = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 16; ++x) {
            const Vec3d d = camera.ray(x + 0.5, y + 0.5).direction;
            if (d.y >= 0) continue;
            ++floor_pixels;
            const double f = fresnel_reference(-d.y, 1000.0);
            EXPECT_NEAR(r.film.pixel(x, y)[0], f, 1e-6) << x << "," << y;
        }
    EXPECT_GT(floor_pixels, 500);
}

TEST(Media, BeerLambertEdgeValuesAreExact) {
    // numerics.md §3 and §7 case 19: T^Δ written so that 0·∞ and log(0) never meet.
    const auto t = [](float per_unit, double d) {
        return transmittance_over(Color(per_unit), d)[0];
    };
    EXPECT_EQ(t(0.5f, 0.0), 1.0f);      // Δ = 0: T^0 = 1
    EXPECT_EQ(t(0.0f, 0.0), 1.0f);      // 0^0 = 1 by convention (no path)
    EXPECT_EQ(t(0.5f, 1e30), 0.0f);     // T^1e30 = 0
    EXPECT_EQ(t(0.5f, INFINITY), 0.0f); // an escaping ray in an absorber
    EXPECT_EQ(t(1.0f, INFINITY), 1.0f); // a clear medium: not exp(∞·0) = NaN
    EXPECT_EQ(t(1.0f, 1e30), 1.0f);
    EXPECT_EQ(t(0.0f, 1e-30), 0.0f);   // opaque over any positive distance
    EXPECT_EQ(t(1e-30f, 1.0), 1e-30f); // tiny but representable
    EXPECT_FLOAT_EQ(t(0.5f, 0.75), std::pow(0.5f, 0.75f));
}

namespace {

// A slab between z = 0 and z = −h (two opposite-facing planes), ior 1, under background 1.
std::string slab(double h, const std::string& transmittance) {
    return k_ortho +
           "background: 1\nmaterials: {s: {type: hall, preset: glass, ior: 1, "
           "transmittance: " +
           transmittance +
           "}}\nshapes:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: s}\n"
           "  - {type: plane, point: [0, 0, " +
           num(-h) + "], normal: [0, 0, -1], material: s}\n";
}

} // namespace

TEST(Media, SlabOfThicknessZeroAndHugeAttenuatesAsTToTheDelta) {
    // T = 0.5 per unit through h: 0.5^h. h = 1e-6 gives 0.99999931, h = 1e15 (the coordinate
    // limit) gives exactly 0; never NaN. (h = 0, coincident faces, also renders 1, but not
    // because the slab is crossed: see ThinGlassSlabSeriesAtNormalIncidence.)
    for (double h : {1e-6, 1e-3, 1.0, 1e15}) {
        const RenderResult r = render_yaml(slab(h, "0.5"));
        const double expected = std::pow(0.5, h);
        test::expect_color(r.film.pixel(16, 16), expected, expected, expected, 1e-6);
        test::expect_color(r.film.pixel(2, 30), expected, expected, expected, 1e-6);
        EXPECT_EQ(nonfinite_values(r.film), 0u) << h;
    }
}

TEST(Media, TransmittanceZeroAndOneAreExact) {
    test::expect_color(render_yaml(slab(0.75, "0")).film.pixel(16, 16), 0, 0, 0, 0);
    test::expect_color(render_yaml(slab(0.75, "1")).film.pixel(16, 16), 1, 1, 1, 0);
    test::expect_color(render_yaml(slab(0.75, "[0, 1, 0.5]")).film.pixel(16, 16), 0, 1,
                       std::pow(0.5, 0.75), 1e-6);
}

TEST(Media, RayEscapingIntoAnUnclosedMediumIsFinite) {
    // One glass plane facing the camera: the refracted ray travels forever inside (Δ = ∞).
    // Clear (T = 1): T^∞ = 1, so the pixel is the background (ior 1, F = 0); absorbing: 0.
    const std::string scene = k_ortho + "background: 1\nshapes: [{type: plane, normal: [0, 0, 1], "
                                        "material: s}]\nmaterials: {s: {type: hall, preset: "
                                        "glass, ior: 1, transmittance: ";
    test::expect_color(render_yaml(scene + "1}}\n").film.pixel(16, 16), 1, 1, 1, 0);
    test::expect_color(render_yaml(scene + "0.999}}\n").film.pixel(16, 16), 0, 0, 0, 0);
}

namespace {

// A glass slab (ior 1.5) between z = 0 and z = −h at normal incidence, max depth 8, no cut-off.
// Behind the camera a black plane catches the reflected light, so the pixel is the slab's
// transmission alone.
double slab_transmission(double h, const std::string& transmittance) {
    const RenderResult r =
        render_yaml(k_ortho +
                    "background: 1\nmaterials:\n  s: {type: hall, preset: glass, ior: 1.5, "
                    "transmittance: " +
                    transmittance +
                    "}\n  black: {type: hall, color: 0, diffuse: 0}\n"
                    "integrator: {type: whitted, max_depth: 8, adc_bailout: 0}\n"
                    "shapes:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: s}\n"
                    "  - {type: plane, point: [0, 0, " +
                    num(-h) +
                    "], normal: [0, 0, -1], material: s}\n"
                    "  - {type: plane, point: [0, 0, 6], normal: [0, 0, -1], material: black}\n");
    EXPECT_EQ(nonfinite_values(r.film), 0u);
    return r.film.pixel(16, 16)[0];
}

} // namespace

TEST(Media, ThinGlassSlabSeriesAtNormalIncidence) {
    // numerics.md §7 cases 10–11: T = (1 − R)² τ Σ_j (R² τ²)^j with R = 0.04 and τ = T^h. Each
    // internal round trip uses two bounces, so depth 8 keeps j = 0..3 (the back face is met at
    // depths 1, 3, 5, 7): 0.9216·(1 + 0.0016 + 0.0016² + 0.0016³) = 0.92307692 for τ = 1, the
    // h → 0 limit (1 − R)/(1 + R) = 0.923077 to 1e-8.
    const auto partial = [](double tau) {
        double sum = 0.0;
        for (int j = 0; j < 4; ++j) sum += std::pow(0.04 * 0.04 * tau * tau, j);
        return 0.96 * 0.96 * tau * sum;
    };
    EXPECT_NEAR(partial(1.0), 0.96 / 1.04, 1e-8);
    for (double h : {1e-6, 1e-3, 1.0})
        EXPECT_NEAR(slab_transmission(h, "1"), partial(1.0), 1e-6) << h;
    // τ = 0.5 through h = 1: 0.460984 (the closed form (1 − R)²τ/(1 − R²τ²) to 1e-9).
    EXPECT_NEAR(slab_transmission(1.0, "0.5"), partial(0.5), 1e-6);
    EXPECT_NEAR(partial(0.5), 0.9216 * 0.5 / (1 - 0.0016 * 0.25), 1e-9);
    // Not asserted (docs/extremes.md, known limitation): h = 0, two coincident opposite-facing
    // planes, renders 1.0 instead of the limit 0.923077, because the back face is reported first.
}

TEST(Media, GlassInsideWaterLeavesIntoTheWaterNotTheAir) {
    // Concentric spheres on the axis of pixel (16, 16): water (ior 1.33, T_w = 0.8 per unit,
    // r = 3) holding glass (ior 1.5, T_g = 0.5, r = 1). The axial ray meets the four surfaces at
    // normal incidence, so nothing bends: with the mirror rays off, L = Π (1 − R_i) · T_w⁴ · T_g²
    // with R = ((n₁ − n₂)/(n₁ + n₂))² (Hecht, Optics §4.6.2) at air→water, water→glass,
    // glass→water, water→air. A ray leaving the glass into the air instead would see
    // R(1.5, 1) at that surface and no water on the way out.
    const RenderResult r = render_yaml(k_ortho + R"(background: 1
materials:
  water: {type: hall, preset: glass, ior: 1.33, transmittance: 0.8}
  glass: {type: hall, preset: glass, ior: 1.5, transmittance: 0.5}
shapes:
  - {type: sphere, radius: 3, material: water}
  - {type: sphere, radius: 1, material: glass}
integrator: {type: whitted, reflection: false, max_depth: 8, adc_bailout: 0}
)");
    auto r0 = [](double n1, double n2) { return std::pow((n1 - n2) / (n1 + n2), 2.0); };
    const double transmitted = (1.0 - r0(1.0, 1.33)) * (1.0 - r0(1.33, 1.5)) *
                               (1.0 - r0(1.5, 1.33)) * (1.0 - r0(1.33, 1.0));
    const double expected = transmitted * std::pow(0.8, 4.0) * std::pow(0.5, 2.0);
    test::expect_color(r.film.pixel(16, 16), expected, expected, expected);
}
