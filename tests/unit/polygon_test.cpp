#include "glint/geometry/polygon.h"

#include <gtest/gtest.h>

using namespace glint;

namespace {
double triangulated_area(const std::vector<Vec3d>& v, const std::vector<std::uint32_t>& idx) {
    double area = 0;
    for (std::size_t i = 0; i < idx.size(); i += 3)
        area += 0.5 * (v[idx[i + 1]] - v[idx[i]]).cross(v[idx[i + 2]] - v[idx[i]]).length();
    return area;
}
} // namespace

TEST(Polygon, ConcaveLShapeKeepsItsArea) {
    // L shape: 2x2 square minus the 1x1 top-right quadrant, area 3.
    std::vector<Vec3d> v = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    Triangulation t = triangulate_polygon(v);
    ASSERT_TRUE(t.problem.empty()) << t.problem;
    EXPECT_EQ(t.indices.size(), 12u); // n - 2 triangles
    EXPECT_NEAR(triangulated_area(v, t.indices), 3.0, 1e-12);
}
