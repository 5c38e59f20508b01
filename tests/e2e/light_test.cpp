// Light plugins against their closed forms (povray-3.7.md §2), and shadow rays through
// transmitting surfaces.
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

// A white matte plane z = 0 seen head-on by a 33×33 orthographic camera over [−1, 1]²;
// pixel (c, r) looks at x = (c + 0.5)/16.5 − 1, y = 1 − (r + 0.5)/16.5.
std::string plane_scene(const std::string& lights, const std::string& extra = "") {
    return "glint: 1\nimage: {resolution: [33, 33]}\n"
           "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "materials: {white: {type: hall, color: 1}}\n"
           "shapes:\n  - {type: plane, normal: [0, 0, 1], material: white}\n" +
           extra + "lights:\n" + lights;
}

double px(int c) {
    return (c + 0.5) / 16.5 - 1.0;
}
double py(int r) {
    return 1.0 - (r + 0.5) / 16.5;
}

} // namespace

TEST(Lights, PointFalloffs) {
    // Light 2 above the centre: at the centre N·L = 1 and d = 2.
    const Film none =
        test::render_film(plane_scene("  - {type: point, position: [0, 0, 2], intensity: 3}\n"));
    const Film pov = test::render_film(plane_scene(
        "  - {type: point, position: [0, 0, 2], intensity: 3, falloff: pov, fade_distance: 1, "
        "fade_power: 2}\n"));
    const Film square = test::render_film(plane_scene(
        "  - {type: point, position: [0, 0, 2], intensity: 3, falloff: inverse_square}\n"));
    EXPECT_NEAR(none.pixel(16, 16)[0], 3.0f, 1e-6f);
    EXPECT_NEAR(pov.pixel(16, 16)[0], 3.0f * 2.0f / (1.0f + 4.0f), 1e-6f); // I·2/(1 + (d/fd)^p)
    EXPECT_NEAR(square.pixel(16, 16)[0], 3.0f / 4.0f, 1e-6f);
    // Off-centre: N·L = 2/d.
    const double x = px(3), y = py(7), d = std::sqrt(x * x + y * y + 4.0);
    EXPECT_NEAR(none.pixel(3, 7)[0], 3.0 * 2.0 / d, 2e-6);
    EXPECT_NEAR(square.pixel(3, 7)[0], 3.0 * 2.0 / d / (d * d), 2e-6);
}

TEST(Lights, SpotConeMatchesPovRaysCurve) {
    // Spot 1 above the plane aiming straight down: cosθ = 1/d for the pixel at distance d.
    const Film f = test::render_film(plane_scene(
        "  - {type: spot, position: [0, 0, 1], point_at: [0, 0, 0], radius: 20, falloff: 40, "
        "tightness: 3, intensity: 2}\n"));
    const double cos_r = std::cos(radians(20)), cos_f = std::cos(radians(40));
    int inside = 0, blend = 0, outside = 0;
    for (int r = 0; r < 33; r += 2)
        for (int c = 0; c < 33; c += 2) {
            const double x = px(c), y = py(r), d = std::sqrt(x * x + y * y + 1.0);
            const double cos_theta = 1.0 / d;
            double factor = std::pow(cos_theta, 3.0);
            if (cos_theta < cos_r) {
                if (cos_theta < cos_f) {
                    factor = 0.0;
                    ++outside;
                } else {
                    const double u = (cos_theta - cos_f) / (cos_r - cos_f);
                    factor *= (3.0 - 2.0 * u) * u * u;
                    ++blend;
                }
            } else {
                ++inside;
            }
            EXPECT_NEAR(f.pixel(c, r)[0], 2.0 * factor * cos_theta, 2e-6) << c << "," << r;
        }
    EXPECT_GT(inside, 0);
    EXPECT_GT(blend, 0);
    EXPECT_GT(outside, 0);
}

TEST(Lights, DirectionalIsTheSameEverywhere) {
    const Film f = test::render_film(
        plane_scene("  - {type: directional, direction: [0, -1, -1], intensity: 2}\n"));
    for (int c : {0, 16, 32}) EXPECT_NEAR(f.pixel(c, c)[0], 2.0 * std::sqrt(0.5), 1e-6);
}

TEST(Lights, ShadowsThroughATransmittingSheetAreAttenuatedByItsTransmission) {
    // A sheet at z = 1 between the light (z = 3) and the plane: k_st = 0.25 with ior 1 (F = 0),
    // so the plane receives a quarter of the light; an opaque sheet gives full shadow.
    const std::string sheet =
        "  - {type: polygon, material: sheet, vertices: [[-5, -5, 1], [5, -5, 1], [5, 5, 1], "
        "[-5, 5, 1]]}\n";
    const std::string light = "  - {type: point, position: [0, 0, 3], intensity: 1}\n";
    auto scene_with = [&](const std::string& material) {
        std::string s = plane_scene(light, sheet);
        s.replace(s.find("materials: {"), 12, "materials: {sheet: " + material + ", ");
        // Look from below the sheet so the camera sees the plane, not the sheet.
        s.replace(s.find("position: [0, 0, 5]"), 19, "position: [0, 0, 0.5]");
        return s;
    };
    const Film clear =
        test::render_film(scene_with("{type: hall, diffuse: 0, transmission: 0.25, ior: 1}"));
    EXPECT_NEAR(clear.pixel(16, 16)[0], 0.25f, 1e-6f);
    const Film tinted = test::render_film(
        scene_with("{type: hall, diffuse: 0, transmission: [0.5, 0.25, 1], ior: 1}"));
    EXPECT_NEAR(tinted.pixel(16, 16)[0], 0.5f, 1e-6f);
    EXPECT_NEAR(tinted.pixel(16, 16)[1], 0.25f, 1e-6f);
    EXPECT_NEAR(tinted.pixel(16, 16)[2], 1.0f, 1e-6f);
    const Film opaque = test::render_film(scene_with("{type: hall, color: 0.5}"));
    EXPECT_EQ(opaque.pixel(16, 16)[0], 0.0f);
}

TEST(Lights, ShadowThroughGlassIncludesFresnelAndAbsorption) {
    // A glass slab (ior 1.5, T = 0.5 per unit, thickness 1) above the plane, light straight
    // above: the shadow ray crosses two interfaces at normal incidence, (1 − 0.04)² , and one
    // unit of glass, 0.5.
    std::string s =
        plane_scene("  - {type: point, position: [0, 0, 5], intensity: 1}\n",
                    "  - {type: plane, point: [0, 0, 2], normal: [0, 0, 1], material: glass}\n"
                    "  - {type: plane, point: [0, 0, 1], normal: [0, 0, -1], material: glass}\n");
    s.replace(s.find("materials: {"), 12,
              "materials: {glass: {type: hall, preset: glass, transmittance: 0.5}, ");
    s.replace(s.find("position: [0, 0, 5]"), 19, "position: [0, 0, 0.5]");
    const Film f = test::render_film(s);
    EXPECT_NEAR(f.pixel(16, 16)[0], 0.96f * 0.96f * 0.5f, 1e-6f);
}

// POV-Ray's `shadowless` (povray-3.7.md §2): a fill light is not shadowed and adds no
// highlight. A sphere between the light and the plane shadows the ordinary light only.
TEST(Lights, ShadowlessLightsAreNeverShadowedAndAddNoHighlights) {
    // The light at (1, 0, 2); the sphere halfway along the shadow ray of the centre pixel, off
    // the camera's line of sight (0.5 from the axis, radius 0.3).
    const std::string blocker = "  - {type: sphere, center: [0.5, 0, 1], radius: 0.3}\n";
    auto centre = [&](const std::string& light) {
        return test::render_film(plane_scene(light, blocker)).pixel(16, 16)[0];
    };
    const std::string off_axis = "  - {type: point, position: [1, 0, 2], intensity: 3";
    EXPECT_EQ(centre(off_axis + "}\n"), 0.0f); // in the sphere's shadow
    EXPECT_NEAR(centre(off_axis + ", shadowless: true}\n"), 3.0 * 2.0 / std::sqrt(5.0),
                2e-6); // N·L = 2/√5, unshadowed
    const std::string light = "  - {type: point, position: [0, 0, 2], intensity: 3";
    // A POV-Ray phong highlight seen head-on (the light straight above, so the mirrored view
    // ray points at it: cos = 1): present from an ordinary light, absent from a fill light,
    // whose diffuse term k_d·C·(N·L)·I stays.
    auto shiny = [&](const std::string& l) {
        const std::string scene =
            "glint: 1\nimage: {resolution: [33, 33]}\n"
            "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
            "materials: {shiny: {type: povray, pigment: 0.5, ambient: 0, diffuse: 1, phong: 1, "
            "phong_size: 10}}\n"
            "shapes:\n  - {type: plane, normal: [0, 0, 1], material: shiny}\nlights:\n" +
            l;
        return test::render_film(scene).pixel(16, 16)[0];
    };
    EXPECT_NEAR(shiny(light + ", shadowless: true}\n"), 0.5f * 3.0f, 1e-5f);
    EXPECT_NEAR(shiny(light + "}\n"), 0.5f * 3.0f + 3.0f, 1e-4f); // + phong·cos^10·I
}

// POV-Ray's negative lights (crater_dat.pov's `color -0.9` spotlight cuts out a crater): a
// negative intensity takes light away in every term, and is shadowed like any light.
TEST(Lights, NegativeIntensityTakesLightAwayAndIsShadowed) {
    const std::string blocker = "  - {type: sphere, center: [0.5, 0, 1], radius: 0.3}\n";
    auto centre = [&](const std::string& lights, const std::string& extra = "") {
        return test::render_film(plane_scene(lights, extra)).pixel(16, 16);
    };
    const std::string bright = "  - {type: point, position: [0, 0, 2], intensity: 3}\n";
    // Straight above: N·L = 1, so the plane gets I per band; the dark light adds its own I.
    const Color both =
        centre(bright + "  - {type: point, position: [0, 0, 2], intensity: [-1, -2, -4]}\n");
    EXPECT_NEAR(both[0], 2.0f, 1e-6f);
    EXPECT_NEAR(both[1], 1.0f, 1e-6f);
    EXPECT_NEAR(both[2], -1.0f, 1e-6f); // below black, as POV-Ray renders it
    // The dark light at (1, 0, 2) is hidden by the sphere: only the bright one counts.
    const Color shadowed =
        centre(bright + "  - {type: point, position: [1, 0, 2], intensity: -1}\n", blocker);
    EXPECT_NEAR(shadowed[0], 3.0f, 1e-6f);
    // A POV-Ray material: the dark light's phong highlight is negative too.
    const std::string scene =
        "glint: 1\nimage: {resolution: [33, 33]}\n"
        "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "materials: {shiny: {type: povray, pigment: 0.5, ambient: 0, diffuse: 1, phong: 1, "
        "phong_size: 10}}\n"
        "shapes:\n  - {type: plane, normal: [0, 0, 1], material: shiny}\nlights:\n"
        "  - {type: point, position: [0, 0, 2], intensity: -2}\n";
    EXPECT_NEAR(test::render_film(scene).pixel(16, 16)[0], -(0.5f * 2.0f + 2.0f), 1e-4f);
}
