// Cubic segments and the conic sweep of the glyph solid (solid_glyph.cpp), the curves of a prism's
// cubic and Bézier splines: a straight cubic (control points at the thirds) is the straight
// segment, and a bulge is crossed where its Bernstein form says, with the winding and the normals
// that follow.
#include "glint/geometry/glyph.h"
#include "glint/geometry/solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace glint;

namespace {

GlyphSegment cubic(double x0, double y0, double x1, double y1, double x2, double y2, double x3,
                   double y3) {
    GlyphSegment s{x0, y0, x1, y1, x2, y2};
    s.x3 = x3;
    s.y3 = y3;
    s.cubic = true;
    return s;
}

GlyphSegment line(double x0, double y0, double x1, double y1) {
    return GlyphSegment{x0, y0, 0.5 * (x0 + x1), 0.5 * (y0 + y1), x1, y1};
}

SolidShape extruded(std::vector<GlyphSegment> segments) {
    auto g = std::make_shared<GlyphOutline>();
    g->segments = std::move(segments);
    g->even_odd = true;
    g->lo[0] = g->lo[1] = -2.0;
    g->hi[0] = g->hi[1] = 2.0;
    SolidShape s;
    s.kind = SolidKind::glyph;
    s.glyph = g;
    return s;
}

} // namespace

TEST(GlyphCubic, StraightCubicsAreTheUnitSquare) {
    auto third = [](double x0, double y0, double x1, double y1) {
        return cubic(x0, y0, x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x1 - (x1 - x0) / 3,
                     y1 - (y1 - y0) / 3, x1, y1);
    };
    const SolidShape sq =
        extruded({third(0, 0, 1, 0), third(1, 0, 1, 1), third(1, 1, 0, 1), third(0, 1, 0, 0)});
    for (double y : {0.1, 0.5, 0.999}) {
        const CrossingList x = solid_crossings(sq, {-1.0, y, 0.5}, {1.0, 0.0, 0.0});
        ASSERT_EQ(x.count, 2) << y;
        EXPECT_DOUBLE_EQ(x.at[0].t, 1.0);
        EXPECT_DOUBLE_EQ(x.at[1].t, 2.0);
        EXPECT_EQ(x.at[0].normal, Vec3d(-1, 0, 0));
        EXPECT_EQ(x.at[1].normal, Vec3d(1, 0, 0));
    }
    EXPECT_TRUE(solid_inside(sq, {0.5, 0.5, 0.5}));
    EXPECT_FALSE(solid_inside(sq, {1.5, 0.5, 0.5}));
}

TEST(GlyphCubic, BulgeCrossedAtItsBernsteinPoint) {
    // (0, 0) → (1, 0) with control points (0, 1), (1, 1): x(s) = 3s² − 2s³, y(s) = 3s(1 − s);
    // closed by the straight segment back. The vertical line x = 0.5 meets the curve at s = 1/2,
    // y = 0.75, with the tangent (1.5, 0): normal ±y.
    const SolidShape b = extruded({cubic(0, 0, 0, 1, 1, 1, 1, 0), line(1, 0, 0, 0)});
    const CrossingList x = solid_crossings(b, {0.5, -1.0, 0.5}, {0.0, 1.0, 0.0});
    ASSERT_EQ(x.count, 2);
    EXPECT_NEAR(x.at[0].t, 1.0, 1e-15);
    EXPECT_NEAR(x.at[1].t, 1.75, 1e-15);
    EXPECT_NEAR(x.at[1].normal.y, 1.0, 1e-15);
    // At x = 0.2: s solves 3s² − 2s³ = 0.2 (bisection here), y = 3s(1 − s).
    double lo = 0.0, hi = 0.5;
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (lo + hi);
        (3 * m * m - 2 * m * m * m < 0.2 ? lo : hi) = m;
    }
    const double s = 0.5 * (lo + hi);
    const CrossingList y = solid_crossings(b, {0.2, -1.0, 0.5}, {0.0, 1.0, 0.0});
    ASSERT_EQ(y.count, 2);
    EXPECT_NEAR(y.at[1].t, 1.0 + 3 * s * (1 - s), 1e-14);
    EXPECT_TRUE(solid_inside(b, {0.5, 0.7, 0.5}));
    EXPECT_FALSE(solid_inside(b, {0.5, 0.8, 0.5}));
    // A level line through the bulge's top tangent point y = 0.75 touches it: the curve stays
    // below, so a line just above it misses and one just below crosses twice.
    EXPECT_EQ(solid_crossings(b, {-1.0, 0.75 + 1e-9, 0.5}, {1, 0, 0}).count, 0);
    EXPECT_EQ(solid_crossings(b, {-1.0, 0.75 - 1e-9, 0.5}, {1, 0, 0}).count, 2);
}

TEST(GlyphConic, SquareConeInClosedForm) {
    // The conic sweep of the square [−1, 1]² over z in [0.25, 1] (a prism's conic_sweep in
    // glyph space): at height z the square is [−z, z]², as POV-Ray's trace() measured.
    SolidShape s =
        extruded({line(-1, -1, 1, -1), line(1, -1, 1, 1), line(1, 1, -1, 1), line(-1, 1, -1, -1)});
    auto g = std::make_shared<GlyphOutline>(*s.glyph);
    g->conic = true;
    g->z0 = 0.25;
    g->z1 = 1.0;
    s.glyph = g;
    // Across at z = 0.5: the walls x = ±z, normals (±1, 0, −1)/√2.
    const CrossingList x = solid_crossings(s, {10.0, 0.1, 0.5}, {-1.0, 0.0, 0.0});
    ASSERT_EQ(x.count, 2);
    EXPECT_NEAR(x.at[0].t, 9.5, 1e-14);
    EXPECT_NEAR(x.at[1].t, 10.5, 1e-14);
    EXPECT_NEAR(x.at[0].normal.x, std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(x.at[0].normal.z, -std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(x.at[1].normal.x, -std::sqrt(0.5), 1e-14);
    // Up through (0.1, 0.1): in at the small cap z = 0.25, out at z = 1.
    const CrossingList up = solid_crossings(s, {0.1, 0.1, -1.0}, {0.0, 0.0, 1.0});
    ASSERT_EQ(up.count, 2);
    EXPECT_NEAR(up.at[0].t, 1.25, 1e-14);
    EXPECT_EQ(up.at[0].normal, Vec3d(0, 0, -1));
    EXPECT_NEAR(up.at[1].t, 2.0, 1e-14);
    // Up through (0.3, 0): outside the small cap (half size 0.25), in through the wall at z = 0.3.
    const CrossingList wall = solid_crossings(s, {0.3, 0.0, -1.0}, {0.0, 0.0, 1.0});
    ASSERT_EQ(wall.count, 2);
    EXPECT_NEAR(wall.at[0].t, 1.3, 1e-14);
    EXPECT_NEAR(wall.at[1].t, 2.0, 1e-14);
    EXPECT_TRUE(solid_inside(s, {0.2, 0.0, 0.3}));
    EXPECT_FALSE(solid_inside(s, {0.4, 0.0, 0.3}));
    EXPECT_FALSE(solid_inside(s, {0.1, 0.0, 0.2}));
    // With the apex on a cap (z0 = 0) a line up the axis enters at the apex only by the walls:
    // a line at 0.3 off it enters at z = 0.3 as before and the apex adds nothing.
    g->z0 = 0.0;
    const CrossingList apex = solid_crossings(s, {0.3, 0.0, -1.0}, {0.0, 0.0, 1.0});
    ASSERT_EQ(apex.count, 2);
    EXPECT_NEAR(apex.at[0].t, 1.3, 1e-14);
}
