// Polygons with holes (glint/geometry/polygon.h): the triangles cover the outline minus its
// holes exactly, keep the outline's winding, and never cover a hole; POV-Ray's sub-polygons
// read by the even-odd rule.
#include "glint/geometry/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

std::vector<Vec3d> concat(const std::vector<Vec3d>& outline,
                          const std::vector<std::vector<Vec3d>>& holes) {
    std::vector<Vec3d> all = outline;
    for (const auto& h : holes) all.insert(all.end(), h.begin(), h.end());
    return all;
}

// Signed area about +z of each triangle, summed; and whether any triangle covers point q.
double signed_area(const std::vector<Vec3d>& v, const std::vector<std::uint32_t>& idx) {
    double area = 0;
    for (std::size_t i = 0; i < idx.size(); i += 3)
        area += 0.5 * (v[idx[i + 1]] - v[idx[i]]).cross(v[idx[i + 2]] - v[idx[i]]).z;
    return area;
}

bool covered(const std::vector<Vec3d>& v, const std::vector<std::uint32_t>& idx, double x,
             double y) {
    for (std::size_t i = 0; i < idx.size(); i += 3) {
        const Vec3d &a = v[idx[i]], &b = v[idx[i + 1]], &c = v[idx[i + 2]];
        const auto side = [&](const Vec3d& p, const Vec3d& q) {
            return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
        };
        const double s1 = side(a, b), s2 = side(b, c), s3 = side(c, a);
        if ((s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0)) return true;
    }
    return false;
}

std::vector<Vec3d> square(double x0, double y0, double x1, double y1) {
    return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

} // namespace

TEST(PolygonHoles, TheTrianglesCoverTheOutlineMinusItsHoles) {
    // The manual's letter P (§3.4.5.2.5): area 4·6 − 3·3 − 2·1 = 13; and a square with four
    // holes (one wound the other way), area 100 − 4 − 4 − 1 − 2.25 = 88.75.
    const std::vector<Vec3d> p = {{0, 0, 0}, {0, 6, 0}, {4, 6, 0}, {4, 3, 0}, {1, 3, 0}, {1, 0, 0}};
    const std::vector<std::vector<Vec3d>> p_hole = {{{1, 4, 0}, {1, 5, 0}, {3, 5, 0}, {3, 4, 0}}};
    const Triangulation t = triangulate_polygon(p, p_hole);
    ASSERT_TRUE(t.problem.empty()) << t.problem;
    const std::vector<Vec3d> pv = concat(p, p_hole);
    EXPECT_NEAR(std::fabs(signed_area(pv, t.indices)), 13.0, 1e-12);
    EXPECT_FALSE(covered(pv, t.indices, 2.0, 4.5)); // in the hole
    EXPECT_TRUE(covered(pv, t.indices, 2.0, 5.5));

    const std::vector<Vec3d> outline = square(0, 0, 10, 10);
    std::vector<std::vector<Vec3d>> holes = {square(1, 1, 3, 3), square(6, 1, 8, 3),
                                             square(4, 6, 5, 7), square(7, 6, 8.5, 7.5)};
    std::reverse(holes[1].begin(), holes[1].end());
    const Triangulation u = triangulate_polygon(outline, holes);
    ASSERT_TRUE(u.problem.empty()) << u.problem;
    const std::vector<Vec3d> uv = concat(outline, holes);
    // Counter-clockwise like the outline: every triangle's area positive.
    EXPECT_NEAR(signed_area(uv, u.indices), 88.75, 1e-12);
    for (std::size_t i = 0; i < u.indices.size(); i += 3)
        EXPECT_GT((uv[u.indices[i + 1]] - uv[u.indices[i]])
                      .cross(uv[u.indices[i + 2]] - uv[u.indices[i]])
                      .z,
                  0.0);
    for (const auto& [x, y] : {std::pair{2.1, 1.9}, {7.2, 2.3}, {4.4, 6.6}, {7.7, 7.1}})
        EXPECT_FALSE(covered(uv, u.indices, x, y)) << x << "," << y;
    for (const auto& [x, y] : {std::pair{0.31, 0.57}, {5.13, 4.77}, {9.41, 9.63}, {4.52, 2.13}})
        EXPECT_TRUE(covered(uv, u.indices, x, y)) << x << "," << y;
}

TEST(PolygonHoles, HolesThatDoNotFitAreNamed) {
    const std::vector<Vec3d> outline = square(0, 0, 4, 4);
    const auto problem = [&](const std::vector<std::vector<Vec3d>>& holes) {
        return triangulate_polygon(outline, holes).problem;
    };
    EXPECT_EQ(problem({square(3, 1, 5, 2)}),
              "hole 0 is not strictly inside the outline (vertex 1 is not)");
    EXPECT_EQ(problem({square(1, 1, 2, 2), square(1.5, 1.5, 3, 3)}),
              "hole 1 touches, crosses or nests with hole 0 (expected holes apart from each "
              "other)");
    EXPECT_EQ(problem({square(1, 1, 3, 3), square(1.5, 1.5, 2, 2)}),
              "hole 1 touches, crosses or nests with hole 0 (expected holes apart from each "
              "other)");
    EXPECT_EQ(problem({{{1, 1, 0.5}, {2, 1, 0.5}, {2, 2, 0.5}, {1, 2, 0.5}}}),
              "hole 0 is not in the outline's plane (vertex 0 is 0.5 from it)");
    EXPECT_EQ(problem({{{1, 1, 0}, {2, 2, 0}, {2, 1, 0}, {1, 2, 0}}}),
              "hole 0 is self-intersecting (edge 0 crosses edge 2)");
}

TEST(PolygonHoles, SubPolygonsReadByTheEvenOddRule) {
    // A square with a hole holding an island with a hole, and a separate square: depths 0, 1,
    // 2, 3 and 0, so three outlines: the square (one hole), the island (one hole), the other.
    std::string problem;
    const auto regions =
        even_odd_regions({square(0, 0, 10, 10), square(1, 1, 9, 9), square(2, 2, 8, 8),
                          square(3, 3, 7, 7), square(20, 0, 21, 1)},
                         problem);
    ASSERT_TRUE(problem.empty()) << problem;
    ASSERT_EQ(regions.size(), 3u);
    EXPECT_EQ(regions[0].outline, square(0, 0, 10, 10));
    ASSERT_EQ(regions[0].holes.size(), 1u);
    EXPECT_EQ(regions[0].holes[0], square(1, 1, 9, 9));
    EXPECT_EQ(regions[1].outline, square(2, 2, 8, 8));
    ASSERT_EQ(regions[1].holes.size(), 1u);
    EXPECT_EQ(regions[1].holes[0], square(3, 3, 7, 7));
    EXPECT_EQ(regions[2].outline, square(20, 0, 21, 1));
    EXPECT_TRUE(regions[2].holes.empty());
    (void)even_odd_regions({square(0, 0, 2, 2), square(1, 1, 3, 3)}, problem);
    EXPECT_EQ(problem, "has sub-polygons 0 and 1 that cross (glint needs them apart, or one "
                       "inside the other without touching)");
    problem.clear();
    (void)even_odd_regions({square(0, 0, 2, 2), square(0, 0.5, 1, 1.5)}, problem);
    EXPECT_EQ(problem, "has sub-polygons 0 and 1 that touch, one inside the other (glint needs "
                       "them apart, or one inside the other without touching)");
}

TEST(PolygonHoles, TheManualsTriangleWithThreeHolesAndThreeIslands) {
    // §3.4.5.2.5's "very complex example": three small triangles outside the large one, each
    // touching its edge x + y = 1 at a vertex, and three inside it (holes). Expected area:
    // 1/2 - 3 * 0.005 for the outline with its holes, 3 * 0.005 for the islands.
    const auto tri = [](double x, double y) {
        return std::vector<Vec3d>{{x, y, 0}, {x + 0.1, y, 0}, {x, y + 0.1, 0}};
    };
    std::string problem;
    const auto regions = even_odd_regions({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                           tri(.3, .7),
                                           tri(.5, .5),
                                           tri(.7, .3),
                                           tri(.5, .2),
                                           tri(.2, .5),
                                           tri(.1, .1)},
                                          problem);
    ASSERT_TRUE(problem.empty()) << problem;
    ASSERT_EQ(regions.size(), 4u);
    EXPECT_EQ(regions[0].holes.size(), 3u);
    double area = 0.0;
    for (const PolygonRegion& r : regions) {
        const Triangulation t = triangulate_polygon(r.outline, r.holes);
        ASSERT_TRUE(t.problem.empty()) << t.problem;
        area += std::fabs(signed_area(concat(r.outline, r.holes), t.indices));
    }
    EXPECT_NEAR(area, 0.5, 1e-12);
}
