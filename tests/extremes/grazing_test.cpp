// Grazing and tangent rays (numerics.md §7 case 4): rays swept across a sphere's silhouette in
// steps of one float ulp of the radius, and rays grazing a plane. Hit/miss must agree with the
// exact geometry (the ray is exact in float and double, so the truth is l < r: hit, l > r:
// miss), every reported hit must be finite with a unit normal, and rendering a grazing view
// must give no NaN and the right side of the horizon in every pixel.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// The camera sits at the origin, so render space is world space for these scenes.
const std::string k_header =
    "glint: 1\nimage: {resolution: [8, 8]}\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n";

Ray exact_ray(const Vec3d& o, const Vec3d& d) {
    Ray r = test::make_ray(to_float(o), to_float(d));
    r.has_precise = true;
    r.precise_origin = o;
    r.precise_direction = d;
    return r;
}

bool finite_unit(const Vec3f& n) {
    return is_finite(n) && std::fabs(n.length() - 1.0f) < 1e-6f;
}

} // namespace

TEST(Grazing, SweepAcrossASphereSilhouetteFlipsOnceAtTheExactRadius) {
    // Sphere r = 1 at (X, 0, −10), X = 0 and 1e3; rays along +x at height l over its centre,
    // from 20 before it. Below the top l = 1 − k·2^-24, above l = 1 + k·2^-23 (the float spacing
    // on each side of 1), k = 1..64; and the tangent ray l = 1 itself, which may go either way.
    for (const double centre_x : {0.0, 1e3}) {
        auto rs = test::render_scene(k_header + "shapes: [{type: sphere, center: " +
                                     vec(centre_x, 0, -10) + ", radius: 1}]\n");
        RayCounters counters;
        int transitions = 0;
        bool previous = true;
        for (int k = -64; k <= 64; ++k) {
            const double l = k < 0 ? 1.0 + k * 0x1p-24 : 1.0 + k * 0x1p-23;
            ASSERT_EQ(double(static_cast<float>(l)), l);
            const Ray ray = exact_ray(Vec3d(centre_x - 20, l, -10), Vec3d(1, 0, 0));
            const Hit h = rs->accel->intersect(ray, counters);
            if (k < 0) {
                EXPECT_TRUE(h.valid()) << "l = 1 - " << -k << "·2^-24";
            } else if (k > 0) {
                EXPECT_FALSE(h.valid()) << "l = 1 + " << k << "·2^-23";
            }
            if (h.valid()) {
                EXPECT_TRUE(std::isfinite(h.t) && h.t > 18.0f && h.t <= 20.0f) << h.t;
                EXPECT_TRUE(finite_unit(h.geometric_normal));
                EXPECT_TRUE(is_finite(h.position));
            }
            if (h.valid() != previous) ++transitions;
            previous = h.valid();
        }
        EXPECT_EQ(transitions, 1) << centre_x;
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Grazing, TangentRayHitsAtTheTangentPointOrMisses) {
    // l = 1 exactly: the double discriminant is 0, so the only admissible hit is the tangent
    // point (0, 1, −10) at t = 20 with normal +y.
    auto rs = test::render_scene(k_header + "shapes: [{type: sphere, center: [0, 0, -10]}]\n");
    RayCounters counters;
    const Hit h = rs->accel->intersect(exact_ray(Vec3d(-20, 1, -10), Vec3d(1, 0, 0)), counters);
    if (h.valid()) {
        EXPECT_NEAR(h.t, 20.0f, 1e-5f);
        EXPECT_NEAR(h.geometric_normal.y, 1.0f, 1e-6f);
        EXPECT_NEAR(h.position.y, 1.0f, 1e-6f);
    }
}

TEST(Grazing, RaysNearlyParallelToAPlaneHitAtTheExactDistance) {
    // From height 1 along the unit direction d ∝ (1, −s, 0) to the plane y = 0: t = 1/|d_y|,
    // up to 1e7 for s = 1e-7. Parallel rays and rays going up miss.
    auto rs = test::render_scene(k_header + "shapes: [{type: plane}]\n");
    RayCounters counters;
    for (const double s : {1e-1, 1e-3, 1e-5, 1e-7}) {
        const Vec3d d = Vec3d(1, -s, 0).normalized();
        const Hit h = rs->accel->intersect(exact_ray(Vec3d(0, 1, 0), d), counters);
        ASSERT_TRUE(h.valid()) << s;
        const double expected = 1.0 / -d.y;
        EXPECT_NEAR(h.t, expected, 4e-7 * expected) << s; // a few float ulps of t
        EXPECT_EQ(h.position.y, 0.0f) << s;               // projected onto the plane
        EXPECT_TRUE(finite_unit(h.geometric_normal));
    }
    EXPECT_FALSE(rs->accel->intersect(exact_ray(Vec3d(0, 1, 0), Vec3d(1, 0, 0)), counters).valid());
    EXPECT_FALSE(
        rs->accel->intersect(exact_ray(Vec3d(0, 1, 0), Vec3d(1, 1e-7, 0).normalized()), counters)
            .valid());
    // A ray lying in the plane: no hit is reported (the plane has no extent along it) and no NaN.
    const Hit in_plane = rs->accel->intersect(exact_ray(Vec3d(0, 0, 0), Vec3d(1, 0, 0)), counters);
    EXPECT_FALSE(in_plane.valid());
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Grazing, HorizonViewSplitsRowsByTheSignOfTheRayDirection) {
    // Camera 1e-3 above a lit plane looking along it: a pixel shows the plane exactly when its
    // centre ray points down. The horizon is mid-image, between rows 31 and 32; the rows next to
    // it meet the plane at t = 1e-3/|d_y| ≈ 0.11, at a grazing angle of 0.52°.
    const RenderResult r = render_yaml(R"(glint: 1
image: {resolution: [16, 64]}
camera: {position: [0, 1e-3, 0], look_at: [0, 1e-3, -1], fov: 60}
background: [0, 0, 1]
materials: {m: {type: hall, color: [1, 0, 0]}}
shapes: [{type: plane, material: m}]
lights: [{type: directional, direction: [0, -1, 0]}]
)");
    EXPECT_EQ(nonfinite_values(r.film), 0u);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 16; ++x) {
            const Color c = r.film.pixel(x, y);
            if (y < 32) {
                test::expect_color(c, 0, 0, 1, 0); // sky
            } else {
                test::expect_color(c, 1, 0, 0, 1e-6); // plane, N·L = 1
            }
        }
}
