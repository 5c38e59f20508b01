// The solid contract (glint/geometry/solid.h) against closed forms: crossing distances and
// normals of every kind, inside tests, transformed and non-uniformly scaled solids, open vs
// capped ends, the disc's hole, and the torus' accuracy against a long-double reference.
#include "glint/geometry/solid.h"
#include "glint/geometry/solid_surface.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace glint;

namespace {

SolidShape sphere(Vec3d c, double r) {
    SolidShape s;
    s.kind = SolidKind::sphere;
    s.a = c;
    s.r0 = r;
    return s;
}

SolidShape box(Vec3d lo, Vec3d hi) {
    SolidShape s;
    s.kind = SolidKind::box;
    s.a = lo;
    s.b = hi;
    return s;
}

SolidShape cylinder(Vec3d base, Vec3d cap, double r, bool open = false) {
    SolidShape s;
    s.kind = SolidKind::cylinder;
    s.a = base;
    s.b = cap;
    s.r0 = r;
    s.open = open;
    return s;
}

SolidShape cone(Vec3d base, double rb, Vec3d cap, double rc, bool open = false) {
    SolidShape s;
    s.kind = SolidKind::cone;
    s.a = base;
    s.b = cap;
    s.r0 = rb;
    s.r1 = rc;
    s.open = open;
    return s;
}

SolidShape torus(double major, double minor) {
    SolidShape s;
    s.kind = SolidKind::torus;
    s.r0 = major;
    s.r1 = minor;
    return s;
}

void place(SolidShape& s, const Mat4d& m) {
    s.to_render = m;
    s.to_object = m.inverse();
}

void expect_near(const Vec3d& a, const Vec3d& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(Solid, SphereBothCrossings) {
    const CrossingList c = solid_crossings(sphere({0, 0, 0}, 2), {0, 0, 10}, {0, 0, -1});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 8.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 12.0);
    expect_near(c.at[0].normal, {0, 0, 1}, 1e-15);
    expect_near(c.at[1].normal, {0, 0, -1}, 1e-15);
}

TEST(Solid, SphereCrossingsBehindTheOriginAreListed) {
    // The whole line: an origin inside gives one negative and one positive crossing.
    const CrossingList c = solid_crossings(sphere({0, 0, 0}, 2), {0, 0, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, -2.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 2.0);
}

TEST(Solid, SphereNonUniformScaleIsAnEllipsoid) {
    // x²/9 + y² + z² = 1: along x from 10, crossings at 10 ∓ 3; normal at (0, 1/√2·... ) checked
    // at the pole of y: gradient (2x/9, 2y, 2z) at (0,1,0) is +y.
    SolidShape s = sphere({0, 0, 0}, 1);
    place(s, Mat4d().setScale(Vec3d(3, 1, 1)));
    CrossingList c = solid_crossings(s, {10, 0, 0}, {-1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 7.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 13.0, 1e-14);
    // At (1.5, y, 0) with 1.5²/9 + y² = 1, y = √0.75: normal ∝ (2·1.5/9, 2y, 0).
    const double y = std::sqrt(0.75);
    c = solid_crossings(s, {1.5, 5, 0}, {0, -1, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 5.0 - y, 1e-14);
    expect_near(c.at[0].normal, Vec3d(1.0 / 3.0, 2 * y, 0).normalized(), 1e-14);
    EXPECT_TRUE(solid_inside(s, {2.9, 0, 0}));
    EXPECT_FALSE(solid_inside(s, {0, 1.1, 0}));
}

TEST(Solid, PlaneHalfSpace) {
    SolidShape s;
    s.kind = SolidKind::plane;
    s.a = {0, 1, 0};
    s.r0 = 2.0; // y ≤ 2
    const CrossingList c = solid_crossings(s, {0, 10, 0}, {0, -2, 0});
    ASSERT_EQ(c.count, 1);
    EXPECT_DOUBLE_EQ(c.at[0].t, 4.0);
    expect_near(c.at[0].normal, {0, 1, 0}, 0.0);
    EXPECT_EQ(solid_crossings(s, {0, 10, 0}, {1, 0, 0}).count, 0);
    EXPECT_TRUE(solid_inside(s, {0, 1.9, 0}));
    EXPECT_FALSE(solid_inside(s, {0, 2.1, 0}));
    Vec3d lo, hi;
    solid_bounds(s, lo, hi);
    EXPECT_LT(lo.y, -1e15);
    EXPECT_GT(hi.y, 1e15);
}

TEST(Solid, BoxSlabs) {
    const SolidShape s = box({-1, -2, -3}, {1, 2, 3});
    CrossingList c = solid_crossings(s, {-5, 0, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 4.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 6.0);
    expect_near(c.at[0].normal, {-1, 0, 0}, 0.0);
    expect_near(c.at[1].normal, {1, 0, 0}, 0.0);
    // Diagonal, entering through the top face y = 2 at t = 1 from (0, 3, 0) along (0.1, -1, 0.2).
    c = solid_crossings(s, {0, 3, 0}, {0.1, -1, 0.2});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 1.0);
    expect_near(c.at[0].normal, {0, 1, 0}, 0.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 5.0); // out through y = −2
    // A ray in the plane of a face (origin on it, parallel): no NaN, inside the slab counts.
    c = solid_crossings(s, {-5, 2, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 4.0);
    // Parallel and outside a slab: no crossing.
    EXPECT_EQ(solid_crossings(s, {-5, 2.5, 0}, {1, 0, 0}).count, 0);
    // Through an edge only: an empty interval, no crossing.
    EXPECT_EQ(solid_crossings(s, {0, 3, 0}, {1, -1, 0}).count, 0);
    EXPECT_TRUE(solid_inside(s, {0.9, 1.9, -2.9}));
    EXPECT_FALSE(solid_inside(s, {1.0, 0, 0})); // on the face: not strictly inside
    Vec3d lo, hi;
    solid_bounds(s, lo, hi);
    expect_near(lo, {-1, -2, -3}, 0.0);
    expect_near(hi, {1, 2, 3}, 0.0);
}

TEST(Solid, RotatedBoxNormalsAndBounds) {
    // The unit cube rotated 45° about y: along x from far away the first face met is at
    // x = −√2/2·... the corner edge; aim at the face centre instead: face normal (−1,0,−1)/√2.
    SolidShape s = box({-1, -1, -1}, {1, 1, 1});
    place(s, Mat4d().setAxisAngle(Vec3d(0, 1, 0), radians(45.0)));
    const Vec3d n_face = transform_normal(s.to_object, Vec3d(-1, 0, 0)).normalized();
    const Vec3d target = n_face; // the face centre is at unit distance along its normal
    const CrossingList c = solid_crossings(s, target + n_face * 4.0, -n_face);
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 4.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 6.0, 1e-14);
    expect_near(c.at[0].normal, n_face, 1e-15);
    Vec3d lo, hi;
    solid_bounds(s, lo, hi);
    EXPECT_NEAR(hi.x, std::sqrt(2.0), 1e-14);
    EXPECT_NEAR(hi.y, 1.0, 1e-14);
}

TEST(Solid, CylinderCappedSideAndCaps) {
    const SolidShape s = cylinder({0, 0, 0}, {0, 4, 0}, 1.0);
    // Across the side at y = 2.
    CrossingList c = solid_crossings(s, {-5, 2, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 4.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 6.0);
    expect_near(c.at[0].normal, {-1, 0, 0}, 1e-15);
    // Along the axis: the two caps.
    c = solid_crossings(s, {0.5, 10, 0}, {0, -1, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 6.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 10.0);
    expect_near(c.at[0].normal, {0, 1, 0}, 0.0);
    expect_near(c.at[1].normal, {0, -1, 0}, 0.0);
    // In through the cap, out through the side: from (0, 5, 0) towards (1, 3, 0)·…
    c = solid_crossings(s, {0, 5, 0}, {1, -2, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 0.5); // y = 4
    EXPECT_DOUBLE_EQ(c.at[1].t, 1.0); // x = 1 at y = 3
    EXPECT_TRUE(solid_inside(s, {0.5, 3.9, 0.5}));
    EXPECT_FALSE(solid_inside(s, {0.5, 4.1, 0}));
    EXPECT_FALSE(solid_inside(s, {0.8, 2, 0.8}));
}

TEST(Solid, OpenCylinderHasNoCaps) {
    const SolidShape s = cylinder({0, 0, 0}, {0, 4, 0}, 1.0, true);
    EXPECT_EQ(solid_crossings(s, {0.5, 10, 0}, {0, -1, 0}).count, 0);
    const CrossingList c = solid_crossings(s, {0, 5, 0}, {1, -2, 0});
    ASSERT_EQ(c.count, 1);
    EXPECT_DOUBLE_EQ(c.at[0].t, 1.0);
}

TEST(Solid, ObliqueCylinderAndScaledCylinder) {
    // Axis along (1,1,0)/√2 from the origin, length 10·√2, radius 1: a ray along z through
    // (3,3,·) crosses the side at z = ±1.
    const SolidShape s = cylinder({0, 0, 0}, {10, 10, 0}, 1.0);
    CrossingList c = solid_crossings(s, {3, 3, 5}, {0, 0, -1});
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 4.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 6.0, 1e-14);
    expect_near(c.at[0].normal, {0, 0, 1}, 1e-14);
    // A y-axis cylinder scaled by 2 in z: an elliptic section, z semi-axis 2.
    SolidShape e = cylinder({0, 0, 0}, {0, 1, 0}, 1.0);
    place(e, Mat4d().setScale(Vec3d(1, 1, 2)));
    c = solid_crossings(e, {0, 0.5, 10}, {0, 0, -1});
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 8.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 12.0, 1e-14);
}

TEST(Solid, ConeTruncatedAndPointed) {
    // Base radius 2 at y = 0, cap radius 1 at y = 2: R(y) = 2 − y/2. Across at y = 1: R = 1.5.
    const SolidShape s = cone({0, 0, 0}, 2.0, {0, 2, 0}, 1.0);
    CrossingList c = solid_crossings(s, {-5, 1, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 3.5);
    EXPECT_DOUBLE_EQ(c.at[1].t, 6.5);
    // Side normal ∝ (radial) + (0, 1/2, 0): (−1, 0.5, 0)/|·| on the −x side.
    expect_near(c.at[0].normal, Vec3d(-1, 0.5, 0).normalized(), 1e-15);
    // Down the axis: caps at y = 2 and y = 0.
    c = solid_crossings(s, {0, 5, 0}, {0, -1, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 3.0);
    EXPECT_DOUBLE_EQ(c.at[1].t, 5.0);
    // Pointed cone (cap radius 0): a ray along the axis enters through the apex region and the
    // base; the apex has no cap, so the side gives the entry at the tip.
    const SolidShape p = cone({0, 0, 0}, 1.0, {0, 1, 0}, 0.0);
    c = solid_crossings(p, {0.25, 5, 0}, {0, -1, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_DOUBLE_EQ(c.at[0].t, 4.25); // side at y = 0.75, R = 0.25
    EXPECT_DOUBLE_EQ(c.at[1].t, 5.0);  // base
    EXPECT_TRUE(solid_inside(p, {0.2, 0.7, 0}));
    EXPECT_FALSE(solid_inside(p, {0.3, 0.75, 0}));
    // A line parallel to a generator (slope 1) meets the side once: from (−3, −1, 0) along
    // (1, −1, 0)… the generator x = 1 − y; the parallel line x + y = c meets it nowhere unless it
    // is the generator. Use the opposite generator x = −(1 − y): line along (1, 1, 0)·… from
    // (−1.5, 0.5 − 1, 0): x − y = −0.5 hits x = 1 − y at y = 0.75 only.
    c = solid_crossings(cone({0, 0, 0}, 1.0, {0, 1, 0}, 0.0, true), {-1.5, -1, 0}, {1, 1, 0});
    ASSERT_EQ(c.count, 1);
    EXPECT_DOUBLE_EQ(c.at[0].t, 1.75);
}

TEST(Solid, OpenConeHasNoCaps) {
    const SolidShape s = cone({0, 0, 0}, 2.0, {0, 2, 0}, 1.0, true);
    EXPECT_EQ(solid_crossings(s, {0, 5, 0}, {0, -1, 0}).count, 0);
}

TEST(Solid, DiscWithHole) {
    SolidShape s;
    s.kind = SolidKind::disc;
    s.a = {0, 1, 0};
    s.b = {0, 0, 1};
    s.r0 = 2.0;
    s.r1 = 0.5;
    CrossingList c = solid_crossings(s, {1, 1, 5}, {0, 0, -1});
    ASSERT_EQ(c.count, 1);
    EXPECT_DOUBLE_EQ(c.at[0].t, 5.0);
    expect_near(c.at[0].normal, {0, 0, 1}, 0.0);
    EXPECT_EQ(solid_crossings(s, {0.2, 1, 5}, {0, 0, -1}).count, 0); // in the hole
    EXPECT_EQ(solid_crossings(s, {2.1, 1, 5}, {0, 0, -1}).count, 0); // outside
    EXPECT_EQ(solid_crossings(s, {1, 1, 5}, {1, 0, 0}).count, 0);    // parallel
    EXPECT_TRUE(solid_inside(s, {10, 10, -0.1}));                    // the half-space below
    EXPECT_FALSE(solid_inside(s, {0, 1, 0.1}));
    Vec3d lo, hi;
    solid_bounds(s, lo, hi);
    expect_near(lo, {-2, -1, 0}, 0.0);
    expect_near(hi, {2, 3, 0}, 0.0);
}

TEST(Solid, TorusFourCrossings) {
    // R = 3, r = 1 in the xz plane: along x through the centre, crossings at ±4 and ±2.
    const SolidShape s = torus(3.0, 1.0);
    CrossingList c = solid_crossings(s, {-10, 0, 0}, {1, 0, 0});
    ASSERT_EQ(c.count, 4);
    EXPECT_NEAR(c.at[0].t, 6.0, 1e-14);
    EXPECT_NEAR(c.at[1].t, 8.0, 1e-14);
    EXPECT_NEAR(c.at[2].t, 12.0, 1e-14);
    EXPECT_NEAR(c.at[3].t, 14.0, 1e-14);
    expect_near(c.at[0].normal, {-1, 0, 0}, 1e-14);
    expect_near(c.at[1].normal, {1, 0, 0}, 1e-14);
    // Down the y axis: through the hole, nothing.
    EXPECT_EQ(solid_crossings(s, {0, 10, 0}, {0, -1, 0}).count, 0);
    // Down through the tube at x = 3: y = ±1.
    c = solid_crossings(s, {3, 10, 0}, {0, -2, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_NEAR(c.at[0].t, 4.5, 1e-14);
    EXPECT_NEAR(c.at[1].t, 5.5, 1e-14);
    expect_near(c.at[0].normal, {0, 1, 0}, 1e-14);
    EXPECT_TRUE(solid_inside(s, {0, 0.5, 3.2}));
    EXPECT_FALSE(solid_inside(s, {0, 0, 0}));
}

namespace {

// Long-double signed distance to the tube along the line, and its root by Newton started at
// the double result: the reference the double solver is measured against.
long double tube_residual(long double big_r, long double r, const Vec3d& o, const Vec3d& d,
                          long double t) {
    const long double x = o.x + t * (long double)d.x, y = o.y + t * (long double)d.y,
                      z = o.z + t * (long double)d.z;
    const long double rho = std::sqrt(x * x + z * z);
    return std::sqrt((rho - big_r) * (rho - big_r) + y * y) - r;
}

long double reference_root(long double big_r, long double r, const Vec3d& o, const Vec3d& d,
                           double t) {
    // Newton on the long-double distance with its exact derivative (∇dist · d).
    long double x = t;
    for (int i = 0; i < 20; ++i) {
        const long double px = o.x + x * (long double)d.x, py = o.y + x * (long double)d.y,
                          pz = o.z + x * (long double)d.z;
        const long double rho = std::sqrt(px * px + pz * pz);
        const long double dist = std::sqrt((rho - big_r) * (rho - big_r) + py * py);
        const long double drho = (px * d.x + pz * d.z) / rho;
        const long double slope = ((rho - big_r) * drho + py * d.y) / dist;
        if (slope == 0.0L) break;
        const long double step = (dist - r) / slope;
        x -= step;
        if (std::fabs(step) <= 1e-19L * std::fabs(x)) break;
    }
    return x;
}

struct TorusErrors {
    double residual = 0.0; // worst |dist − r| / r at the returned t (long double)
    double forward = 0.0;  // worst |t − t_ref| / r, rays meeting the surface at |d·n| ≥ 0.1
    int misses = 0;        // rays through a surface point with no crossing there
};

// Rays from `distance` away, aimed at random points on the tube from random directions.
TorusErrors torus_errors(double big_r, double r, double distance, int n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * k_pi);
    std::normal_distribution<double> gauss;
    const SolidShape s = torus(big_r, r);
    TorusErrors e;
    for (int i = 0; i < n; ++i) {
        const double phi = angle(rng), theta = angle(rng);
        const Vec3d target((big_r + r * std::cos(theta)) * std::cos(phi), r * std::sin(theta),
                           (big_r + r * std::cos(theta)) * std::sin(phi));
        const Vec3d normal(std::cos(theta) * std::cos(phi), std::sin(theta),
                           std::cos(theta) * std::sin(phi));
        Vec3d dir(gauss(rng), gauss(rng), gauss(rng));
        dir.normalize();
        const Vec3d o = target - dir * distance;
        const CrossingList c = solid_crossings(s, o, dir);
        // The crossing nearest the target (the ray may meet the tube elsewhere too).
        double best = INFINITY;
        for (int k = 0; k < c.count; ++k)
            if (std::fabs(c.at[k].t - distance) < std::fabs(best - distance)) best = c.at[k].t;
        if (!std::isfinite(best) || std::fabs(best - distance) > 2.0 * r) {
            ++e.misses;
            continue;
        }
        e.residual =
            std::max(e.residual, double(std::fabs(tube_residual(big_r, r, o, dir, best))) / r);
        if (std::fabs(dir.dot(normal)) >= 0.1) {
            const long double ref = reference_root(big_r, r, o, dir, best);
            e.forward = std::max(e.forward, double(std::fabs(best - ref)) / r);
        }
    }
    return e;
}

} // namespace

TEST(Solid, TorusAccuracyAgainstLongDouble) {
    // Measured worst errors (docs/extremes.md "Torus"); asserted with a margin of ~10. The
    // residual is the backward error (how far off the surface the reported point is), the
    // forward error that of t for rays not grazing the surface.
    struct Case {
        double r, distance, residual, forward;
    };
    for (const Case& k : {Case{0.25, 10.0, 1e-13, 2e-13}, Case{1e-3, 10.0, 2e-11, 6e-11},
                          Case{1e-6, 10.0, 2e-8, 7e-8}, Case{0.25, 1e4, 8e-11, 2e-10}}) {
        const TorusErrors e = torus_errors(1.0, k.r, k.distance, 2000);
        std::printf("torus R=1 r=%g from %g: residual/r %.3g, forward/r %.3g, misses %d\n", k.r,
                    k.distance, e.residual, e.forward, e.misses);
        EXPECT_EQ(e.misses, 0) << "r " << k.r;
        EXPECT_LT(e.residual, k.residual) << "r " << k.r;
        EXPECT_LT(e.forward, k.forward) << "r " << k.r;
    }
}

TEST(Solid, SurfacePointsSnapOntoFlatFacesExactly) {
    // A hit on the box face y = −5 rounded to either side of it comes back exactly on it, so a
    // checker cell boundary at −5 is never crossed by rounding (incdemo/transforms.pov).
    const SolidShape b = box({-10, -6, -10}, {10, -5, 10});
    EXPECT_EQ(solid_surface_point(b, {0.3, -5.0 + 1e-15, 0.2}), Vec3d(0.3, -5.0, 0.2));
    EXPECT_EQ(solid_surface_point(b, {0.3, -5.0 - 1e-15, 0.2}), Vec3d(0.3, -5.0, 0.2));
    EXPECT_EQ(solid_surface_point(b, {10.0 - 1e-14, -5.5, 1}), Vec3d(10.0, -5.5, 1));
    // A cylinder cap, and its side left alone.
    const SolidShape c = cylinder({0, 0, 0}, {0, 2, 0}, 1.0);
    EXPECT_EQ(solid_surface_point(c, {0.2, 2.0 - 1e-15, 0.1}), Vec3d(0.2, 2.0, 0.1));
    EXPECT_EQ(solid_surface_point(c, {1.0 - 1e-15, 1.0, 0.0}), Vec3d(1.0 - 1e-15, 1.0, 0.0));
    // A pancake (radius 1e6, length 1): the centre of its cap is on the cap, not the base.
    const SolidShape pancake = cylinder({0, -11, 0}, {0, -10, 0}, 1e6);
    EXPECT_EQ(solid_surface_point(pancake, {0, -10 - 1e-15, 0}), Vec3d(0, -10, 0));
}
