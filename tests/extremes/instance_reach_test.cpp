// Rays that start far from a tiny instance (issue 17 numerics): Embree moves a ray into an
// instance's space in float and asserts (aborting the process) when its origin there exceeds
// 1.844e18. The camera's reach is checked at validation; a secondary ray can start anywhere.
// Such a ray does not enter the instance (src/accel/instance_reach.h): from more than 1e18 of
// the instance's own units away it could not resolve it in float anyway.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

TEST(InstanceReach, MirrorFarAwayReflectingTowardsATinyEllipsoidDoesNotAbort) {
    // An ellipsoid with semi-axes 1e-9, 1e-9, 2e-9 at z = −1 (an Embree instance), a mirror
    // plane 1e10 behind it, an orthographic view 4e-9 high. Rays that miss the ellipsoid reflect
    // off the mirror straight back through its bounding box from 1e10 away: 5e18 in its own
    // space, which aborted the process (SIGABRT in Embree's ray.valid()). Now each pixel whose
    // ray passes within the ellipsoid's outline ((x² + y²) < 1e-18, skipping 2 % around the
    // rim) shows it, and every other pixel is the mirrored background 0.5 plus the highlight
    // of the point light at the camera, k_s·(N·H)^e = 1 at normal incidence: 1.5 exactly (its
    // shadow ray from the mirror passes the ellipsoid at ρ(1 − 1e-10) > 1e-9, as it should).
    const RenderResult r = render_yaml(R"(glint: 1
image: {resolution: [8, 8]}
camera: {type: orthographic, height: 4e-9, position: [0, 0, 0], look_at: [0, 0, -1]}
background: 0.5
materials: {mirror: {type: hall, preset: mirror}, white: {type: hall, color: 1}}
shapes:
  - {type: sphere, material: white, transform: [{scale: [1e-9, 1e-9, 2e-9]}, {translate: [0, 0, -1]}]}
  - {type: plane, point: [0, 0, -1e10], normal: [0, 0, 1], material: mirror}
lights: [{type: point, position: [0, 0, 0]}]
)");
    EXPECT_EQ(nonfinite_values(r.film), 0u);
    int ellipsoid = 0, mirrored = 0, wrong = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const double px = 4e-9 * ((x + 0.5) / 8 - 0.5), py = 4e-9 * (0.5 - (y + 0.5) / 8);
            const double rho2 = (px * px + py * py) / 1e-18;
            if (std::fabs(rho2 - 1.0) < 0.02) continue;
            const float v = r.film.pixel(x, y)[0];
            if (rho2 < 1.0) {
                ++ellipsoid;
                if (!(v > 0.0f && v < 1.5f)) ++wrong; // lit by the light at the camera
            } else {
                ++mirrored;
                if (v != 1.5f) ++wrong;
            }
        }
    EXPECT_GE(ellipsoid, 8);
    EXPECT_GE(mirrored, 20);
    EXPECT_EQ(wrong, 0);
}

TEST(InstanceReach, RayFromBeyondTheFloatReachMissesAndOneFromNearerHits) {
    // Direct queries at the same ellipsoid: aimed at its centre from 1e5 away (1e14 in its own
    // space) the ray hits it at t = 1e5 + 1 − 2e-9 (to 4 float ulps of t: the ray has no double
    // form, and its origin is 5e13 in the ellipsoid's space); from 1e10 away (5e18 in its own
    // space) it does not enter it and meets nothing.
    auto rs = test::render_scene(
        "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
        "shapes: [{type: sphere, transform: [{scale: [1e-9, 1e-9, 2e-9]}, {translate: [0, 0, "
        "-1]}]}]\n");
    RayCounters counters;
    for (const double from : {1e5, 1e10}) {
        Ray ray = test::make_ray(Vec3f(0.0f, 0.0f, static_cast<float>(from)), Vec3f(0, 0, -1));
        const Hit hit = rs->accel->intersect(ray, counters);
        if (from < 1e6) {
            ASSERT_TRUE(hit.valid());
            const double t = from + 1.0 - 2e-9;
            EXPECT_NEAR(hit.t, t, 4.0 * (std::nextafter(float(t), INFINITY) - float(t)));
        } else {
            EXPECT_FALSE(hit.valid());
            EXPECT_FALSE(rs->accel->occluded(ray, counters));
        }
    }
    EXPECT_EQ(counters.invalid, 0u);
}
