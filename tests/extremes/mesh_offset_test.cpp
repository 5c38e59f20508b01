// Ray offsets of mesh hits (numerics.md §2; issue 17 deliverable 5): a ray leaving a triangle
// starts off it by the error bound of that triangle's own hit point, not by a bound that
// scales with the largest coordinate of the triangle or of the mesh. Rays are built as the
// integrator builds them (leaving_ray; a shadow ray as whitted.cpp does, stopping 1e-4 short).
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

Ray camera_ray(const Vec3d& d) {
    Ray r = test::make_ray(Vec3f(0.0f), to_float(d));
    r.has_precise = true;
    r.precise_origin = Vec3d(0.0);
    r.precise_direction = d;
    return r;
}

Vec3d tangent(const Vec3d& n) {
    const Vec3d a = std::fabs(n.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    return (a - n * n.dot(a)).normalized();
}

const char* k_cube = "{type: mesh, vertices: [[-0.5, -0.5, -0.5], [0.5, -0.5, -0.5], "
                     "[-0.5, 0.5, -0.5], [0.5, 0.5, -0.5], [-0.5, -0.5, 0.5], [0.5, -0.5, 0.5], "
                     "[-0.5, 0.5, 0.5], [0.5, 0.5, 0.5]], triangles: [[0, 2, 1], [1, 2, 3], "
                     "[4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4], [2, 6, 3], [3, 6, 7], "
                     "[0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]]}";

} // namespace

TEST(MeshOffset, RotatedInstancedCubeNeverHitsItselfOnTheWayOut) {
    // A unit cube mesh placed by an instance rotated off every axis, at distance T from the
    // camera. Embree moves the ray into the instance's space in float, which rounds the origin
    // by a few ulps of |p| in every object axis: the offset must clear that, or rays leaving a
    // face at a grazing angle start behind it and hit it again. From 25 hit points, rays
    // leaving at elevations 1e-4, 1e-2 and 0.3 rad in 8 azimuths hit nothing (the cube is
    // convex), and rays along −n reach the opposite face at t = 1 (1e-6 + 32 ulp(|C|)).
    // With the bound's factor cut from 8 to 0.25 and one of its terms (a), (b) left out, 312 of
    // the 600 leaving rays hit the cube again 1e4 away (the one-ulp step of ray.cpp alone does
    // not clear Embree's float transform).
    for (const double T : {1e2, 1e4}) {
        const Vec3d centre = Vec3d(T, T / 2, -T / 4) + Vec3d(0, 0, -5);
        auto rs = test::render_scene(
            std::string("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
                        "definitions: {cube: ") +
            k_cube +
            "}\nshapes: [{type: instance, of: cube, transform: [{rotate: [31, 47, 13]}, "
            "{translate: " +
            vec(centre.x, centre.y, centre.z) + "}]}]\n");
        const double ulp =
            std::nextafter(float(centre.length()), INFINITY) - float(centre.length());
        RayCounters counters;
        int again = 0, leaving = 0;
        for (int k = 0; k < 25; ++k) {
            const Vec3d target = centre + Vec3d(0.12 * (k % 5 - 2), 0.12 * (k / 5 - 2), 0.0);
            const Ray ray = camera_ray(target.normalized());
            const Hit hit = rs->accel->intersect(ray, counters);
            ASSERT_TRUE(hit.valid()) << T << " " << k;
            Vec3d n = to_double(hit.geometric_normal);
            if (n.dot(ray.precise_direction) > 0) n = -n; // meshes are not oriented
            const Vec3d t1 = tangent(n), t2 = n.cross(t1);
            for (const double elevation : {1e-4, 1e-2, 0.3})
                for (int a = 0; a < 8; ++a) {
                    const double phi = a * k_pi / 4;
                    const Vec3d d =
                        (t1 * std::cos(phi) + t2 * std::sin(phi)) * std::cos(elevation) +
                        n * std::sin(elevation);
                    ++leaving;
                    if (rs->accel->intersect(leaving_ray(hit, d.normalized()), counters).valid())
                        ++again;
                }
            const Hit through = rs->accel->intersect(leaving_ray(hit, -n), counters);
            ASSERT_TRUE(through.valid()) << T << " " << k;
            EXPECT_NEAR(through.t, 1.0, 1e-6 + 32.0 * ulp) << T << " " << k;
        }
        EXPECT_EQ(leaving, 600);
        EXPECT_EQ(again, 0) << "T = " << T;
    }
}

TEST(MeshOffset, LongTiltedSliverNeverHitsItselfOnTheWayOut) {
    // One triangle 2000 long and 0.2 wide, rotated off every axis, 3 from the camera. Embree's
    // float test on it errs by ε·|v − o|·|e1||e2|/|Ng| along the normal (the sliver's
    // condition), far more than the rounding of the hit point itself (|p| ≤ 1000): from 40
    // hit points along it, rays leaving at elevations 1e-5, 1e-4 and 1e-3 rad along the
    // sliver, both ways, hit nothing. A bound of the hit point's rounding alone (pbrt-v4's
    // γ·Σ|b_i p_i| form, term (b) of triangle_error.cpp dropped: tools/mutants.py
    // mesh-offset-no-triangle-test) gave 47 self-hits of 240.
    const auto rot = [](const Vec3d& p) { // a fixed rotation about x, then y, then z
        const double a = 0.5, b = 0.8, c = 0.3;
        Vec3d q(p.x, p.y * std::cos(a) - p.z * std::sin(a), p.y * std::sin(a) + p.z * std::cos(a));
        q = Vec3d(q.x * std::cos(b) + q.z * std::sin(b), q.y,
                  -q.x * std::sin(b) + q.z * std::cos(b));
        return Vec3d(q.x * std::cos(c) - q.y * std::sin(c), q.x * std::sin(c) + q.y * std::cos(c),
                     q.z);
    };
    const double L = 1000.0, W = 0.1;
    const Vec3d c(0.3, 0.2, -3.0);
    const Vec3d v[3] = {rot(Vec3d(-L, 0, 0)) + c, rot(Vec3d(L, 0, W)) + c,
                        rot(Vec3d(L, 0, -W)) + c};
    auto rs =
        test::render_scene("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
                           "shapes: [{type: mesh, vertices: [" +
                           vec(v[0].x, v[0].y, v[0].z) + ", " + vec(v[1].x, v[1].y, v[1].z) + ", " +
                           vec(v[2].x, v[2].y, v[2].z) + "], triangles: [[0, 1, 2]]}]\n");
    RayCounters counters;
    int again = 0, leaving = 0;
    const Vec3d along = rot(Vec3d(1, 0, 0));
    for (int k = 0; k < 40; ++k) {
        // Points along the sliver's axis, across a fraction of its local half-width.
        const double s = 0.02 * L * (k - 20);
        const double half = W * (s + L) / (2 * L);
        const Vec3d target = c + along * s + rot(Vec3d(0, 0, half * 0.3 * ((k % 5) - 2) / 2.0));
        const Ray ray = camera_ray(target.normalized());
        const Hit hit = rs->accel->intersect(ray, counters);
        ASSERT_TRUE(hit.valid()) << k;
        Vec3d n = to_double(hit.geometric_normal);
        if (n.dot(ray.precise_direction) > 0) n = -n;
        for (const double e : {1e-5, 1e-4, 1e-3})
            for (const double way : {1.0, -1.0}) {
                const Vec3d d = (along * way * std::cos(e) + n * std::sin(e)).normalized();
                ++leaving;
                if (rs->accel->intersect(leaving_ray(hit, d), counters).valid()) ++again;
            }
    }
    EXPECT_EQ(leaving, 240);
    EXPECT_EQ(again, 0);
}

TEST(MeshOffset, HugeGroundDoesNotLiftShadowRaysOverASmallDetail) {
    // One mesh: a ground of two triangles spanning 1e6 (y = −1, the camera 1 above it) and a
    // wall 1e-3 high standing on it at x = 0.01 (z from −2 to 2). Shadow rays leave ground
    // points near the wall at an elevation of 0.005 rad, towards +x and −x; one that crosses
    // x = 0.01 does so below 0.07·tan(0.005) = 3.5e-4 and is blocked, one that does not is
    // not. The expected answer is taken from the hit point found (a barycentric point of a
    // triangle 1e6 across is only known to about ε·1e6 = 0.06 in x, so some points land right
    // of the wall). The ground's hit points are exact in y, so their bound along the normal is
    // a few ulps of 1; 32 ε·max|vertex| = 0.95 (the bound before this fix) lifted every shadow
    // ray over the wall: 20 of 40 answers were wrong.
    auto rs = test::render_scene(
        "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, -1, -1]}\n"
        "shapes: [{type: mesh, vertices: [[-5e5, -1, -5e5], [5e5, -1, -5e5], [-5e5, -1, 5e5], "
        "[5e5, -1, 5e5], [0.01, -1, -2], [0.01, -1, 2], [0.01, -0.999, -2], [0.01, -0.999, 2]], "
        "triangles: [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6]]}]\n");
    RayCounters counters;
    int wrong = 0, blocked = 0, open = 0;
    for (int k = 0; k < 20; ++k) {
        const Vec3d target(-1e-5 - 4.5e-6 * k, -1.0, -1.0 + 0.05 * k);
        const Ray ray = camera_ray(target.normalized());
        const Hit hit = rs->accel->intersect(ray, counters);
        ASSERT_TRUE(hit.valid()) << k;
        ASSERT_EQ(hit.precise_position.y, -1.0) << k; // the ground
        ASSERT_LT(std::fabs(hit.precise_position.x - 0.01), 0.07) << k;
        for (const double side : {1.0, -1.0}) {
            const double elevation = 0.005;
            Ray shadow;
            shadow.direction = to_float(Vec3d(side * std::cos(elevation), std::sin(elevation), 0));
            shadow.origin = offset_ray_origin(hit, shadow.direction);
            shadow.tfar = 10.0f * (1.0f - 1e-4f);
            shadow.origin_primitive = hit.primitive;
            shadow.ray_class = RayClass::shadow;
            const bool occluded = rs->accel->occluded(shadow, counters);
            const bool expected = (0.01 - hit.precise_position.x) * side > 0.0;
            if (occluded != expected) ++wrong;
            ++(expected ? blocked : open);
        }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(blocked, 10); // both answers occur
    EXPECT_GT(open, 10);
}
