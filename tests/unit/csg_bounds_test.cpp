// Bounds of CSG objects made of half-spaces (glint/geometry/convex_bounds.h, CsgTree::bounds):
// the box of an intersection of planes is its polyhedron's, in closed form. Issue 15: the
// polyhedra of shapes2.inc had the box of all space, so every ray of incdemo/shapes2.pov ran
// their full classification (22 times POV-Ray's trace time); these boxes are that cause.
#include "glint/geometry/convex_bounds.h"
#include "glint/geometry/csg.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

constexpr double k_inf = INFINITY;

// The half-space n·p ≤ offset (n unit), in object space.
SolidShape plane(const Vec3d& n, double offset, const Mat4d& to_render = Mat4d()) {
    SolidShape s;
    s.kind = SolidKind::plane;
    s.a = n;
    s.r0 = offset;
    s.to_render = to_render;
    s.to_object = to_render.inverse();
    return s;
}

SolidShape box(const Vec3d& lo, const Vec3d& hi) {
    SolidShape s;
    s.kind = SolidKind::box;
    s.a = lo;
    s.b = hi;
    return s;
}

void expect_box(const CsgTree& t, const Vec3d& lo, const Vec3d& hi, double tol = 1e-11) {
    Vec3d a, b;
    t.bounds(a, b);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a[i], lo[i], tol) << "lower " << i;
        EXPECT_NEAR(b[i], hi[i], tol) << "upper " << i;
        // Never inside the solid's own box: the padding only widens it.
        EXPECT_LE(a[i], lo[i] + 1e-15 * (1 + std::fabs(lo[i]))) << "lower " << i;
        EXPECT_GE(b[i], hi[i] - 1e-15 * (1 + std::fabs(hi[i]))) << "upper " << i;
    }
}

// The regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): the face
// opposite v holds the other three, which satisfy −v·p = 1, so the solid is −v·p ≤ 1 for all
// four (normals −v/√3, offsets 1/√3).
const Vec3d k_tetra[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};

CsgTree tetrahedron(const Mat4d& to_render) {
    CsgTree t;
    std::vector<std::uint32_t> faces;
    for (const Vec3d& v : k_tetra)
        faces.push_back(t.add_leaf(plane(-v / std::sqrt(3.0), 1 / std::sqrt(3.0), to_render), 1));
    t.add_node(CsgOp::intersection, faces);
    t.finish();
    return t;
}

TEST(CsgBounds, IntersectionOfPlanesIsBoundedByItsPolyhedron) {
    expect_box(tetrahedron(Mat4d()), Vec3d(-1), Vec3d(1));
}

TEST(CsgBounds, TransformedPlanesBoundTheTransformedPolyhedron) {
    // Scale, rotate about (1, 2, 3) by 37°, move: the box of the four transformed vertices.
    const Mat4d m =
        scaling(Vec3d(2, 0.5, 1.5)) * rotation(Vec3d(1, 2, 3), 37.0) * translation(Vec3d(3, -1, 2));
    Vec3d lo(k_inf), hi(-k_inf);
    for (const Vec3d& v : k_tetra) {
        const Vec3d p = transform_point(m, v);
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], p[i]);
            hi[i] = std::max(hi[i], p[i]);
        }
    }
    expect_box(tetrahedron(m), lo, hi);
}

TEST(CsgBounds, OctahedronWithFourFacesAtEachVertex) {
    // |x| + |y| + |z| ≤ 1: eight planes, four through each vertex (no vertex is simple).
    CsgTree t;
    std::vector<std::uint32_t> faces;
    for (int k = 0; k < 8; ++k) {
        const Vec3d n(k & 1 ? -1 : 1, k & 2 ? -1 : 1, k & 4 ? -1 : 1);
        faces.push_back(t.add_leaf(plane(n / std::sqrt(3.0), 1 / std::sqrt(3.0)), 1));
    }
    t.add_node(CsgOp::intersection, faces);
    t.finish();
    expect_box(t, Vec3d(-1), Vec3d(1));
}

TEST(CsgBounds, Shapes2HexagonFromRotatedPlanes) {
    // shapes2.inc's Hexagon: plane {z, 1} rotated about x by 0°, 60°, …, 300° (opposite faces
    // parallel only to rounding) and plane {±x, 1}. Inradius 1 in the yz-plane: its corners lie
    // at 2/√3 on the y axis and at z = ±1.
    CsgTree t;
    std::vector<std::uint32_t> faces;
    for (int k = 0; k < 6; ++k)
        faces.push_back(t.add_leaf(plane({0, 0, 1}, 1, rotation({1, 0, 0}, 60.0 * k)), 1));
    faces.push_back(t.add_leaf(plane({1, 0, 0}, 1), 1));
    faces.push_back(t.add_leaf(plane({-1, 0, 0}, 1), 1));
    t.add_node(CsgOp::intersection, faces);
    t.finish();
    const double r = 2 / std::sqrt(3.0);
    expect_box(t, Vec3d(-1, -r, -1), Vec3d(1, r, 1));
}

TEST(CsgBounds, DifferenceAndInverseCutABoxByAPlane) {
    // box [-1, 1]^3 minus the half-space y ≤ 0 keeps y ∈ [0, 1]; so does the intersection
    // with the inverse of that plane (a one-child csg, as the scene readers write it).
    CsgTree d;
    const auto b = d.add_leaf(box(Vec3d(-1), Vec3d(1)), 1);
    const auto p = d.add_leaf(plane({0, 1, 0}, 0), 1);
    d.add_node(CsgOp::difference, {b, p});
    d.finish();
    expect_box(d, Vec3d(-1, 0, -1), Vec3d(1));

    CsgTree i;
    const auto b2 = i.add_leaf(box(Vec3d(-1), Vec3d(1)), 1);
    const auto p2 = i.add_leaf(plane({0, 1, 0}, 0), 1);
    const auto inv = i.add_node(CsgOp::group, {p2});
    i.set_inverse(inv, true);
    i.add_node(CsgOp::intersection, {b2, inv});
    i.finish();
    expect_box(i, Vec3d(-1, 0, -1), Vec3d(1));
}

TEST(CsgBounds, ClippedByAPlaneCutsTheUnion) {
    // A union of two boxes clipped by x ≤ 0.5 (the clip adds no surface, csg.h).
    CsgTree t;
    const auto a = t.add_leaf(box(Vec3d(-1), Vec3d(0)), 1);
    const auto b = t.add_leaf(box(Vec3d(0), Vec3d(1)), 1);
    const auto clip = t.add_leaf(plane({1, 0, 0}, 0.5), 1);
    const auto u = t.add_node(CsgOp::group, {a, b});
    t.set_clip(u, clip);
    t.finish();
    expect_box(t, Vec3d(-1), Vec3d(0.5, 1, 1));
}

TEST(CsgBounds, NestedIntersectionsShareTheirPlanes) {
    // Two halves of the cube's planes, each unbounded alone, bound the cube together.
    CsgTree t;
    std::vector<std::uint32_t> first, second;
    for (int i = 0; i < 3; ++i) {
        Vec3d e(0.0);
        e[i] = 1.0;
        first.push_back(t.add_leaf(plane(e, 1), 1));
        second.push_back(t.add_leaf(plane(-e, 1), 1));
    }
    const auto f = t.add_node(CsgOp::intersection, first);
    const auto s = t.add_node(CsgOp::intersection, second);
    t.add_node(CsgOp::intersection, {f, s});
    t.finish();
    expect_box(t, Vec3d(-1), Vec3d(1));
}

TEST(CsgBounds, UnboundedPolyhedraKeepTheirBox) {
    // The corner x, y, z ≤ 0 reaches -∞ on every axis; a box child then bounds it.
    CsgTree corner;
    std::vector<std::uint32_t> faces;
    for (int i = 0; i < 3; ++i) {
        Vec3d e(0.0);
        e[i] = 1.0;
        faces.push_back(corner.add_leaf(plane(e, 0), 1));
    }
    corner.add_node(CsgOp::intersection, faces);
    corner.finish();
    Vec3d lo, hi;
    corner.bounds(lo, hi);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isinf(lo[i]) && std::isinf(hi[i])) << i;

    // A slab |x| ≤ 0.25 rotated by 30° about z: unbounded along its planes, so its box stays
    // the whole of space.
    CsgTree slab;
    const Mat4d r = rotation({0, 0, 1}, 30.0);
    const auto a = slab.add_leaf(plane({1, 0, 0}, 0.25, r), 1);
    const auto b = slab.add_leaf(plane({-1, 0, 0}, 0.25, r), 1);
    slab.add_node(CsgOp::intersection, {a, b});
    slab.finish();
    slab.bounds(lo, hi);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isinf(lo[i]) && std::isinf(hi[i])) << i;

    // The same slab inside the box [-1, 1]^3: |x·cos30° + y·sin30°| ≤ 0.25 reaches furthest in
    // x where it meets y = ∓1, at x = ±(0.25 + sin30°)/cos30° ≈ 0.866; in y it would reach
    // (0.25 + cos30°)/sin30° ≈ 2.23 at x = ∓1, so the box keeps y and z.
    CsgTree cut;
    const auto c = cut.add_leaf(box(Vec3d(-1), Vec3d(1)), 1);
    const auto a2 = cut.add_leaf(plane({1, 0, 0}, 0.25, r), 1);
    const auto b2 = cut.add_leaf(plane({-1, 0, 0}, 0.25, r), 1);
    cut.add_node(CsgOp::intersection, {c, a2, b2});
    cut.finish();
    const double xmax = (0.25 + std::sin(M_PI / 6)) / std::cos(M_PI / 6);
    expect_box(cut, Vec3d(-xmax, -1, -1), Vec3d(xmax, 1, 1));
}

TEST(CsgBounds, InverseLeafIsUnbounded) {
    CsgTree t;
    const auto s = t.add_leaf(box(Vec3d(-1), Vec3d(1)), 1);
    t.set_inverse(s, true);
    t.finish();
    Vec3d lo, hi;
    t.bounds(lo, hi);
    EXPECT_TRUE(std::isinf(lo.x) && std::isinf(hi.y));
}

TEST(ConvexBounds, EmptyUnboundedAndOversizedSetsLeaveTheBox) {
    Vec3d lo(-2), hi(2);
    // x ≤ -1 and x ≥ 1: empty; the caller's box stays (nothing to show either way).
    EXPECT_FALSE(tighten_box_by_half_spaces({{{1, 0, 0}, -1}, {{-1, 0, 0}, -1}}, lo, hi));
    EXPECT_EQ(lo, Vec3d(-2));
    EXPECT_EQ(hi, Vec3d(2));
    // Within a finite box a half-space is enough: x ≤ 1 cuts [-2, 2] to [-2, 1] (n not unit).
    EXPECT_TRUE(tighten_box_by_half_spaces({{{3, 0, 0}, 3}}, lo, hi));
    EXPECT_NEAR(hi.x, 1.0, 1e-12); // the vertices are padded by their rounding bound, 64 eps
    EXPECT_GE(hi.x, 1.0);
    EXPECT_EQ(hi.y, 2.0);
    // Past k_max_bounding_half_spaces nothing is enumerated.
    std::vector<HalfSpace> many(k_max_bounding_half_spaces + 1, HalfSpace{{0, 1, 0}, 0.5});
    Vec3d lo2(-2), hi2(2);
    EXPECT_FALSE(tighten_box_by_half_spaces(many, lo2, hi2));
    EXPECT_EQ(hi2.y, 2.0);
}

} // namespace
} // namespace glint
