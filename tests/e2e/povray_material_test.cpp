// The `povray` material against POV-Ray 3.7's formulas (povray-3.7.md §3–4), pixel by pixel.
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

// 33×33 orthographic view of [−1, 1]² from z = 5; pixel (16, 16) looks down the z axis.
const std::string k_ortho = "glint: 1\nimage: {resolution: [33, 33]}\n"
                            "camera: {type: orthographic, height: 2, position: [0, 0, 5], "
                            "look_at: [0, 0, 0]}\n";

} // namespace

TEST(PovrayMaterial, DefaultFinishIsAmbientPointOnePlusDiffusePointSix) {
    // finish defaults: ambient 0.1 (× ambient light), diffuse 0.6, no highlights.
    const Film f = test::render_film(k_ortho + R"(
integrator: {ambient: [1, 0.5, 1]}
materials: {m: {type: povray, pigment: [0.5, 0.6, 0.7]}}
shapes: [{type: sphere, radius: 1, material: m}]
lights: [{type: point, position: [0, 0, 1000], intensity: 2}]
)");
    test::expect_color(f.pixel(16, 16), 0.5 * (0.1 + 0.6 * 2), 0.6 * (0.05 + 0.6 * 2),
                       0.7 * (0.1 + 0.6 * 2));
}

TEST(PovrayMaterial, BrillianceIsAnExponentOnNdotL) {
    const Film f = test::render_film(k_ortho + R"(
materials: {m: {type: povray, pigment: 1, ambient: 0, diffuse: 1, brilliance: 3}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
lights: [{type: directional, direction: [0, -1, -1], intensity: 1}]
)");
    const double cos_l = std::sqrt(0.5);
    test::expect_color(f.pixel(5, 9), std::pow(cos_l, 3), std::pow(cos_l, 3), std::pow(cos_l, 3));
}

TEST(PovrayMaterial, PhongOnTheMirroredViewRayAndSpecularOnTheHalfVector) {
    // Directional light along −z: the mirrored view ray of the head-on pixel is +z = L, so
    // phong gives kp·1 and specular gives ks·(N·H)^(1/r) = ks; neither is scaled by α or N·L.
    const std::string scene = k_ortho + R"(
materials: {m: {type: povray, pigment: [0.2, 0.4, 0.6], ambient: 0, diffuse: 0, transmit: 0.5, PARAMS}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
lights: [{type: directional, direction: [0, 0, -1], intensity: 2}]
integrator: {refraction: false}
)";
    auto with = [&](const std::string& params) {
        std::string s = scene;
        s.replace(s.find("PARAMS"), 6, params);
        return test::render_film(s);
    };
    test::expect_color(with("phong: 0.7, phong_size: 10").pixel(16, 16), 1.4, 1.4, 1.4);
    test::expect_color(with("specular: 0.3, roughness: 0.1").pixel(16, 16), 0.6, 0.6, 0.6);
    // Metallic tints the highlight by the pigment: 1 + m(1 − F_m(0))(C − 1), F_m(0) = 0.
    const double fm = std::clamp(0.014567225 / (1.12 * 1.12) - 0.011612903, 0.0, 1.0);
    auto tint = [&](double c) { return 1.0 + 1.0 * (1.0 - fm) * (c - 1.0); };
    test::expect_color(with("phong: 0.5, metallic: 1").pixel(16, 16), tint(0.2), tint(0.4),
                       tint(0.6));
}

TEST(PovrayMaterial, FilterAppliesAtEveryCrossing) {
    // A filter-1 sphere of ior 1 (the ray continues straight) over background 1: C at entry and
    // again at exit, C².
    const Film f = test::render_film(k_ortho + R"(background: 1
materials: {m: {type: povray, pigment: [1, 0.5, 0.25], filter: 1, ambient: 0, diffuse: 0}}
shapes: [{type: sphere, radius: 0.9, material: m}]
)");
    test::expect_color(f.pixel(16, 16), 1.0, 0.25, 0.0625);
}

TEST(PovrayMaterial, FadeOnTheLightRefractedOut) {
    // A transmit-1, ior-1 slab 0.75 thick (z = 0 … −0.75) over background 1, fade_distance 1.
    auto slab = [&](const std::string& fade) {
        return test::render_film(k_ortho +
                                 "background: 1\nmaterials: {m: {type: povray, transmit: 1, "
                                 "ambient: 0, diffuse: 0, fade_distance: 1, " +
                                 fade + "}}\n" +
                                 R"(shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}
  - {type: plane, point: [0, 0, -0.75], normal: [0, 0, -1], material: m}
)")
            .pixel(16, 16);
    };
    const double d = 0.75;
    // fade_power >= 1000: exp(−(1 − Cf) d / fd)
    test::expect_color(slab("fade_power: 1001, fade_color: [0.5, 0.2, 1]"), std::exp(-0.5 * d),
                       std::exp(-0.8 * d), 1.0);
    // fade_power 2: Cf + (1 − Cf)/(1 + (d/fd)²)
    test::expect_color(slab("fade_power: 2, fade_color: 0.25"), 0.25 + 0.75 / (1 + d * d),
                       0.25 + 0.75 / (1 + d * d), 0.25 + 0.75 / (1 + d * d));
    // POV-Ray's trap: fade_distance alone (power 0) halves the refracted light.
    test::expect_color(slab("fade_power: 0"), 0.5, 0.5, 0.5);
}

TEST(PovrayMaterial, ConstantReflectionAndBlackAtTheDepthCap) {
    const std::string scene = k_ortho + R"(background: 1
materials: {m: {type: povray, pigment: 0, ambient: 0, reflection: [0.5, 0.25, 1]}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
)";
    test::expect_color(test::render_film(scene).pixel(3, 4), 0.5, 0.25, 1.0);
    // POV-Ray's max_trace_level 1 = glint max_depth 0: the mirror ray is not traced, black.
    test::expect_color(test::render_film(scene + "integrator: {max_depth: 0}\n").pixel(3, 4), 0, 0,
                       0);
}

TEST(PovrayMaterial, FresnelReflectionNeedsTheInteriorIor) {
    // reflection {0, 1 fresnel on} with ior 1.5 at normal incidence: ρ = F = 0.04; with the
    // default ior 1 it is 0 (trap 22).
    const std::string scene = k_ortho + R"(background: 1
materials: {m: {type: povray, pigment: 0, ambient: 0, reflection: 1, fresnel: true, IOR}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
)";
    std::string glass = scene, plain = scene;
    glass.replace(glass.find("IOR"), 3, "ior: 1.5");
    plain.replace(plain.find(", IOR"), 5, "");
    test::expect_color(test::render_film(glass).pixel(16, 16), 0.04, 0.04, 0.04);
    test::expect_color(test::render_film(plain).pixel(16, 16), 0, 0, 0);
}

TEST(PovrayMaterial, ShadowsMultiplyFilterAndTransmitPerCrossing) {
    // A filter sphere (C = [1, .5, .25], f = 0.8, t = 0.1) between a light and a white plane:
    // two crossings, (f·C + t)².
    const Film f = test::render_film(R"(glint: 1
image: {resolution: [33, 33]}
camera: {type: orthographic, height: 2, position: [0, 0, 0.5], look_at: [0, 0, 0]}
materials:
  white: {type: povray, pigment: 1, ambient: 0, diffuse: 1}
  ball: {type: povray, pigment: [1, 0.5, 0.25], filter: 0.8, transmit: 0.1}
shapes:
  - {type: plane, normal: [0, 0, 1], material: white}
  - {type: sphere, center: [0, 0, 2], radius: 0.5, material: ball}
lights: [{type: point, position: [0, 0, 4], intensity: 1}]
)");
    const double r = 0.8 * 1 + 0.1, g = 0.8 * 0.5 + 0.1, b = 0.8 * 0.25 + 0.1;
    test::expect_color(f.pixel(16, 16), r * r, g * g, b * b);
}
