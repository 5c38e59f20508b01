// Intersection through Embree (user geometry, triangles, instances) against closed-form values.
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace glint;
using glint::test::make_ray;

namespace {

std::unique_ptr<RenderScene> scene_with(const std::string& shapes) {
    return test::render_scene("glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
                              "shapes:\n" +
                              shapes);
}

Vec3f random_unit(std::mt19937& rng) {
    std::normal_distribution<float> n;
    return Vec3f(n(rng), n(rng), n(rng)).normalized();
}

} // namespace

TEST(Accel, SphereHitRecord) {
    auto s = scene_with("  - {type: sphere, center: [0, 0, -5], radius: 1}\n");
    RayCounters c;
    Hit h = s->accel->intersect(make_ray({0, 0, 0}, {0, 0, -1}), c);
    ASSERT_TRUE(h.valid());
    EXPECT_FLOAT_EQ(h.t, 4.0f);
    EXPECT_FLOAT_EQ(h.position.z, -4.0f);
    EXPECT_FLOAT_EQ(h.geometric_normal.z, 1.0f);
    EXPECT_GT(h.position_error, 0.0f);
    EXPECT_LT(h.position_error, 1e-5f);
    // Off-axis ray: the hit point lies on the sphere (re-projected) to float precision.
    Hit g = s->accel->intersect(make_ray({0, 0, 0}, Vec3f(0.1f, 0.05f, -1).normalized()), c);
    ASSERT_TRUE(g.valid());
    EXPECT_NEAR((to_double(g.position) - Vec3d(0, 0, -5)).length(), 1.0, 1e-6);
}

TEST(Accel, SecondaryRaysFromTheSphereNeverHitTheirOwnSurfaceFirst) {
    // numerics.md §7 case 8 with the sphere at 1e4 from the origin: reflection rays (outward)
    // hit nothing; refraction rays (inward) reach the far side at the chord length.
    for (float offset : {0.0f, 100.0f, 10000.0f}) {
        const std::string c = std::to_string(offset);
        auto s = scene_with("  - {type: sphere, center: [" + c + ", 0, -5], radius: 1}\n");
        std::mt19937 rng(7);
        RayCounters counters;
        int self_hits = 0, leaks = 0;
        for (int i = 0; i < 2000; ++i) {
            const Vec3f target(offset, 0, -5);
            const Vec3f from = target + random_unit(rng) * 3.0f;
            Hit h = s->accel->intersect(make_ray(from, target - from), counters);
            if (!h.valid()) continue;
            const Vec3f n = h.geometric_normal;
            Vec3f out = random_unit(rng);
            if (out.dot(n) < 0) out = -out;
            Ray reflect = make_ray(offset_ray_origin(h, out), out);
            reflect.origin_primitive = h.primitive;
            if (s->accel->intersect(reflect, counters).valid()) ++self_hits;
            // Refraction check as in numerics.md §7 case 3, for cosθ ∈ [0.1, 1]: closer to
            // tangent the chord is below the hit point's own rounding at 1e4.
            if (out.dot(n) < 0.1f) continue;
            Vec3f in = -out;
            Ray refract = make_ray(offset_ray_origin(h, in), in);
            refract.origin_primitive = h.primitive;
            Hit far = s->accel->intersect(refract, counters);
            const float chord = 2.0f * (-in.dot(n));
            // numerics.md §7 case 3: |t − 2r cosθ| ≤ 1e-5 r + 4 ulp(|C|), plus what the origin
            // offset (the hit's error bound, along the normal) shortens the chord by.
            const float cos_theta = out.dot(n);
            const float tolerance = 1e-5f + 4.0f * (std::nextafter(offset, INFINITY) - offset) +
                                    2.0f * std::sqrt(3.0f) * h.position_error / cos_theta;
            if (!far.valid() || std::fabs(far.t - chord) > tolerance) ++leaks;
        }
        EXPECT_EQ(self_hits, 0) << "offset " << offset;
        EXPECT_EQ(leaks, 0) << "offset " << offset;
    }
}

TEST(Accel, PlaneHitAndNoSelfShadow) {
    auto s = scene_with("  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0]}\n");
    RayCounters c;
    Hit h = s->accel->intersect(make_ray({0, 0, 0}, Vec3f(0, -1, -1)), c);
    ASSERT_TRUE(h.valid());
    EXPECT_FLOAT_EQ(h.t, 1.0f);
    EXPECT_FLOAT_EQ(h.position.y, -1.0f);
    EXPECT_FLOAT_EQ(h.geometric_normal.y, 1.0f);
    Ray up = make_ray(offset_ray_origin(h, {0, 1, 0}), {0.3f, 1, 0});
    up.origin_primitive = h.primitive;
    EXPECT_FALSE(s->accel->occluded(up, c));
}

TEST(Accel, MeshTriangleHitRecord) {
    auto s = scene_with("  - {type: mesh, vertices: [[-1, -1, -3], [1, -1, -3], [0, 1, -3]], "
                        "triangles: [[0, 1, 2]]}\n");
    RayCounters c;
    Hit h = s->accel->intersect(make_ray({0, 0, 0}, {0, 0, -1}), c);
    ASSERT_TRUE(h.valid());
    EXPECT_FLOAT_EQ(h.t, 3.0f);
    EXPECT_FLOAT_EQ(h.position.z, -3.0f);
    EXPECT_FLOAT_EQ(h.geometric_normal.z, 1.0f); // counter-clockwise seen from +z
    EXPECT_FALSE(s->accel->intersect(make_ray({0, 1.01f, 0}, {0, 0, -1}), c).valid());
}

TEST(Accel, ConcavePolygonInteriorTest) {
    // An L-shaped polygon at z = -2: the notch (top-right quadrant) is outside.
    auto s = scene_with("  - {type: polygon, vertices: [[0, 0, -2], [2, 0, -2], [2, 1, -2], "
                        "[1, 1, -2], [1, 2, -2], [0, 2, -2]]}\n");
    RayCounters c;
    auto hits = [&](float x, float y) {
        return s->accel->intersect(make_ray({x, y, 0}, {0, 0, -1}), c).valid();
    };
    EXPECT_TRUE(hits(0.5f, 0.5f));
    EXPECT_TRUE(hits(1.5f, 0.5f));
    EXPECT_TRUE(hits(0.5f, 1.5f));
    EXPECT_FALSE(hits(1.5f, 1.5f)); // the notch
    EXPECT_FALSE(hits(2.5f, 0.5f));
}

TEST(Accel, ClosedMeshIsWatertightFromInside) {
    // A unit cube; rays from its centre towards every vertex and edge midpoint must hit it
    // (numerics.md §7 case 26a; robust mode).
    auto s = scene_with(R"(  - type: mesh
    vertices: [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]]
    triangles: [[0,2,1],[0,3,2],[4,5,6],[4,6,7],[0,1,5],[0,5,4],[3,7,6],[3,6,2],[0,4,7],[0,7,3],[1,2,6],[1,6,5]]
)");
    RayCounters c;
    int misses = 0, total = 0;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z) {
                if (x == 0 && y == 0 && z == 0) continue;
                ++total;
                Hit h = s->accel->intersect(
                    make_ray({0, 0, 0}, Vec3f(float(x), float(y), float(z))), c);
                if (!h.valid()) ++misses;
            }
    EXPECT_EQ(total, 26);
    EXPECT_EQ(misses, 0);
}

TEST(Accel, InstancesPlaceOneShapeSeveralTimes) {
    auto s = test::render_scene(R"(glint: 1
camera: {position: [0, 0, 0], look_at: [0, 0, -1]}
definitions:
  ball: {type: sphere, radius: 0.5}
shapes:
  - {type: instance, of: ball, transform: [{translate: [0, 0, -4]}]}
  - {type: instance, of: ball, transform: [{scale: 2}, {translate: [5, 0, -10]}]}
  - {type: instance, of: ball, transform: [{scale: [1, 3, 1]}, {translate: [0, 5, -10]}]}
)");
    RayCounters c;
    Hit a = s->accel->intersect(make_ray({0, 0, 0}, {0, 0, -1}), c);
    ASSERT_TRUE(a.valid());
    EXPECT_NEAR(a.t, 3.5f, 1e-5f);
    EXPECT_NEAR(a.geometric_normal.z, 1.0f, 1e-6f);
    Hit b = s->accel->intersect(make_ray({5, 0, 0}, {0, 0, -1}), c);
    ASSERT_TRUE(b.valid());
    EXPECT_NEAR(b.t, 9.0f, 1e-5f); // radius 0.5 scaled by 2
    // The ellipsoid (semi-axis 1.5 along y): a ray along -y from above hits at y = 6.5.
    Hit e = s->accel->intersect(make_ray({0, 10, -10}, {0, -1, 0}), c);
    ASSERT_TRUE(e.valid());
    EXPECT_NEAR(e.position.y, 6.5f, 1e-5f);
    EXPECT_NEAR(e.geometric_normal.y, 1.0f, 1e-5f);
    // A side hit on the ellipsoid: the normal is the inverse-transpose one, not the radial one.
    const float y = 5.0f + 1.5f * std::sqrt(0.5f);
    Hit side = s->accel->intersect(make_ray({10, y, -10}, {-1, 0, 0}), c);
    ASSERT_TRUE(side.valid());
    EXPECT_NEAR(side.position.x, 0.5f * std::sqrt(0.5f), 1e-5f);
    const Vec3f expected = Vec3f(std::sqrt(0.5f) / 0.5f, std::sqrt(0.5f) / 1.5f, 0).normalized();
    EXPECT_NEAR(side.geometric_normal.dot(expected), 1.0f, 1e-5f);
}

TEST(Accel, InvalidRaysNeverReachEmbree) {
    auto s = scene_with("  - {type: sphere, center: [0, 0, -5], radius: 1}\n");
    RayCounters c;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_FALSE(s->accel->intersect(make_ray({nan, 0, 0}, {0, 0, -1}), c).valid());
    EXPECT_FALSE(s->accel->intersect(make_ray({0, 0, 0}, {0, inf, -1}), c).valid());
    EXPECT_FALSE(s->accel->intersect(make_ray({0, 0, 0}, {0, 0, 0}), c).valid());
    EXPECT_FALSE(s->accel->intersect(make_ray({2e18f, 0, 0}, {0, 0, -1}), c).valid());
    Ray negative = make_ray({0, 0, 0}, {0, 0, -1});
    negative.tnear = -1.0f;
    EXPECT_FALSE(s->accel->occluded(negative, c));
    EXPECT_EQ(c.invalid, 5u);
}

// Shadow probes pass through surfaces whose material transmits, note them, and stop at opaque
// ones; a transmissive-only query sees only the glass. Spheres, planes and meshes alike.
TEST(Accel, OcclusionProbePassesThroughTransmittingSurfacesOnly) {
    auto s = test::render_scene(
        "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
        "materials:\n  glass: {type: hall, preset: glass}\n  matte: {type: hall}\n"
        "shapes:\n"
        "  - {type: sphere, center: [0, 0, -5], radius: 1, material: glass}\n"
        "  - {type: mesh, material: glass, vertices: [[-1, 2, -3], [1, 2, -3], [0, 4, -3]], "
        "triangles: [[0, 1, 2]]}\n"
        "  - {type: sphere, center: [0, -3, -5], radius: 1, material: matte}\n");
    RayCounters c;
    // Through the glass sphere only.
    Ray through = make_ray({0, 0, 0}, {0, 0, -1});
    SceneQueries::Occlusion o = s->accel->occluded_by_opaque(through, c);
    EXPECT_FALSE(o.blocked);
    EXPECT_TRUE(o.met_transmissive);
    EXPECT_TRUE(s->accel->occluded(through, c)); // an ordinary query is blocked by glass
    // Through the glass triangle only.
    o = s->accel->occluded_by_opaque(make_ray({0, 3, 0}, {0, 0, -1}), c);
    EXPECT_FALSE(o.blocked);
    EXPECT_TRUE(o.met_transmissive);
    // The opaque sphere blocks; a ray missing everything meets nothing.
    o = s->accel->occluded_by_opaque(make_ray({0, -3, 0}, {0, 0, -1}), c);
    EXPECT_TRUE(o.blocked);
    o = s->accel->occluded_by_opaque(make_ray({5, 0, 0}, {0, 0, -1}), c);
    EXPECT_FALSE(o.blocked);
    EXPECT_FALSE(o.met_transmissive);
    // Transmissive-only closest hits see the glass sphere but not the opaque one.
    Ray glass_only = make_ray({0, 0, 0}, {0, 0, -1});
    glass_only.surfaces = SurfaceFilter::transmissive;
    Hit h = s->accel->intersect(glass_only, c);
    ASSERT_TRUE(h.valid());
    EXPECT_FLOAT_EQ(h.t, 4.0f);
    Ray matte_only = make_ray({0, -3, 0}, {0, 0, -1});
    matte_only.surfaces = SurfaceFilter::transmissive;
    EXPECT_FALSE(s->accel->intersect(matte_only, c).valid());
    matte_only.surfaces = SurfaceFilter::opaque;
    EXPECT_TRUE(s->accel->intersect(matte_only, c).valid());
}
