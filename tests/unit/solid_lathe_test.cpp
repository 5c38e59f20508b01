// The lathe (solid_lathe.cpp, glint/geometry/lathe.h): a linear lathe is a cylinder wall or a
// double cone in closed form, for steep, shallow, level and axial rays; the splines against
// their defining formulas and against points POV-Ray 3.7's trace() returned on the same lathes;
// the inside test against POV-Ray's inside().
#include "glint/geometry/lathe.h"
#include "glint/geometry/solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace glint;

namespace {

SolidShape lathe(LatheSpline spline, std::vector<std::array<double, 2>> points) {
    SolidShape s;
    s.kind = SolidKind::lathe;
    s.lathe = std::make_shared<LatheProfile>(make_lathe_profile(spline, std::move(points)));
    return s;
}

// Crossings of the line with the infinite cylinder x² + z² = r² whose y lies in [y0, y1].
std::vector<double> cylinder_hits(const Vec3d& o, const Vec3d& d, double r, double y0, double y1) {
    const long double a = (long double)d.x * d.x + (long double)d.z * d.z;
    const long double b = (long double)o.x * d.x + (long double)o.z * d.z;
    const long double c = (long double)o.x * o.x + (long double)o.z * o.z - (long double)r * r;
    std::vector<double> t;
    const long double disc = b * b - a * c;
    if (a == 0.0L || disc <= 0.0L) return t;
    for (long double s : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a}) {
        const long double y = o.y + s * d.y;
        if (y >= y0 && y <= y1) t.push_back(static_cast<double>(s));
    }
    return t;
}

} // namespace

TEST(Lathe, LinearWallIsACylinderForEveryRaySlope) {
    // <1, 0>, <1, 2>: the wall of the cylinder of radius 1, y in [0, 2], open at both ends.
    const SolidShape s = lathe(LatheSpline::linear, {{1.0, 0.0}, {1.0, 2.0}});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    // Slopes from steep to level: the shallow branch (|u_y| < 1e-5) and the polynomial one.
    for (double slope : {0.7, 0.05, 1e-4, 1e-5, 3e-6, 1e-9, 0.0}) {
        for (int i = 0; i < 100; ++i) {
            const Vec3d o(4.0 * u(rng), 1.0 + 0.9 * u(rng), -5.0);
            const Vec3d target(0.9 * u(rng), o.y + slope * 5.0 * (u(rng) > 0 ? 1 : -1),
                               0.9 * u(rng));
            const Vec3d d = target - o;
            const std::vector<double> want = cylinder_hits(o, d, 1.0, 0.0, 2.0);
            const CrossingList x = solid_crossings(s, o, d);
            ASSERT_EQ(x.count, static_cast<int>(want.size())) << "slope " << slope << " ray " << i;
            for (int k = 0; k < x.count; ++k) {
                EXPECT_NEAR(x.at[k].t, want[k], 1e-12 * (1.0 + std::fabs(want[k])))
                    << "slope " << slope << " ray " << i;
                const Vec3d p = o + d * x.at[k].t;
                // The wall's normal is radial; the first crossing enters (faces the ray).
                const Vec3d radial = Vec3d(p.x, 0.0, p.z).normalized();
                EXPECT_NEAR(std::fabs(x.at[k].normal.dot(radial)), 1.0, 1e-12);
                EXPECT_EQ(x.at[k].normal.dot(d) < 0.0, k % 2 == 0);
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 700);
}

TEST(Lathe, AxialAndOffAxisVerticalRays) {
    const SolidShape wall = lathe(LatheSpline::linear, {{1.0, 0.0}, {1.0, 2.0}});
    // Along the axis, and parallel to it inside the wall: no crossing (the wall is open).
    EXPECT_EQ(solid_crossings(wall, {0, -5, 0}, {0, 1, 0}).count, 0);
    EXPECT_EQ(solid_crossings(wall, {0.5, -5, 0}, {0, 1, 0}).count, 0);
    // The double cone <0, 0>, <1, 1>, <0, 2>: a vertical line at x = 0.25 crosses at y = 0.25
    // and y = 1.75.
    const SolidShape cone = lathe(LatheSpline::linear, {{0.0, 0.0}, {1.0, 1.0}, {0.0, 2.0}});
    const CrossingList x = solid_crossings(cone, {0.25, -5, 0}, {0, 1, 0});
    ASSERT_EQ(x.count, 2);
    EXPECT_NEAR(x.at[0].t, 5.25, 1e-14);
    EXPECT_NEAR(x.at[1].t, 6.75, 1e-14);
    // Outward: down and out at the bottom, up and out at the top (45°).
    EXPECT_NEAR(x.at[0].normal.x, std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(x.at[0].normal.y, -std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(x.at[1].normal.y, std::sqrt(0.5), 1e-14);
    EXPECT_TRUE(solid_is_closed(cone));
    EXPECT_FALSE(solid_is_closed(wall));
}

TEST(Lathe, LevelRayThroughTheDoubleCone) {
    // Level rays at height h cross the double cone where x² + z² = min(h, 2 − h)², and a ray
    // through the shared corner ring (h = 1) crosses once on each side, not twice.
    const SolidShape cone = lathe(LatheSpline::linear, {{0.0, 0.0}, {1.0, 1.0}, {0.0, 2.0}});
    for (double h : {0.1, 0.5, 0.999, 1.0, 1.001, 1.5, 1.9}) {
        const double r = std::min(h, 2.0 - h);
        const CrossingList x = solid_crossings(cone, {-3.0, h, 0.0}, {1.0, 0.0, 0.0});
        ASSERT_EQ(x.count, 2) << h;
        EXPECT_NEAR(x.at[0].t, 3.0 - r, 1e-13) << h;
        EXPECT_NEAR(x.at[1].t, 3.0 + r, 1e-13) << h;
    }
}

TEST(Lathe, SplinesPassThroughTheirPoints) {
    // Level rays at the height of an interior point meet the curve at that point's radius:
    // cubic (Catmull–Rom) and quadratic segments start at their point, Bézier ones at points 1
    // and 4 of each four.
    const std::vector<std::array<double, 2>> pts = {{0.5, -1.0}, {1.0, 0.0}, {2.0, 1.0},
                                                    {1.5, 2.0},  {1.2, 3.0}, {3.0, 4.0}};
    for (LatheSpline k : {LatheSpline::quadratic, LatheSpline::cubic}) {
        const SolidShape s = lathe(k, pts);
        for (int i = 1; i + (k == LatheSpline::cubic ? 2 : 1) < static_cast<int>(pts.size()); ++i) {
            const CrossingList x = solid_crossings(s, {-5.0, pts[i][1] + 1e-12, 0.0}, {1, 0, 0});
            ASSERT_GE(x.count, 2) << lathe_spline_name(k) << " point " << i;
            EXPECT_NEAR(x.at[0].t, 5.0 - pts[i][0], 1e-9) << lathe_spline_name(k) << " " << i;
            EXPECT_NEAR(x.at[x.count - 1].t, 5.0 + pts[i][0], 1e-9) << lathe_spline_name(k);
        }
    }
}

TEST(Lathe, BezierSegmentInClosedForm) {
    // <1, 0>, <3, 1>, <0.5, 2>, <1, 3>: y(t) = 3t, r(t) the Bernstein sum; a line slightly off
    // level (the polynomial branch) meets it where |x| = r(y / 3), solved here by bisection in
    // long double.
    const SolidShape s = lathe(LatheSpline::bezier, {{1, 0}, {3, 1}, {0.5, 2}, {1, 3}});
    auto radius = [](long double y) {
        const long double t = y / 3.0L, m = 1.0L - t;
        return m * m * m + 9.0L * t * m * m + 1.5L * t * t * m + t * t * t;
    };
    for (double y : {0.05, 0.3, 1.05, 1.8, 2.8}) {
        const Vec3d o(-6.0, y - 6e-3, 0.0), d(1.0, 1e-3, 0.0);
        auto f = [&](long double t) { return std::fabs(-6.0L + t) - radius(o.y + 1e-3L * t); };
        auto solve = [&](long double lo, long double hi) {
            const bool lo_neg = f(lo) < 0.0L;
            for (int i = 0; i < 200; ++i) {
                const long double mid = 0.5L * (lo + hi);
                ((f(mid) < 0.0L) == lo_neg ? lo : hi) = mid;
            }
            return static_cast<double>(0.5L * (lo + hi));
        };
        const CrossingList x = solid_crossings(s, o, d);
        ASSERT_EQ(x.count, 2) << y;
        EXPECT_NEAR(x.at[0].t, solve(2.0L, 6.0L), 1e-12) << y;
        EXPECT_NEAR(x.at[1].t, solve(6.0L, 10.0L), 1e-12) << y;
    }
}

TEST(Lathe, MatchesPovRayTrace) {
    // POV-Ray 3.7.0.10's trace(L, <10, y, 0>, <-1, 0, 0>) on the same lathes with sturm: the x
    // of the hit (printed with 12 decimals; its solver's tolerance is about 1e-8).
    struct Case {
        LatheSpline spline;
        std::vector<std::array<double, 2>> pts;
        double y, x;
    };
    const std::vector<std::array<double, 2>> q = {{0.5, -1}, {1, 0}, {2, 1}, {1, 3}};
    const std::vector<std::array<double, 2>> c = {{0.5, -1}, {1, 0}, {2, 1}, {1, 3}, {3, 4}};
    const std::vector<std::array<double, 2>> b = {{1, 0}, {3, 1}, {0.5, 2}, {1, 3}};
    const Case cases[] = {
        {LatheSpline::quadratic, q, 0.05, 1.038125000000},
        {LatheSpline::quadratic, q, 0.8, 1.760000000000},
        {LatheSpline::quadratic, q, 1.3, 1.964582903722},
        {LatheSpline::quadratic, q, 2.55, 1.339020102567},
        {LatheSpline::cubic, c, 0.05, 1.042205300265},
        {LatheSpline::cubic, c, 0.55, 1.747384890217},
        {LatheSpline::cubic, c, 1.55, 1.757840016019},
        {LatheSpline::cubic, c, 2.8, 0.993304810043},
        {LatheSpline::bezier, b, 0.3, 1.472500000000},
        {LatheSpline::bezier, b, 2.05, 1.189340277778},
    };
    for (const Case& k : cases) {
        const SolidShape s = lathe(k.spline, k.pts);
        const CrossingList x = solid_crossings(s, {10.0, k.y, 0.0}, {-1.0, 0.0, 0.0});
        ASSERT_GE(x.count, 1);
        EXPECT_NEAR(10.0 - x.at[0].t, k.x, 5e-8) << lathe_spline_name(k.spline) << " y " << k.y;
    }
}

TEST(Lathe, InsideAsPovRaysInside) {
    // POV-Ray 3.7's inside() on lathe { linear_spline 4, <1,0>, <2,1>, <1,2>, <0.5,3> }, an open
    // curve: inside where at least r_min = 0.5 from the axis and an odd number of crossings
    // lie farther out.
    const SolidShape k =
        lathe(LatheSpline::linear, {{1.0, 0.0}, {2.0, 1.0}, {1.0, 2.0}, {0.5, 3.0}});
    auto at = [&](double r, double y) { return solid_inside(k, {r, y, 0.0}); };
    EXPECT_TRUE(at(0.8, 2.2));
    EXPECT_FALSE(at(0.2, 2.2));
    EXPECT_FALSE(at(0.9 + 1e-9, 2.2));
    EXPECT_TRUE(at(0.55, 0.05));
    EXPECT_TRUE(at(1.9, 1.05));
    EXPECT_FALSE(at(0.45, 1.5));
    EXPECT_FALSE(at(1.0, -0.05));
    // The same test at an azimuth: only the distance from the axis counts.
    EXPECT_TRUE(solid_inside(k, {0.8 * std::cos(2.0), 2.2, 0.8 * std::sin(2.0)}));
    // r_min is the smallest r of the points, control points included: 0.5 for this Bézier
    // curve, whose own radius never drops below 0.93 (POV-Ray: inside at <0.55, 2.85>).
    const SolidShape bz = lathe(LatheSpline::bezier, {{1, 0}, {3, 1}, {0.5, 2}, {1, 3}});
    EXPECT_TRUE(solid_inside(bz, {0.55, 2.85, 0.0}));
    EXPECT_FALSE(solid_inside(bz, {0.45, 2.85, 0.0}));
}

TEST(Lathe, BoundsHoldTheCurve) {
    // The cubic bulges past its points' radii: r reaches its maximum between points.
    const SolidShape s =
        lathe(LatheSpline::cubic, {{0.5, -1}, {1, 0}, {2, 1}, {2, 2}, {1, 3}, {0.5, 4}});
    Vec3d lo, hi;
    solid_bounds(s, lo, hi);
    double r_max = 0.0, y_lo = 1e9, y_hi = -1e9;
    const LatheProfile& p = *s.lathe;
    for (const LatheSegment& g : p.segments)
        for (int i = 0; i <= 1000; ++i) {
            const double t = i / 1000.0;
            r_max = std::max(r_max, std::fabs(lathe_eval(g.r, t)));
            y_lo = std::min(y_lo, lathe_eval(g.y, t));
            y_hi = std::max(y_hi, lathe_eval(g.y, t));
        }
    EXPECT_GT(r_max, 2.0);
    EXPECT_LE(hi.x, r_max * (1 + 1e-6));
    EXPECT_GE(hi.x, r_max);
    EXPECT_LE(lo.y, y_lo);
    EXPECT_GE(hi.y, y_hi);
    EXPECT_NEAR(lo.y, 0.0, 1e-6);
    EXPECT_NEAR(hi.y, 3.0, 1e-6);
}
