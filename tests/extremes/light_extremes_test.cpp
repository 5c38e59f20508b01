// Lights at distance 0 and far away (numerics.md §7 case 24 for the limits): a point light
// exactly at a shading point lights nothing there (its direction is undefined; before this suite
// glint picked L = +y and lit the point fully), lights up to the coordinate limit 1e15 give the
// closed-form value without NaN/Inf, and positions beyond it are rejected with the key.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// Orthographic camera 5 above the plane y = 0 looking straight down; pixel (2, 2)'s ray hits
// the origin exactly, its neighbours hit (±0.8, 0, ±0.8)·k.
std::string plane_lit_by(const std::string& light) {
    return "glint: 1\nimage: {resolution: [5, 5]}\n"
           "camera: {type: orthographic, height: 4, position: [0, 5, 0], look_at: [0, 0, 0], "
           "up: [0, 0, -1]}\n"
           "materials: {m: {type: hall, color: 0.5}}\n"
           "shapes: [{type: plane, material: m}]\n"
           "lights: [" +
           light + "]\n";
}

} // namespace

TEST(LightExtremes, PointLightAtTheShadingPointLightsNothingThere) {
    for (const std::string falloff : {"none", "pov", "inverse_square"}) {
        const RenderResult r = render_yaml(plane_lit_by(
            "{type: point, position: [0, 0, 0], intensity: 1, falloff: " + falloff + "}"));
        EXPECT_EQ(nonfinite_values(r.film), 0u);
        // At the light: no direction, no light. Elsewhere the light lies in the plane: N·L = 0.
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x) test::expect_color(r.film.pixel(x, y), 0, 0, 0, 0);
    }
}

TEST(LightExtremes, SpotLightAtTheShadingPointLightsNothingThere) {
    const RenderResult r = render_yaml(plane_lit_by(
        "{type: spot, position: [0, 0, 0], point_at: [0, 1, 0], radius: 80, falloff: 85}"));
    test::expect_color(r.film.pixel(2, 2), 0, 0, 0, 0);
    EXPECT_EQ(nonfinite_values(r.film), 0u);
}

TEST(LightExtremes, PointLightJustAboveTheSurfaceIsFullyOn) {
    // The limit from above: 1e-6 over the origin, N·L = 1 there, so k_dr·C·I = 0.5.
    const RenderResult r =
        render_yaml(plane_lit_by("{type: point, position: [0, 1e-6, 0], intensity: 1}"));
    test::expect_color(r.film.pixel(2, 2), 0.5, 0.5, 0.5, 1e-6);
    // Neighbours 0.8 away: N·L = h / 0.8, where h is the light's height as stored: lights
    // live in float render space (camera at the origin, 5 above the plane), so 1e-6 becomes
    // float(1e-6 − 5) + 5 = 2 ulp(5) = 9.54e-7. The expected value uses that height.
    const double h = double(static_cast<float>(1e-6 - 5.0)) + 5.0;
    EXPECT_NEAR(h, 9.5367431640625e-07, 1e-18);
    const double e = 0.5 * h / std::sqrt(0.8 * 0.8 + h * h);
    test::expect_color(r.film.pixel(1, 2), e, e, e, 1e-12);
}

TEST(LightExtremes, PointLightAtTheCoordinateLimit) {
    // 1e15 straight up: L = (0, 1, 0) to 1e-15, so N·L = 1; with 1/d² the intensity 1e18 gives
    // 1e18 / (1e15 − 0)² = 1e-12; both finite.
    const RenderResult none =
        render_yaml(plane_lit_by("{type: point, position: [0, 1e15, 0], intensity: 1}"));
    for (int x = 0; x < 5; ++x) test::expect_color(none.film.pixel(x, 1), 0.5, 0.5, 0.5, 1e-7);
    const RenderResult inv = render_yaml(plane_lit_by(
        "{type: point, position: [0, 1e15, 0], intensity: 1e18, falloff: inverse_square}"));
    EXPECT_NEAR(inv.film.pixel(2, 2)[0], 0.5e-12, 0.5e-12 * 1e-6);
    EXPECT_EQ(nonfinite_values(inv.film), 0u);
}

TEST(LightExtremes, PositionsBeyondTheLimitAndNonFiniteIntensitiesAreRejected) {
    EXPECT_EQ(scene_errors(plane_lit_by("{type: point, position: [0, 1e30, 0]}")),
              std::vector<std::string>{"test.yaml:6:34: error: lights[0] key \"position\": out "
                                       "of range (expected components within +-1e+15)"});
    EXPECT_EQ(scene_errors(plane_lit_by("{type: point, intensity: .inf}")),
              std::vector<std::string>{"test.yaml:6:35: error: lights[0] key \"intensity\": not "
                                       "a number (expected a finite number, got \".inf\")"});
    EXPECT_EQ(
        scene_errors(plane_lit_by("{type: point, intensity: 1e19}")),
        std::vector<std::string>{"test.yaml:6:35: error: lights[0] key \"intensity\": out "
                                 "of range (expected a number in [-1e+18, 1e+18], got 1e+19)"});
}

// More lights than the integrator caches per hit (8): every one still counts once. Twelve
// directional lights of intensity 0.05 at 60° from the normal, around the vertical, on the
// colour-0.5 plane: 12 · 0.05 · 0.5 · cos 60° = 0.15 everywhere, no shadows.
TEST(LightExtremes, LightsBeyondThePerHitCacheEachCountOnce) {
    std::string lights;
    for (int i = 0; i < 12; ++i) {
        const double a = 2.0 * k_pi * i / 12.0;
        const double s = std::sin(k_pi / 3.0), c = std::cos(k_pi / 3.0);
        lights += std::string(i ? ", " : "") + "{type: directional, intensity: 0.05, direction: [" +
                  std::to_string(-s * std::cos(a)) + ", " + std::to_string(-c) + ", " +
                  std::to_string(-s * std::sin(a)) + "]}";
    }
    const RenderResult r = render_yaml(plane_lit_by(lights));
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) test::expect_color(r.film.pixel(x, y), 0.15, 0.15, 0.15, 2e-6);
}
