// Extreme cases of the analytic solids (docs/extremes.md "Solids"): grazing rays, rays along the
// axis, radius ratios of 1e-6 and 1e6, and solids far from the camera, through the real Embree
// user geometry (src/accel/solid_geometry.cpp) and the double recompute of accel_scene.cpp.
// Every value is checked against a closed form.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

std::string v3(double x, double y, double z) {
    return vec(x, y, z);
}

} // namespace

TEST(Solids, BoxSilhouetteSweepFlipsOnceAtTheTopFace) {
    // Rays along −z at heights 1 ∓ k ulp past the top face y = 1 of the box [−1, 1]³ placed 20
    // away: below (or on) the face they hit the front face z = 1 at t = 19, above they miss.
    for (const double x : {0.0, 1e3}) {
        auto rs = scene_with("{type: box, corner1: " + v3(x - 1, -1, -21) +
                             ", corner2: " + v3(x + 1, 1, -19) + "}");
        RayCounters counters;
        int transitions = 0;
        bool last_hit = true;
        for (int k = -64; k <= 64; ++k) {
            const double y =
                k <= 0 ? 1.0 + k * std::ldexp(1.0, -24) : 1.0 + k * std::ldexp(1.0, -23);
            const Hit h = rs->accel->intersect(ray_from({x, y, 0}, {0, 0, -1}), counters);
            const bool hit = h.valid();
            if (hit != last_hit) ++transitions;
            last_hit = hit;
            EXPECT_EQ(hit, k <= 0) << "x " << x << " k " << k;
            if (hit) {
                EXPECT_NEAR(h.precise_position.z, -19.0, 1e-12) << k;
                EXPECT_EQ(to_double(h.geometric_normal), Vec3d(0, 0, 1)) << k;
            }
        }
        EXPECT_EQ(transitions, 1);
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Solids, CameraRaysAimedExactlyAtABoxEdgeMeetTheFloorItStandsOn) {
    // A box standing on the plane y = 0, seen from (0, 20, −30): rays aimed at points of its
    // bottom front edge (x, 0, −6) meet the box and the floor at the same t in exact arithmetic.
    // The ray only touches the box there, so it is the floor that is hit, for every x, as in
    // POV-Ray; without the floor the rays miss, and a box lowered by 1e-9 (no floor) is entered
    // through its front face by all of them. Before the exact camera ray reached the callbacks,
    // the rounding of the float direction put about half of these rays inside the box
    // (incdemo/metals; docs/extremes.md "Rays aimed exactly at an edge").
    struct Case {
        bool floor;
        double drop;
    };
    for (const Case c : {Case{true, 0.0}, Case{false, 0.0}, Case{false, 1e-9}}) {
        auto rs = scene_with(std::string(c.floor ? "{type: plane, point: [0, 0, 0]}, " : "") +
                             "{type: box, corner1: " + v3(-10, -c.drop, -6) +
                             ", corner2: " + v3(10, 2 - c.drop, -4) + "}");
        RayCounters counters;
        const Vec3d eye(0, 20, -30);
        for (int k = -40; k <= 40; ++k) {
            const Vec3d target(0.2 * k + 0.001 * k * k, 0, -6);
            const Hit h =
                rs->accel->intersect(ray_from(eye, (target - eye).normalized()), counters);
            const std::string where = "x " + std::to_string(target.x) + " floor " +
                                      std::to_string(c.floor) + " drop " + std::to_string(c.drop);
            if (!c.floor && c.drop == 0.0) {
                EXPECT_FALSE(h.valid()) << where;
                continue;
            }
            ASSERT_TRUE(h.valid()) << where;
            const Vec3d normal = c.floor ? Vec3d(0, 1, 0) : Vec3d(0, 0, -1);
            EXPECT_EQ(to_double(h.geometric_normal), normal) << where;
            EXPECT_NEAR(h.precise_position.x, target.x, 1e-9) << where;
            EXPECT_NEAR(h.precise_position.y, 0.0, 1e-9) << where;
            EXPECT_NEAR(h.precise_position.z, -6.0, 1e-9) << where;
        }
    }
}

TEST(Solids, BoxChordsFromItsSurfaceAtAnyDistance) {
    // A cube of side 2, 5, 1e2 and 1e4 from the camera: rays leaving a hit on its front face
    // inward reach another face on the exact line from the exact hit point; outward rays escape.
    for (const double T : {0.0, 1e2, 1e4}) {
        const Vec3d c(T, T / 2, -T / 4 - 5);
        auto rs = scene_with("{type: box, corner1: " + v3(c.x - 1, c.y - 1, c.z - 1) +
                             ", corner2: " + v3(c.x + 1, c.y + 1, c.z + 1) + "}");
        RayCounters counters;
        for (int k = 0; k < 9; ++k) {
            const Vec3d target = c + Vec3d(0.4 * (k % 3 - 1), 0.4 * (k / 3 - 1), 1.0);
            const Hit hit =
                rs->accel->intersect(ray_from({0, 0, 0}, target.normalized()), counters);
            ASSERT_TRUE(hit.valid()) << T << " " << k;
            ASSERT_EQ(to_double(hit.geometric_normal), Vec3d(0, 0, 1));
            for (const double cos_theta : {0.5, 0.8, 1.0}) {
                const Vec3d in =
                    Vec3d(std::sqrt(1 - cos_theta * cos_theta) * 0.3, 0, -cos_theta).normalized();
                const Hit far = rs->accel->intersect(leaving_ray(hit, in), counters);
                ASSERT_TRUE(far.valid()) << T << " cos " << cos_theta;
                // Through the back face z = c.z − 1, or a side face for steep rays near an edge.
                const Vec3d p = far.precise_position;
                const double on_face =
                    std::min({std::fabs(p.z - (c.z - 1)), std::fabs(std::fabs(p.x - c.x) - 1.0),
                              std::fabs(std::fabs(p.y - c.y) - 1.0)});
                EXPECT_LE(on_face, 1e-12 * (1 + c.length())) << T;
                // On the exact line from the exact hit point.
                const Vec3d rel = p - hit.precise_position;
                EXPECT_LE((rel - in * rel.dot(in)).length(), 1e-12 * (1 + c.length())) << T;
                const Vec3d out = Vec3d(0.3, 0.1, cos_theta).normalized();
                EXPECT_FALSE(rs->accel->intersect(leaving_ray(hit, out), counters).valid()) << T;
            }
        }
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Solids, CylinderAlongItsAxisHitsTheCapsOrNothingWhenOpen) {
    // Axis along z from z = −30 to −10, radius 2: a ray down the axis meets the cap at t = 10;
    // from the cap it leaves through the base, exactly 20 further. Open: the ray goes through.
    auto rs = scene_with("{type: cylinder, base: [0, 0, -30], cap: [0, 0, -10], radius: 2}");
    RayCounters counters;
    for (const double x : {0.0, 1.0, 1.999999}) {
        const Hit h = rs->accel->intersect(ray_from({x, 0, 0}, {0, 0, -1}), counters);
        ASSERT_TRUE(h.valid()) << x;
        EXPECT_DOUBLE_EQ(h.precise_position.z, -10.0);
        EXPECT_EQ(to_double(h.geometric_normal), Vec3d(0, 0, 1));
        const Hit back = rs->accel->intersect(leaving_ray(h, {0, 0, -1}), counters);
        ASSERT_TRUE(back.valid()) << x;
        EXPECT_NEAR(back.precise_position.z, -30.0, 1e-13);
        EXPECT_EQ(to_double(back.geometric_normal), Vec3d(0, 0, -1));
    }
    auto open =
        scene_with("{type: cylinder, base: [0, 0, -30], cap: [0, 0, -10], radius: 2, open: true}");
    for (const double x : {0.0, 1.0, 1.999999})
        EXPECT_FALSE(open->accel->intersect(ray_from({x, 0, 0}, {0, 0, -1}), counters).valid());
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, CylinderRadiusRatios1e6And1eMinus6) {
    RayCounters counters;
    // A needle: radius 1e-6, length 1, 10 away; a ray across it at offset h from the axis hits
    // at t = 10 − √(r² − h²).
    const double r = 1e-6;
    auto needle = scene_with("{type: cylinder, base: [0, -0.5, -10], cap: [0, 0.5, -10], "
                             "radius: 1e-6}");
    for (const double h : {0.0, 0.5e-6, 0.9e-6, 1.1e-6}) {
        const Hit hit = needle->accel->intersect(ray_from({h, 0, 0}, {0, 0, -1}), counters);
        ASSERT_EQ(hit.valid(), h < r) << h;
        if (hit.valid()) {
            EXPECT_NEAR(hit.precise_position.z, -10.0 + std::sqrt(r * r - h * h), 1e-14) << h;
        }
    }
    // A pancake: radius 1e6, length 1, its cap 10 below the camera, seen straight down and at
    // 45°: cap hits at t = 10 and 10√2, and the rim 1e6 away at the exact radius.
    auto pancake = scene_with("{type: cylinder, base: [0, -11, 0], cap: [0, -10, 0], "
                              "radius: 1e6}");
    Hit hit = pancake->accel->intersect(ray_from({0, 0, 0}, {0, -1, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_DOUBLE_EQ(hit.precise_position.y, -10.0);
    hit = pancake->accel->intersect(ray_from({0, 0, 0}, Vec3d(1, -1, 0).normalized()), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_NEAR(hit.precise_position.x, 10.0, 1e-13);
    hit = pancake->accel->intersect(ray_from({0, -10.5, 0}, {1, 0, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_NEAR(hit.precise_position.x, 1e6, 1e-9);
    EXPECT_NEAR(hit.geometric_normal.x, 1.0, 1e-7); // outward, though met from inside
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, ConeGeneratorGrazingAndApexOnTheAxis) {
    // Pointed cone, base radius 1 at y = −10, apex at y = −8 (the side's slope is 1/2).
    auto rs = scene_with("{type: cone, base: [0, -10, -5], base_radius: 1, cap: [0, -8, -5], "
                         "cap_radius: 0}");
    RayCounters counters;
    // Rays parallel to the generator x = 1 − (y + 10)/2 shifted by ±δ outward/inward: inside
    // they cross the side once and the base, outside they miss.
    const Vec3d along = Vec3d(-1, 2, 0).normalized();
    for (const double delta : {1e-3, 1e-6, -1e-6, -1e-3}) {
        const Vec3d start = Vec3d(1.0 + delta, -10.0, -5.0) - along * 3.0; // below the base
        const Hit hit = rs->accel->intersect(ray_from(start, along), counters);
        EXPECT_EQ(hit.valid(), delta < 0) << delta;
        if (hit.valid()) {
            // Enters through the base y = −10.
            EXPECT_NEAR(hit.precise_position.y, -10.0, 1e-12) << delta;
            EXPECT_NEAR(hit.precise_position.x, 1.0 + delta, 1e-12) << delta;
        }
    }
    // A needle cone, base radius 1e-6, length 1: across it at half height, radius 0.5e-6.
    auto needle = scene_with("{type: cone, base: [0, -0.5, -10], base_radius: 1e-6, "
                             "cap: [0, 0.5, -10], cap_radius: 0}");
    for (const double h : {0.0, 0.4e-6, 0.6e-6}) {
        const Hit hit = needle->accel->intersect(ray_from({h, 0, 0}, {0, 0, -1}), counters);
        ASSERT_EQ(hit.valid(), h < 0.5e-6) << h;
        if (hit.valid()) {
            EXPECT_NEAR(hit.precise_position.z, -10.0 + std::sqrt(0.25e-12 - h * h), 1e-14);
        }
    }
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, DiscHoleRatio1eMinus6AndRaysInItsPlane) {
    // Radius 1, hole 1e-6, 10 away facing the camera: through the hole's centre a ray misses,
    // at 2e-6 from it hits at t = 10; a ray lying in the disc's plane misses, without NaN.
    auto rs = scene_with("{type: disc, center: [0, 0, -10], normal: [0, 0, 1], radius: 1, "
                         "hole_radius: 1e-6}");
    RayCounters counters;
    EXPECT_FALSE(rs->accel->intersect(ray_from({0, 0, 0}, {0, 0, -1}), counters).valid());
    EXPECT_FALSE(rs->accel->intersect(ray_from({0.9e-6, 0, 0}, {0, 0, -1}), counters).valid());
    const Hit hit = rs->accel->intersect(ray_from({2e-6, 0, 0}, {0, 0, -1}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_DOUBLE_EQ(hit.precise_position.z, -10.0);
    EXPECT_EQ(to_double(hit.geometric_normal), Vec3d(0, 0, 1));
    EXPECT_FALSE(rs->accel->intersect(ray_from({-5, 0, -10}, {1, 0, 0}), counters).valid());
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, DiscFarFromTheCamera) {
    // A unit disc 1e6 away, seen along its normal: hit exactly at its plane, to double rounding.
    auto rs = scene_with("{type: disc, center: [0, 0, -1e6], normal: [0, 0, 1], radius: 1}");
    RayCounters counters;
    for (const double x : {0.0, 0.5, 0.999}) {
        const Vec3d d = Vec3d(x, 0, -1e6).normalized();
        const Hit hit = rs->accel->intersect(ray_from({0, 0, 0}, d), counters);
        ASSERT_TRUE(hit.valid()) << x;
        EXPECT_NEAR(hit.precise_position.z, -1e6, 1e-9);
        EXPECT_NEAR(hit.precise_position.x, x, 1e-9);
    }
}

TEST(Solids, TorusThinTubeAndGrazingSilhouette) {
    // R = 1, r = 1e-6, standing in the xy plane 10 away (rotated 90° about x) with the top of
    // its tube at y = 0, so that the float ray Embree traces is the double ray to 1e-13·r: a ray
    // at height h meets it at t = 10 − √(r² − h²) for |h| < r.
    const double r = 1e-6;
    auto rs = scene_with("{type: torus, major_radius: 1, minor_radius: 1e-6, transform: "
                         "[{rotate: [90, 0, 0]}, {translate: [0, -1, -10]}]}");
    RayCounters counters;
    for (const double h : {0.0, 0.5e-6, -0.9e-6, 0.999e-6, 1.001e-6, -1.1e-6}) {
        const Hit hit = rs->accel->intersect(ray_from({0, h, 0}, {0, 0, -1}), counters);
        ASSERT_EQ(hit.valid(), std::fabs(h) < r) << h;
        if (hit.valid()) {
            EXPECT_NEAR(hit.precise_position.z, -10.0 + std::sqrt(r * r - h * h), 2e-14) << h;
        }
    }
    // Down its axis (through the hole) nothing is hit.
    EXPECT_FALSE(rs->accel->intersect(ray_from({0, -1, 0}, {0, 0, -1}), counters).valid());
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, TorusRadiusRatio1e6AndFarAway) {
    // R = 1e6, r = 1 lying in y = −2: straight down at x = 1e6 the ray meets the tube top at
    // t = 1; from 1e4 away horizontally, a ray along x at the tube's height meets the outer
    // side at x = 1e6 + 1.
    auto rs = scene_with("{type: torus, major_radius: 1e6, minor_radius: 1, transform: "
                         "[{translate: [0, -2, 0]}]}");
    RayCounters counters;
    Hit hit = rs->accel->intersect(ray_from({1e6, 0, 0}, {0, -1, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_NEAR(hit.precise_position.y, -1.0, 1e-9);
    EXPECT_NEAR(hit.geometric_normal.y, 1.0, 1e-6);
    hit = rs->accel->intersect(ray_from({1e6 + 1e4, -2, 0}, {-1, 0, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_NEAR(hit.precise_position.x, 1e6 + 1, 1e-8);
    EXPECT_NEAR(hit.geometric_normal.x, 1.0, 1e-6);
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Solids, CameraInsideGlassSolidsStartsInThem) {
    // solids_containing counts closed solids (box, capped cylinder, torus) but not open ones
    // or discs.
    auto rs = test::render_scene(
        "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
        "materials: {glass: {type: povray, transmit: 1, ior: 1.5}}\n"
        "shapes:\n"
        "  - {type: box, corner1: [-1, -1, -1], corner2: [1, 1, 1], material: glass}\n"
        "  - {type: cylinder, base: [0, -2, 0], cap: [0, 2, 0], radius: 3, material: glass}\n"
        "  - {type: cylinder, base: [0, -2, 0], cap: [0, 2, 0], radius: 4, open: true, "
        "material: glass}\n"
        "  - {type: disc, center: [0, 1, 0], normal: [0, 1, 0], radius: 5, material: glass}\n"
        "  - {type: torus, major_radius: 5, minor_radius: 1, material: glass}\n");
    EXPECT_EQ(rs->camera_media.size(), 2u); // the box and the capped cylinder
    auto torus = test::render_scene(
        "glint: 1\ncamera: {position: [5, 0, 0], look_at: [0, 0, -1]}\n"
        "materials: {glass: {type: povray, transmit: 1, ior: 1.5}}\n"
        "shapes: [{type: torus, major_radius: 5, minor_radius: 1, material: glass}]\n");
    EXPECT_EQ(torus->camera_media.size(), 1u);
}

TEST(Solids, InstancedSolidsRenderAsPlacedOnes) {
    // A torus and a box in a definition, placed by an instance under a non-uniform scale and a
    // rotation, render as the same solids written with the composed transform: the hit is found
    // again in double in the instance's space (accel_scene.cpp), so only float rounding of the
    // instance transform in Embree's traversal may differ.
    const std::string head = "glint: 1\nimage: {resolution: [48, 36]}\n"
                             "camera: {position: [0, 1, 6], look_at: [0, 0, 0], fov: 40}\n"
                             "lights: [{type: point, position: [3, 5, 4]}]\n";
    const std::string place = "[{scale: [1.5, 0.7, 1]}, {rotate: [30, 20, 0]}]";
    const Film instanced = test::render_film(
        head +
        "definitions:\n  pair:\n    type: group\n    shapes:\n"
        "      - {type: torus, major_radius: 1, minor_radius: 0.3}\n"
        "      - {type: box, corner1: [-0.4, -0.4, -0.4], corner2: [0.4, 0.4, 0.4]}\n"
        "shapes: [{type: instance, of: pair, transform: " +
        place + "}]\n");
    const Film placed = test::render_film(
        head +
        "shapes:\n  - {type: torus, major_radius: 1, minor_radius: 0.3, transform: " + place +
        "}\n  - {type: box, corner1: [-0.4, -0.4, -0.4], corner2: [0.4, 0.4, 0.4], transform: " +
        place + "}\n");
    EXPECT_LT(max_abs_diff(instanced, placed), 1e-5);
    EXPECT_EQ(nonfinite_values(instanced), 0u);
    // Not two empty images: the solids cover a good part of the frame.
    std::size_t covered = 0;
    for (std::size_t i = 0; i < instanced.rgb.size(); i += 3) covered += instanced.rgb[i] > 0.0f;
    std::printf("instanced solids: %zu of %zu pixels covered, max difference %g\n", covered,
                instanced.rgb.size() / 3, max_abs_diff(instanced, placed));
    EXPECT_GT(covered, 200u);
}
