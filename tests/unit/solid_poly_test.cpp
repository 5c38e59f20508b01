// Quadric, cubic and quartic solids (glint/geometry/polynomial.h, src/geometry/solid_poly.cpp)
// against closed forms and against glint's own sphere and torus: crossing distances, normals
// (the gradient), inside tests, the linear case of a quadric, bounds, and the ray substitution.
#include "glint/geometry/polynomial.h"
#include "glint/geometry/solid.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

using namespace glint;

namespace {

// A quadric from POV-Ray's <A,B,C>, <D,E,F>, <G,H,I>, J.
SolidShape quadric(std::initializer_list<double> abcdefghij) {
    const std::vector<double> q(abcdefghij);
    auto p = std::make_shared<Polynomial3>();
    p->order = 2;
    p->c = {q[0], q[3], q[4], q[6], q[1], q[5], q[7], q[2], q[8], q[9]};
    SolidShape s;
    s.kind = SolidKind::quadric;
    s.poly = p;
    return s;
}

SolidShape poly(int order, std::vector<double> c) {
    auto p = std::make_shared<Polynomial3>();
    p->order = order;
    p->c = std::move(c);
    SolidShape s;
    s.kind = SolidKind::poly;
    s.poly = p;
    return s;
}

// The POV-Ray manual's torus quartic (§3.4.5.3.5): major radius √40, minor √12.
SolidShape manual_torus_quartic() {
    return poly(4, {1, 0, 0, 0, 2, 0, 0, 2,  0, -104, 0, 0, 0, 0, 0,    0, 0,  0,
                    0, 0, 1, 0, 0, 2, 0, 56, 0, 0,    0, 0, 1, 0, -104, 0, 784});
}

} // namespace

TEST(SolidPoly, TermOrderFollowsTheManualsTable) {
    // Order 2: x², xy, xz, x, y², yz, y, z², z, 1 — each coefficient set alone is its monomial.
    const Vec3d p(2.0, 3.0, 5.0);
    const double monomial[10] = {4, 6, 10, 2, 9, 15, 3, 25, 5, 1};
    for (int i = 0; i < 10; ++i) {
        Polynomial3 f;
        f.order = 2;
        f.c.assign(10, 0.0);
        f.c[i] = 1.0;
        EXPECT_EQ(poly_value(f, p, nullptr), monomial[i]) << i;
    }
    EXPECT_EQ(poly_term_count(4), 35);
    EXPECT_EQ(poly_term_count(3), 20);
}

TEST(SolidPoly, RaySubstitutionMatchesDirectEvaluation) {
    // g(s) = f(o + s d) from the expansion, evaluated by Horner, against f at o + s d.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Polynomial3 f;
    f.order = 4;
    for (int i = 0; i < 35; ++i) f.c.push_back(u(rng));
    const Vec3d o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    double g[5];
    poly_on_line(f, o, d, g);
    for (const double s : {-1.5, -0.25, 0.0, 0.7, 1.9}) {
        const double horner = (((g[4] * s + g[3]) * s + g[2]) * s + g[1]) * s + g[0];
        const double direct = poly_value(f, o + d * s, nullptr);
        EXPECT_NEAR(horner, direct, 1e-11 * (1.0 + std::fabs(direct))) << s;
    }
}

TEST(SolidPoly, QuadricUnitSphereGivesTheSpheresDistances) {
    // x² + y² + z² − 1 against glint's sphere of radius 1: on axis exactly, and over 2000 random
    // lines from up to 5 away the same crossings, their points within 16 ε·(|o| + 1) of each
    // other (ε = 2⁻⁵², the rounding of the ray's own coordinates; measured largest 4.8).
    const SolidShape q = quadric({1, 1, 1, 0, 0, 0, 0, 0, 0, -1});
    SolidShape sphere;
    sphere.kind = SolidKind::sphere;
    sphere.r0 = 1.0;
    CrossingList c = solid_crossings(q, {0, 0, 10}, {0, 0, -1});
    ASSERT_EQ(c.count, 2);
    EXPECT_EQ(c.at[0].t, 9.0);
    EXPECT_EQ(c.at[1].t, 11.0);
    EXPECT_EQ(c.at[0].normal, Vec3d(0, 0, 1));
    EXPECT_EQ(c.at[1].normal, Vec3d(0, 0, -1));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3d o = Vec3d(u(rng), u(rng), u(rng)) * 5.0;
        const Vec3d d(u(rng), u(rng), u(rng));
        const CrossingList a = solid_crossings(q, o, d), b = solid_crossings(sphere, o, d);
        if (b.count == 2 && std::fabs(b.at[0].t - b.at[1].t) < 1e-6 * std::fabs(b.at[0].t))
            continue; // within rounding of a tangent: either may call it a miss
        ASSERT_EQ(a.count, b.count) << i;
        const double scale = std::ldexp(1.0, -52) * (o.length() + 1.0);
        for (int k = 0; k < a.count; ++k) {
            worst = std::max(worst, std::fabs(a.at[k].t - b.at[k].t) * d.length() / scale);
            EXPECT_NEAR(a.at[k].normal.dot(b.at[k].normal), 1.0, 1e-12) << i;
        }
    }
    EXPECT_LE(worst, 16.0);
    std::printf("quadric sphere vs sphere: largest difference %.2f eps(|o| + 1)\n", worst);
    EXPECT_TRUE(solid_inside(q, {0.5, 0.5, 0.5}));
    EXPECT_FALSE(solid_inside(q, {0.6, 0.6, 0.6}));
    EXPECT_TRUE(solid_is_closed(q));
}

TEST(SolidPoly, InfiniteCylinderAndTheLinearCaseOfAParaboloid) {
    // x² + y² − 1 (shapes.inc Cylinder_Z): across it at t = 9 and 11; along its axis inside,
    // no crossing at all, yet inside; unbounded, so not closed.
    const SolidShape cyl = quadric({1, 1, 0, 0, 0, 0, 0, 0, 0, -1});
    CrossingList c = solid_crossings(cyl, {-10, 0, 3}, {1, 0, 0});
    ASSERT_EQ(c.count, 2);
    EXPECT_EQ(c.at[0].t, 9.0);
    EXPECT_EQ(c.at[1].t, 11.0);
    EXPECT_EQ(solid_crossings(cyl, {0.5, 0, 0}, {0, 0, 1}).count, 0);
    EXPECT_TRUE(solid_inside(cyl, {0.5, 0, 1e9}));
    EXPECT_FALSE(solid_is_closed(cyl));
    Vec3d lo, hi;
    solid_bounds(cyl, lo, hi);
    EXPECT_LE(hi.x, -lo.x);
    EXPECT_GE(hi.z, 1e15);
    // x² + z² − y (shapes.inc Paraboloid_Y) down its axis: the t² term vanishes, one crossing
    // at the vertex, normal −y (outward: the inside is above).
    const SolidShape par = quadric({1, 0, 1, 0, 0, 0, 0, -1, 0, 0});
    c = solid_crossings(par, {0, 10, 0}, {0, -1, 0});
    ASSERT_EQ(c.count, 1);
    EXPECT_EQ(c.at[0].t, 10.0);
    EXPECT_EQ(c.at[0].normal, Vec3d(0, -1, 0));
    EXPECT_TRUE(solid_inside(par, {0, 1, 0}));
}

TEST(SolidPoly, EllipsoidBoundsAreItsExtent) {
    // (x − 1)²/4 + (y + 2)² + (z − 3)²/9 − 1 expanded: the box is [−1, 3] × [−3, −1] × [0, 6]
    // to within its 1e-9 relative padding.
    const SolidShape e = quadric({0.25, 1, 1.0 / 9, 0, 0, 0, -0.5, 4, -2.0 / 3, 0.25 + 4 + 1 - 1});
    Vec3d lo, hi;
    solid_bounds(e, lo, hi);
    const Vec3d want_lo(-1, -3, 0), want_hi(3, -1, 6);
    for (int k = 0; k < 3; ++k) {
        EXPECT_LE(lo[k], want_lo[k]);
        EXPECT_NEAR(lo[k], want_lo[k], 1e-8);
        EXPECT_GE(hi[k], want_hi[k]);
        EXPECT_NEAR(hi[k], want_hi[k], 1e-8);
    }
    EXPECT_TRUE(solid_is_closed(e));
    // Rotated 30° about z it is still inside its (transformed) box.
    SolidShape r = e;
    r.to_render = rotation(Vec3d(0, 0, 1), 30.0);
    r.to_object = r.to_render.inverse();
    solid_bounds(r, lo, hi);
    const CrossingList c = solid_crossings(r, {0, 0, 3}, {1, 0, 0});
    for (int i = 0; i < c.count; ++i) {
        const Vec3d p = Vec3d(0, 0, 3) + Vec3d(1, 0, 0) * c.at[i].t;
        EXPECT_GE(p.x, lo.x);
        EXPECT_LE(p.x, hi.x);
    }
}

TEST(SolidPoly, QuarticTorusMatchesGlintsTorus) {
    // The manual's quartic torus against glint's torus (R = √40, r = √12) over 1000 random lines
    // through its bounding box, skipping those within 1e-4 of a tangent: the same number of
    // crossings, distances within 1e-12 (measured largest 1.7e-14), normals within 1e-9.
    const SolidShape q = manual_torus_quartic();
    SolidShape t;
    t.kind = SolidKind::torus;
    t.r0 = std::sqrt(40.0);
    t.r1 = std::sqrt(12.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    int compared = 0;
    for (int i = 0; i < 1000; ++i) {
        const Vec3d o = Vec3d(u(rng), u(rng), u(rng)) * 30.0;
        const Vec3d aim = Vec3d(u(rng) * 10, u(rng) * 4, u(rng) * 10);
        const Vec3d d = aim - o;
        const CrossingList a = solid_crossings(q, o, d), b = solid_crossings(t, o, d);
        bool near_tangent = false;
        for (int k = 0; k + 1 < b.count; ++k)
            near_tangent |= (b.at[k + 1].t - b.at[k].t) * d.length() < 1e-4;
        if (near_tangent) continue;
        ASSERT_EQ(a.count, b.count) << i;
        ++compared;
        for (int k = 0; k < a.count; ++k) {
            worst = std::max(worst, std::fabs(a.at[k].t - b.at[k].t) * d.length());
            EXPECT_NEAR(a.at[k].normal.dot(b.at[k].normal), 1.0, 1e-9) << i;
        }
    }
    EXPECT_GT(compared, 950);
    EXPECT_LE(worst, 1e-12);
    std::printf("quartic torus vs torus: largest distance difference %.3g\n", worst);
    EXPECT_TRUE(solid_inside(q, {std::sqrt(40.0), 0, 0}));
    EXPECT_FALSE(solid_inside(q, {0, 0, 0}));
    EXPECT_FALSE(solid_is_closed(q));
}

TEST(SolidPoly, CubicAndTransformedQuartic) {
    // x³ − y (order 3: x³ is the first term, y the 16th): up the line x = 0.5 the crossing is
    // y = 0.125, normal ∝ (3x², −1, 0) = (0.75, −1, 0).
    std::vector<double> c(20, 0.0);
    c[0] = 1.0;
    c[15] = -1.0;
    const SolidShape cubic = poly(3, c);
    const CrossingList x = solid_crossings(cubic, {0.5, -10, 0}, {0, 1, 0});
    ASSERT_EQ(x.count, 1);
    EXPECT_DOUBLE_EQ(x.at[0].t, 10.125);
    EXPECT_NEAR(x.at[0].normal.x, 0.6, 1e-15);
    EXPECT_NEAR(x.at[0].normal.y, -0.8, 1e-15);
    // The quartic torus scaled by 2 and moved 1e4 along x: down onto the top of its tube at
    // x = 1e4 + 2√40 the ray meets y = 2√12 at t = 100 − 2√12.
    SolidShape q = manual_torus_quartic();
    q.to_render = scaling(Vec3d(2.0)) * translation(Vec3d(1e4, 0, 0));
    q.to_object = q.to_render.inverse();
    const CrossingList y = solid_crossings(q, {1e4 + 2 * std::sqrt(40.0), 100, 0}, {0, -1, 0});
    ASSERT_EQ(y.count, 2);
    EXPECT_NEAR(y.at[0].t, 100 - 2 * std::sqrt(12.0), 1e-10);
    EXPECT_NEAR(y.at[0].normal.y, 1.0, 1e-12);
}
