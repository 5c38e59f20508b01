// Fog (include/glint/render/fog.h, POV-Ray reference manual §3.4.3.3) against its closed forms,
// and through the renderer: an emitting plane at depth 5 and the background, as measured in
// POV-Ray 3.7 (docs/povray-compat.md "Fog").
#include "glint/render/fog.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

TEST(Fog, ConstantFogKeepsExpOfMinusDepthOverDistance) {
    Fog fog;
    fog.distance = 4.0;
    EXPECT_DOUBLE_EQ(fog.kept(Vec3d(0.0), Vec3d(0, 0, 1), 5.0), std::exp(-5.0 / 4.0));
    EXPECT_EQ(fog.kept(Vec3d(0.0), Vec3d(0, 0, 1), INFINITY), 0.0);
    EXPECT_EQ(fog.kept(Vec3d(0.0), Vec3d(0, 0, 1), 0.0), 1.0);
}

TEST(Fog, GroundFogIntegratesItsDensityOverTheHeightsCrossed) {
    Fog fog;
    fog.distance = 2.0;
    fog.ground = true;
    fog.offset = 1.0;
    fog.altitude = 0.5;
    // Level at height 2: density 1/(1 + ((2 − 1)/0.5)²) = 1/5 all the way.
    EXPECT_NEAR(fog.kept(Vec3d(0, 2, 0), Vec3d(1, 0, 0), 3.0), std::exp(-3.0 / 5.0 / 2.0), 1e-15);
    // Below the offset: density 1.
    EXPECT_NEAR(fog.kept(Vec3d(0, 0, 0), Vec3d(1, 0, 0), 3.0), std::exp(-3.0 / 2.0), 1e-15);
    // Straight up from height 0 to infinity: ∫ = 1 (to the offset) + 0.5·π/2.
    const double column = 1.0 + 0.5 * M_PI / 2.0;
    EXPECT_NEAR(fog.kept(Vec3d(0, 0, 0), Vec3d(0, 1, 0), INFINITY), std::exp(-column / 2.0), 1e-15);
    // At 30° above the horizon the path through each height is 1/sin 30° = 2 times longer.
    const Vec3d d(std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0);
    EXPECT_NEAR(fog.kept(Vec3d(0, 0, 0), d, INFINITY), std::exp(-column * 2.0 / 2.0), 1e-12);
    // From height 1 to 1.5 (length 1 at 30°): ∫ = 0.5·atan(1) = π/8, path factor 2.
    EXPECT_NEAR(fog.kept(Vec3d(0, 1, 0), d, 1.0), std::exp(-M_PI / 8.0 * 2.0 / 2.0), 1e-12);
    // Down for ever: all the light is lost.
    EXPECT_EQ(fog.kept(Vec3d(0, 5, 0), Vec3d(0, -1, 0), INFINITY), 0.0);
    // `up` turns the heights: along x, the origin at x = 2 is above the offset.
    fog.up = Vec3d(1, 0, 0);
    EXPECT_NEAR(fog.kept(Vec3d(2, 0, 0), Vec3d(0, 0, 1), 3.0), std::exp(-3.0 / 5.0 / 2.0), 1e-15);
}

// POV-Ray 3.7's ground fog, measured (fog_type 2, distance 4, white, offset 0, alt 1; a black
// emitting plane 5 ahead; +FE half floats): the fogged fraction 1 − kept for rays starting at
// height h with slope s (direction <0, s, 1>).
TEST(Fog, GroundFogMatchesPovRaysMeasuredDepths) {
    Fog fog;
    fog.distance = 4.0;
    fog.ground = true;
    fog.altitude = 1.0;
    struct Case {
        double h, s, fogged;
    };
    for (const Case& c :
         {Case{-1, 0.001, 0.713378906}, Case{-1, 0.3, 0.720214844}, Case{0.5, 0.001, 0.631347656},
          Case{0.5, 0.3, 0.428710938}, Case{1, 0.001, 0.463867188}, Case{1, 0.3, 0.296875},
          Case{2, 0.001, 0.220825195}, Case{2, 0.3, 0.148925781}}) {
        const Vec3d dir = Vec3d(0, c.s, 1).normalized();
        const double length = 5.0 / dir.z;
        EXPECT_NEAR(1.0 - fog.kept(Vec3d(0, c.h, -5), dir, length), c.fogged, 6e-4)
            << "h " << c.h << " s " << c.s;
    }
}

namespace {

// An orthographic view of an emitting plane (ambient 1 × ambient light 1 = its pigment) at
// depth 5, or of nothing, through fog of distance 4 and colour F = (0.5, 0.6, 0.7).
Color seen(bool plane, double filter, double transmit) {
    const std::string shapes =
        plane ? "shapes: [{type: plane, normal: [0, 0, 1], material: e}]\n" : "";
    return test::render_film(
               "glint: 1\nimage: {resolution: [3, 3]}\n"
               "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
               "background: [0.1, 0.2, 0.3]\n"
               "materials: {e: {type: povray, pigment: [0.8, 0.4, 0.2], ambient: 1, diffuse: 0}}\n"
               "integrator: {type: whitted, ambient: 1}\n" +
               shapes + "fog: {distance: 4, color: [0.5, 0.6, 0.7], filter: " +
               std::to_string(filter) + ", transmit: " + std::to_string(transmit) + "}\n")
        .pixel(1, 1);
}

} // namespace

TEST(Fog, RenderedColoursMatchPovRaysMeasuredBlend) {
    // POV-Ray 3.7, same scene (+FE half floats): plane 0.5859 0.5425 0.5566 and background
    // 0.5 0.6 0.7 with no filter or transmit; 0.5298 0.5161 0.5410 and 0.3726 0.4680 0.5664
    // with filter 0.5 and transmit 0.3.
    const float kept = static_cast<float>(std::exp(-5.0 / 4.0));
    const Color fog(0.5f, 0.6f, 0.7f), plane(0.8f, 0.4f, 0.2f), background(0.1f, 0.2f, 0.3f);
    auto blend = [&](const Color& c, float k, float f, float t) {
        const float kk = std::max(k, t);
        return c * (Color(1.0f - f) + fog * f) * kk + fog * (1.0f - kk);
    };
    for (const auto& [f, t] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.3}, {0.5, 0.3}}) {
        SCOPED_TRACE(testing::Message() << "filter " << f << " transmit " << t);
        const Color a = seen(true, f, t), b = seen(false, f, t);
        const Color ea = blend(plane, kept, float(f), float(t));
        const Color eb = blend(background, 0.0f, float(f), float(t));
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(a[i], ea[i], 1e-6f);
            EXPECT_NEAR(b[i], eb[i], 1e-6f);
        }
    }
    // The measured POV-Ray values themselves, to its half-float precision (5e-4).
    const Color a = seen(true, 0.5, 0.3), b = seen(false, 0.5, 0.3);
    EXPECT_NEAR(a[0], 0.5298f, 5e-4f);
    EXPECT_NEAR(a[1], 0.5161f, 5e-4f);
    EXPECT_NEAR(a[2], 0.5410f, 5e-4f);
    EXPECT_NEAR(b[0], 0.3726f, 5e-4f);
    EXPECT_NEAR(b[1], 0.4680f, 5e-4f);
    EXPECT_NEAR(b[2], 0.5664f, 5e-4f);
}
