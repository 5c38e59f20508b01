// Rays leaving a surface (numerics.md §7 cases 3 and 8): from a point on a sphere, inward rays
// must hit the far end of the chord, 2r·cosθ away, and outward rays must hit nothing, at
// distances T = 0, 1e2 and 1e4 from the camera (render space follows the camera, so only the
// distance between them matters); a convex mesh (a cube) likewise. The rays are built as the
// integrator builds them: from the hit's float position offset by its error bound, with the
// exact double origin alongside (Hit::precise_position).
#include "extremes.h"

#include "glint/render/fresnel.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// A unit vector perpendicular to n.
Vec3d tangent(const Vec3d& n) {
    const Vec3d a = std::fabs(n.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    return (a - n * n.dot(a)).normalized();
}

Ray camera_ray(const Vec3d& d) {
    Ray r = test::make_ray(Vec3f(0.0f), to_float(d));
    r.has_precise = true;
    r.precise_origin = Vec3d(0.0);
    r.precise_direction = d;
    return r;
}

} // namespace

TEST(SelfIntersection, SphereChordsAreExactAndOutwardRaysEscape) {
    for (const double T : {0.0, 1e2, 1e4}) {
        // Unit sphere at distance T + 5 from the camera at the origin, off every axis.
        const Vec3d c = Vec3d(T, T / 2, -T / 4) + Vec3d(0, 0, -5);
        auto rs = test::render_scene("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, "
                                     "-1]}\nshapes: [{type: sphere, center: " +
                                     vec(c.x, c.y, c.z) + "}]\n");
        const double ulp = std::nextafter(float(c.length()), INFINITY) - float(c.length());
        const double tolerance = 1e-5 + 4.0 * ulp; // numerics.md §7 case 3, for float t
        RayCounters counters;
        int inward = 0;
        for (int k = 0; k < 9; ++k) {
            // Camera rays to points spread over the visible cap.
            const Vec3d target = c + Vec3d(0.3 * (k % 3 - 1), 0.3 * (k / 3 - 1), 1.0).normalized();
            const Hit hit = rs->accel->intersect(camera_ray(target.normalized()), counters);
            ASSERT_TRUE(hit.valid()) << T << " " << k;
            const Vec3d n = to_double(hit.geometric_normal);
            const Vec3d u = tangent(n);
            for (const double cos_theta : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
                const double sin_theta = std::sqrt(1.0 - cos_theta * cos_theta);
                const Vec3d in = (-n * cos_theta + u * sin_theta).normalized();
                const Hit far = rs->accel->intersect(leaving_ray(hit, in), counters);
                ASSERT_TRUE(far.valid()) << T << " cos " << cos_theta;
                ++inward;
                // The chord along the exact ray from the exact surface point.
                const double chord = -2.0 * (hit.precise_position - (c - Vec3d(0.0))).dot(in);
                EXPECT_NEAR(chord, 2.0 * cos_theta, 1e-6);
                // The far end of the chord, in double (Hit::precise_position is recomputed along
                // the exact ray); hit.t is Embree's float distance from the offset float origin,
                // which differs by up to the offset over cosθ.
                const Vec3d expected = hit.precise_position + in * chord;
                // Double rounding only: 1e-12·(1 + |C|) (measured 4.5e-13 at T = 1e4; before
                // the fix in src/accel/accel_scene.cpp it was 3e-3 there).
                EXPECT_LE((far.precise_position - expected).length(), 1e-12 * (1.0 + c.length()))
                    << T << " cos " << cos_theta;
                EXPECT_NEAR(far.t, chord, tolerance + 8.0 * ulp / cos_theta)
                    << T << " cos " << cos_theta;
                const Vec3d out = (n * cos_theta + u * sin_theta).normalized();
                EXPECT_FALSE(rs->accel->intersect(leaving_ray(hit, out), counters).valid())
                    << T << " cos " << cos_theta;
            }
        }
        EXPECT_EQ(inward, 54);
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(SelfIntersection, ConvexMeshNeverHitsItselfOnTheWayOut) {
    // A closed unit cube mesh at distance T: reflected (outward) rays from its visible faces
    // hit nothing; rays straight through it (inward along −n) hit the opposite face at t = 1,
    // to 32 float ulps of the distance (the mesh offset, numerics.md §2).
    for (const double T : {0.0, 1e2, 1e4}) {
        const Vec3d lo = Vec3d(T, T / 2, -T / 4) + Vec3d(-0.5, -0.5, -5.5);
        const auto v = [&](int i) {
            return vec(lo.x + (i & 1), lo.y + ((i >> 1) & 1), lo.z + ((i >> 2) & 1));
        };
        std::string vertices;
        for (int i = 0; i < 8; ++i) vertices += (i ? ", " : "") + v(i);
        auto rs = test::render_scene(
            "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
            "shapes: [{type: mesh, vertices: [" +
            vertices +
            "], triangles: [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4], "
            "[2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]]}]\n");
        const Vec3d centre = lo + Vec3d(0.5);
        const double ulp =
            std::nextafter(float(centre.length()), INFINITY) - float(centre.length());
        RayCounters counters;
        int outward = 0;
        for (int k = 0; k < 25; ++k) {
            const Vec3d target = centre + Vec3d(0.18 * (k % 5 - 2), 0.18 * (k / 5 - 2), 0.5);
            const Ray ray = camera_ray(target.normalized());
            const Hit hit = rs->accel->intersect(ray, counters);
            ASSERT_TRUE(hit.valid()) << T << " " << k;
            Vec3d n = to_double(hit.geometric_normal);
            if (n.dot(ray.precise_direction) > 0) n = -n; // meshes are not oriented
            const Vec3d d = ray.precise_direction;
            const Vec3d reflected = (d - n * (2.0 * d.dot(n))).normalized();
            EXPECT_FALSE(rs->accel->intersect(leaving_ray(hit, reflected), counters).valid())
                << T << " " << k;
            ++outward;
            const Hit through = rs->accel->intersect(leaving_ray(hit, -n), counters);
            ASSERT_TRUE(through.valid()) << T << " " << k;
            EXPECT_NEAR(through.t, 1.0, 1e-6 + 32.0 * ulp) << T << " " << k;
        }
        EXPECT_EQ(outward, 25);
    }
}

TEST(SelfIntersection, PlaneLitFromAnyHeightHasNoAcneSeenFrom1e4) {
    // numerics.md §7 case 9: the plane y = 0 lit by a point light at height H ∈ {1e-3, 1, 1e6}
    // above the origin, seen from 1e4 above. Every plane pixel must be lit (no self-shadowing
    // speckle, no leak), with k_dr·C·I·(N·L) = 0.8·H/√(H² + ρ²) for its distance ρ from the
    // light's foot. Lights live in float render space (the camera at the origin), so H is taken
    // as stored: float(H − 1e4) + 1e4 (9.77e-4 for H = 1e-3). Tolerance 1e-5 relative.
    for (const double H : {1e-3, 1.0, 1e6}) {
        const double view = H < 1.0 ? 8e-3 : 8.0 * std::min(H, 1e3); // a view around the foot
        const std::string yaml = "glint: 1\nimage: {resolution: [24, 24]}\n"
                                 "camera: {type: orthographic, height: " +
                                 num(view) +
                                 ", position: [0, 1e4, 0], look_at: [0, 0, 0], up: [0, 0, -1]}\n"
                                 "shapes: [{type: plane}]\n"
                                 "lights: [{type: point, position: " +
                                 vec(0, H, 0) + "}]\n";
        const RenderResult r = render_yaml(yaml);
        const double h = double(static_cast<float>(H - 1e4)) + 1e4;
        int wrong = 0;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const double px = view * ((x + 0.5) / 24 - 0.5), pz = view * ((y + 0.5) / 24 - 0.5);
                // The hit point as rendered: x, z rounded to float in render space (y = −1e4 is
                // exact).
                const double fx = static_cast<float>(px), fz = static_cast<float>(pz);
                const double expected = 0.8 * h / std::sqrt(h * h + fx * fx + fz * fz);
                const float v = r.film.pixel(x, y)[0];
                if (!(v > 0.0f) || std::fabs(v - expected) > 1e-5 * expected) ++wrong;
            }
        EXPECT_EQ(wrong, 0) << "H = " << H;
    }
}

TEST(SelfIntersection, TinyGlassSphereIsCrossed) {
    // numerics.md §7 case 6: r = 1e-5 at the origin seen from 3e-5. Refracted rays (ior 1.5)
    // from every hit must reach the far side of the same sphere, at the chord's end. (A fixed
    // 1/65536 offset, 1.5 r, leaks 45 % of them.) All of 225 rays, hit point to 1e-12 r.
    auto rs = test::render_scene("glint: 1\ncamera: {position: [0, 0, 3e-5], look_at: [0, 0, 0]}\n"
                                 "shapes: [{type: sphere, radius: 1e-5}]\n");
    const Vec3d c(0, 0, -3e-5); // render space
    RayCounters counters;
    int crossed = 0, cast = 0;
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) {
            // Directions across the sphere's disc (half-angle asin(1/3) = 19.5°), inside 95 % of
            // it.
            const Vec3d d =
                Vec3d(0.33 * 0.95 * (i - 7) / 7.0, 0.33 * 0.95 * (j - 7) / 7.0, -1).normalized();
            const Hit hit = rs->accel->intersect(camera_ray(d), counters);
            if (!hit.valid()) continue;
            ++cast;
            const std::optional<Vec3d> in = refract(d, to_double(hit.geometric_normal), 1.5);
            ASSERT_TRUE(in);
            const Hit far = rs->accel->intersect(leaving_ray(hit, *in), counters);
            if (!far.valid() || !(far.primitive == hit.primitive)) continue;
            const double chord = -2.0 * (hit.precise_position - c).dot(*in);
            const Vec3d expected = hit.precise_position + *in * chord;
            if ((far.precise_position - expected).length() <= 1e-12 * 1e-5) ++crossed;
        }
    EXPECT_GT(cast, 150);
    EXPECT_EQ(crossed, cast);
}
