// Extreme cases of the lathe (docs/extremes.md "Lathes"): rays along the axis, level and
// nearly level rays, radius ratios of 1e-6 and 1e6 and a lathe 1e6 from the camera, through the
// real Embree user geometry (src/accel/solid_geometry.cpp) and the double recompute of
// accel_scene.cpp. Every value is checked against a closed form.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

TEST(Lathes, AlongTheAxisThroughCapsAndApexes) {
    // A solid cylinder written as a closed profile (<0,0>, <1,0>, <1,2>, <0,2>) and a double cone
    // (<0,0>, <1,1>, <0,2>), standing on y = −12 under the camera: the ray straight down the
    // axis crosses them exactly where the curve meets the axis (a cap's centre, an apex), where
    // r(t)² has a double root; it hits the top at t = 10 (y = −10).
    for (const char* points : {"[[0, 0], [1, 0], [1, 2], [0, 2]]", "[[0, 0], [1, 1], [0, 2]]"}) {
        auto rs = scene_with(std::string("{type: lathe, points: ") + points +
                             ", transform: [{translate: [0, -12, 0]}]}");
        RayCounters counters;
        const Hit h = rs->accel->intersect(ray_from({0, 0, 0}, {0, -1, 0}), counters);
        ASSERT_TRUE(h.valid()) << points;
        EXPECT_NEAR(h.precise_position.y, -10.0, 1e-12) << points;
        EXPECT_NEAR(h.precise_position.x, 0.0, 1e-12) << points;
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Lathes, LevelAndNearlyLevelRaysAcrossTheShallowSwitch) {
    // The wall <1, 0>, <1, 2> 20 away; rays from the camera at height 1 with slopes from 0 to
    // 1e-3 (both sides of the solver's switch at 1e-5) aimed 0.5 off the axis: the hit is the
    // wall's near side, z = −20 + √0.75 (to first order in the slope, which moves y only).
    auto rs = scene_with("{type: lathe, points: [[1, 0], [1, 2]], transform: [{translate: "
                         "[0, 0, -20]}]}");
    for (double slope : {0.0, 1e-12, 1e-8, 9.9e-6, 1e-5, 1.01e-5, 1e-3}) {
        RayCounters counters;
        const Vec3d d = Vec3d(0.5 / 20.0, slope, -1.0);
        const Hit h = rs->accel->intersect(ray_from({0, 1, 0}, d), counters);
        ASSERT_TRUE(h.valid()) << slope;
        const Vec3d p = h.precise_position;
        // The exact hit of the line with the cylinder x² + (z + 20)² = 1, then its height.
        const double a = d.x * d.x + d.z * d.z, b = d.z * 20.0, c = 400.0 - 1.0;
        const double t = (-b - std::sqrt(b * b - a * c)) / a;
        EXPECT_NEAR(p.z, t * d.z, 1e-12) << slope;
        EXPECT_NEAR(p.y, 1.0 + t * slope, 1e-12) << slope;
        EXPECT_NEAR(p.x * p.x + (p.z + 20.0) * (p.z + 20.0), 1.0, 1e-12) << slope;
    }
}

TEST(Lathes, RadiusRatios1eMinus6And1e6AndFarAway) {
    struct Case {
        double r, height, x, distance, tolerance;
    };
    // A needle (r = 1e-6), a drum (r = 1e6, height 1) and a unit wall 1e6 from the camera.
    for (const Case c : {Case{1e-6, 1.0, 0.5e-6, 20.0, 1e-13}, Case{1e6, 1.0, 0.0, 3e6, 1e-8},
                         Case{1.0, 2.0, 0.5, 1e6, 1e-9}}) {
        auto rs = scene_with("{type: lathe, points: [[" + num(c.r) + ", -" + num(c.height) +
                             "], [" + num(c.r) + ", " + num(c.height) +
                             "]], transform: [{translate: [0, 0, -" + num(c.distance) + "]}]}");
        RayCounters counters;
        const Hit h = rs->accel->intersect(ray_from({c.x, 0, 0}, {0, 0, -1}), counters);
        ASSERT_TRUE(h.valid()) << c.r;
        const double want = -c.distance + std::sqrt(c.r * c.r - c.x * c.x);
        EXPECT_NEAR(h.precise_position.z, want, c.tolerance) << c.r;
        // Beyond the radius: a miss.
        EXPECT_FALSE(
            rs->accel->intersect(ray_from({c.r * 1.001 + c.x, 0, 0}, {0, 0, -1}), counters).valid())
            << c.r;
        EXPECT_EQ(counters.invalid, 0u);
    }
}
