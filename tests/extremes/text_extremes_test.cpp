// Extreme cases of the text solid (docs/extremes.md "Text"): thickness 1e-6 and 1e6, rays grazing
// the cap plane, text far from the origin, through the real Embree user geometry (one primitive
// per glyph) and the double recompute of accel_scene.cpp. timrom's 'I' (x ∈ [0, 0.296] once its
// bearing is cancelled, y ∈ [0, 0.68]) is the test glyph: its stem contains (0.148, 0.34).
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

std::unique_ptr<RenderScene> text_scene(double thickness, const Vec3d& move = Vec3d(0.0)) {
    char shape[256];
    std::snprintf(shape, sizeof shape,
                  "{type: text, font: timrom.ttf, string: \"I\", thickness: %.17g, transform: "
                  "[{translate: [%.17g, %.17g, %.17g]}]}",
                  thickness, move.x, move.y, move.z);
    return test::render_scene(std::string("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, "
                                          "0, -1]}\nshapes: [") +
                              shape + "]\n");
}

} // namespace

TEST(Text, ThicknessOneMillionthAndOneMillion) {
    for (const double h : {1e-6, 1.0, 1e6}) {
        auto rs = text_scene(h);
        RayCounters counters;
        // Straight down the stem from 10 behind the back cap: the back cap at z = h.
        const Hit back =
            rs->accel->intersect(ray_from({0.148, 0.34, h + 10.0}, {0, 0, -1}), counters);
        ASSERT_TRUE(back.valid()) << h;
        EXPECT_NEAR(back.precise_position.z, h, 1e-12 * (1.0 + h)) << h;
        EXPECT_EQ(to_double(back.geometric_normal), Vec3d(0, 0, 1)) << h;
        // Across the stem inside the slab, at mid depth: the left wall, wherever h puts it.
        const Hit side = rs->accel->intersect(ray_from({-5.0, 0.34, 0.5 * h}, {1, 0, 0}), counters);
        ASSERT_TRUE(side.valid()) << h;
        EXPECT_GT(side.precise_position.x, 0.0) << h;
        EXPECT_LT(side.precise_position.x, 0.148) << h;
        EXPECT_LT(to_double(side.geometric_normal).x, -0.99) << h;
        static double wall = side.precise_position.x;
        EXPECT_NEAR(side.precise_position.x, wall, 1e-14) << h; // the same wall for every h
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Text, RaysGrazingTheBackCapPlane) {
    // Rays along +x at depths h·(1 ∓ k·2⁻²³) (float-exact, as Embree carries rays in float): inside
    // the slab they hit the stem's wall, on or beyond the cap plane they miss; one transition.
    const double h = 0.25;
    auto rs = text_scene(h);
    RayCounters counters;
    int transitions = 0;
    bool last = true;
    for (int k = -8; k <= 8; ++k) {
        const double z = h * (1.0 + k * std::ldexp(1.0, -23));
        const Hit hit = rs->accel->intersect(ray_from({-5.0, 0.34, z}, {1, 0, 0}), counters);
        if (hit.valid() != last) ++transitions;
        last = hit.valid();
        EXPECT_EQ(hit.valid(), k < 0) << k;
    }
    EXPECT_EQ(transitions, 1);
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Text, FarFromTheOrigin) {
    // The text moved 1e6 along x and y: the same cap, at the same distance along the ray.
    for (const double far : {0.0, 1e6}) {
        auto rs = text_scene(0.5, Vec3d(far, far, -20.0));
        RayCounters counters;
        const Hit h =
            rs->accel->intersect(ray_from({far + 0.148, far + 0.34, 0.0}, {0, 0, -1}), counters);
        ASSERT_TRUE(h.valid()) << far;
        EXPECT_NEAR(h.precise_position.z, -19.5, 1e-9) << far;
        EXPECT_NEAR(h.precise_position.x, far + 0.148, 1e-9) << far;
        EXPECT_EQ(to_double(h.geometric_normal), Vec3d(0, 0, 1)) << far;
    }
}
