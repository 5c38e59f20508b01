// The whitted integrator and the hall material against closed-form pixel values: each of the six
// terms of Hall's model on its own, switched off, and the machinery a scene does not use.
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace glint;

namespace {

// Orthographic camera at z = 5 looking down −z over a 2×2 view, 33×33 pixels: pixel (16, 16)'s
// ray is the z axis.
const std::string k_ortho = "glint: 1\nimage: {resolution: [33, 33]}\n"
                            "camera: {type: orthographic, height: 2, position: [0, 0, 5], "
                            "look_at: [0, 0, 0]}\n";

} // namespace

TEST(Shading, DiffuseSphereLitHeadOnIsKdTimesColourTimesIntensity) {
    const RenderResult r = test::render_result(k_ortho + R"(
materials: {m: {type: hall, color: [0.5, 0.6, 0.7], diffuse: 0.8}}
shapes: [{type: sphere, radius: 1, material: m}]
lights: [{type: point, position: [0, 0, 1000], intensity: 2}]
)");
    test::expect_color(r.film.pixel(16, 16), 0.8f * 0.5f * 2, 0.8f * 0.6f * 2, 0.8f * 0.7f * 2);
}

TEST(Shading, AmbientOnlyWhenLightsAreOff) {
    const std::string scene = k_ortho + R"(
materials: {m: {type: hall, color: [0.5, 0.6, 0.7], diffuse: 0.8}}
shapes: [{type: sphere, radius: 1, material: m}]
)";
    const RenderResult on =
        test::render_result(scene + "integrator: {type: whitted, ambient: [0.2, 0.3, 0.4]}\n");
    test::expect_color(on.film.pixel(16, 16), 0.8f * 0.5f * 0.2f, 0.8f * 0.6f * 0.3f,
                       0.8f * 0.7f * 0.4f);
    test::expect_color(on.film.pixel(20, 20), 0.8f * 0.5f * 0.2f, 0.8f * 0.6f * 0.3f,
                       0.8f * 0.7f * 0.4f);
    const RenderResult off = test::render_result(
        scene + "integrator: {type: whitted, ambient: [0.2, 0.3, 0.4], ambient_term: false}\n");
    test::expect_color(off.film.pixel(16, 16), 0, 0, 0);
}

TEST(Shading, MirrorReflectionOfTheScene) {
    // A constant-F mirror facing the camera reflects the background: pixel = k_sr·F·I_bg.
    const std::string scene = k_ortho + R"(background: [1, 0.5, 0.25]
materials: {m: {type: hall, preset: mirror, specular: 0.9, reflectance: 0.7}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
)";
    const RenderResult on = test::render_result(scene);
    test::expect_color(on.film.pixel(3, 20), 0.63f, 0.315f, 0.1575f);
    const RenderResult off =
        test::render_result(scene + "integrator: {type: whitted, reflection: false}\n");
    test::expect_color(off.film.pixel(3, 20), 0, 0, 0);
}

TEST(Shading, FresnelAtNormalIncidenceInARender) {
    // A dielectric (ior 1.5) mirror seen head-on: k_sr·F(0°) = ((n−1)/(n+1))² = 0.04.
    const RenderResult r = test::render_result(k_ortho + R"(background: 1
materials: {m: {type: hall, diffuse: 0, specular: 1, ior: 1.5}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
)");
    test::expect_color(r.film.pixel(16, 16), 0.04f, 0.04f, 0.04f);
}

TEST(Shading, SlabTransmitsTToTheThickness) {
    // Beer–Lambert through a slab of thickness d = 0.75 between z = 0 and z = −0.75, ior 1 so
    // that nothing reflects or bends: pixel = background · T^d.
    const std::string scene = k_ortho + R"(background: 1
materials:
  slab: {type: hall, preset: glass, ior: 1, transmittance: [0.5, 0.8, 0.9]}
shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: slab}
  - {type: plane, point: [0, 0, -0.75], normal: [0, 0, -1], material: slab}
)";
    const RenderResult on = test::render_result(scene);
    test::expect_color(on.film.pixel(16, 16), std::pow(0.5f, 0.75f), std::pow(0.8f, 0.75f),
                       std::pow(0.9f, 0.75f));
    test::expect_color(on.film.pixel(0, 32), std::pow(0.5f, 0.75f), std::pow(0.8f, 0.75f),
                       std::pow(0.9f, 0.75f));
    const RenderResult off =
        test::render_result(scene + "integrator: {type: whitted, refraction: false}\n");
    test::expect_color(off.film.pixel(16, 16), 0, 0, 0);
}

TEST(Shading, TransmittedHighlightFollowsTheRefractedRay) {
    // A light behind a transmitting plane (ior 1, so T = the view ray): k_st·I·(1−F)·(T·L)^n'.
    const std::string scene = k_ortho + R"(
materials: {m: {type: hall, diffuse: 0, transmission: 0.5, transmission_exponent: 10, ior: 1}}
shapes: [{type: plane, normal: [0, 0, 1], material: m}]
lights: [{type: point, position: [0, 0, -10], intensity: 3}]
)";
    const RenderResult on = test::render_result(scene);
    test::expect_color(on.film.pixel(16, 16), 1.5f, 1.5f, 1.5f);
    // Pixel (0, 16) looks down x = −(1 − 1/33): T·L = 10 / sqrt(x² + 100).
    const double x = -1.0 + 1.0 / 33.0;
    const float expected =
        static_cast<float>(1.5 * std::pow(10.0 / std::sqrt(x * x + 100.0), 10.0));
    test::expect_color(on.film.pixel(0, 16), expected, expected, expected, 2e-6f);
    const RenderResult off =
        test::render_result(scene + "integrator: {type: whitted, transmitted_highlights: false}\n");
    test::expect_color(off.film.pixel(16, 16), 0, 0, 0);
}

TEST(Shading, HighlightPeaksInTheMirrorDirection) {
    // Camera and light symmetric about the y axis over the plane y = 0: the highlight's peak is
    // at the origin, where the camera looks, and equals I·k_sr·F there (N·H = 1).
    const RenderResult r = test::render_result(R"(glint: 1
image: {resolution: [101, 101]}
camera: {position: [0, 2, 4], look_at: [0, 0, 0], fov: 30}
materials: {m: {type: hall, diffuse: 0, specular: 0.5, fresnel: constant, reflectance: 1, exponent: 5000}}
shapes: [{type: plane, material: m}]
lights: [{type: point, position: [0, 2, -4], intensity: 2}]
integrator: {type: whitted, reflection: false}
)");
    int best_x = -1, best_y = -1;
    float best = -1.0f;
    for (int y = 0; y < 101; ++y)
        for (int x = 0; x < 101; ++x)
            if (r.film.pixel(x, y)[0] > best) {
                best = r.film.pixel(x, y)[0];
                best_x = x;
                best_y = y;
            }
    EXPECT_EQ(best_x, 50);
    EXPECT_EQ(best_y, 50);
    EXPECT_NEAR(best, 1.0f, 1e-5f);
}

TEST(Shading, EachLocalTermSwitchedOffRemovesExactlyItsContribution) {
    // A plastic sphere with ambient, diffuse and highlights, and a transmitting plane in front
    // with a light behind it, local shading only (max_depth 0): the image with every term is the
    // sum of the images with one term each, and switching one off removes exactly that image.
    const std::string scene = R"(glint: 1
image: {resolution: [48, 32]}
camera: {position: [0, 1, 5], look_at: [0, 0.5, 0], fov: 45}
materials:
  plastic: {type: hall, preset: plastic, color: [0.7, 0.3, 0.2], exponent: 30}
  sheet: {type: hall, color: [0.2, 0.2, 0.2], diffuse: 0.5, transmission: 0.6, transmission_exponent: 4, ior: 1.3}
shapes:
  - {type: sphere, center: [0, 0.5, 0], radius: 1, material: plastic}
  - {type: polygon, material: sheet, vertices: [[0.4, -0.5, 2], [2, -0.5, 2], [2, 2, 2], [0.4, 2, 2]]}
lights:
  - {type: point, position: [3, 4, 4], intensity: 1}
  - {type: point, position: [1.5, 1, -3], intensity: 0.8}
)";
    const std::string base = "integrator: {type: whitted, max_depth: 0, ambient: 0.1";
    const std::vector<std::string> terms = {"ambient_term", "diffuse", "highlights",
                                            "transmitted_highlights"};
    const RenderResult all = test::render_result(scene + base + "}\n");
    std::vector<Film> only;
    for (const std::string& term : terms) {
        std::string flags;
        for (const std::string& other : terms)
            if (other != term) flags += ", " + other + ": false";
        only.push_back(test::render_result(scene + base + flags + "}\n").film);
        const Film without = test::render_result(scene + base + ", " + term + ": false}\n").film;
        float nonzero = 0.0f;
        for (std::size_t i = 0; i < all.film.rgb.size(); ++i) {
            EXPECT_NEAR(all.film.rgb[i] - without.rgb[i], only.back().rgb[i], 2e-6f) << term;
            nonzero = std::max(nonzero, only.back().rgb[i]);
        }
        EXPECT_GT(nonzero, 0.01f) << term << " must contribute somewhere in this scene";
    }
    for (std::size_t i = 0; i < all.film.rgb.size(); ++i) {
        float sum = 0.0f;
        for (const Film& f : only) sum += f.rgb[i];
        EXPECT_NEAR(all.film.rgb[i], sum, 3e-6f);
    }
}

TEST(Shading, DepthZeroTracesNoSecondaryRays) {
    const std::string scene = k_ortho + R"(background: 1
materials: {g: {type: hall, preset: glass}}
shapes: [{type: sphere, radius: 0.9, material: g}]
lights: [{type: point, position: [0, 3, 3]}]
)";
    const RenderResult zero =
        test::render_result(scene + "integrator: {type: whitted, max_depth: 0}\n");
    EXPECT_EQ(zero.stats.rays.secondary, 0u);
    const RenderResult one =
        test::render_result(scene + "integrator: {type: whitted, max_depth: 1}\n");
    EXPECT_GT(one.stats.rays.secondary, 0u);
    EXPECT_LE(one.stats.rays.secondary,
              2u * 33u * 33u); // at most a mirror and a refracted ray per hit
}

TEST(Shading, DiffuseOnlySceneUsesNoTransmissionMachinery) {
    // Only the plugins the scene names are loaded, and an opaque scene traces no secondary rays
    // and answers shadow rays with occlusion queries only.
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    const SceneDesc desc = validate_scene(*parse_yaml_text(k_ortho + R"(
materials: {m: {type: hall}}
shapes: [{type: sphere, radius: 1, material: m}, {type: plane, point: [0, 0, -1], normal: [0, 0, 1], material: m}]
lights: [{type: point, position: [0, 3, 3]}]
)",
                                                           "t.yaml"),
                                          registry);
    std::vector<std::string> loaded;
    for (const std::string& f : registry.loaded_files())
        loaded.push_back(std::filesystem::path(f).stem());
    // In the order validation meets them: materials, integrator, lights.
    EXPECT_EQ(loaded, (std::vector<std::string>{"hall", "whitted", "point"}));
    auto rs = build_render_scene(desc, registry, AccelOptions{});
    EXPECT_FALSE(rs->has_transmission);
    const RenderResult r = render(*rs, RenderOptions{});
    EXPECT_EQ(r.stats.rays.secondary, 0u);
    // At most one shadow ray per pixel (only lit hits trace one), none of them re-traced.
    EXPECT_GT(r.stats.rays.shadow, 0u);
    EXPECT_LE(r.stats.rays.shadow, 33u * 33u);
}
