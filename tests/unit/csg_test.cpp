// CSG by ray classification (include/glint/geometry/csg.h) on solids whose crossings are known in
// closed form: every distance and normal below is computed by hand from the geometry.
#include "glint/geometry/csg.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

SolidShape sphere(const Vec3d& c, double r) {
    SolidShape s;
    s.kind = SolidKind::sphere;
    s.a = c;
    s.r0 = r;
    return s;
}

SolidShape box(const Vec3d& lo, const Vec3d& hi) {
    SolidShape s;
    s.kind = SolidKind::box;
    s.a = lo;
    s.b = hi;
    return s;
}

// The half-space n·p ≤ offset.
SolidShape plane(const Vec3d& n, double offset) {
    SolidShape s;
    s.kind = SolidKind::plane;
    s.a = n;
    s.r0 = offset;
    return s;
}

void expect_vec(const Vec3d& a, const Vec3d& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Two spheres of radius 1 at x = -1/2 (leaf 0, material 1) and x = +1/2 (leaf 1, material 2).
CsgTree two_spheres(CsgOp op) {
    CsgTree t;
    const auto a = t.add_leaf(sphere({-0.5, 0, 0}, 1), 1);
    const auto b = t.add_leaf(sphere({0.5, 0, 0}, 1), 2);
    t.add_node(op, {a, b});
    t.finish();
    return t;
}

// Every boundary along the ray, by repeated queries from the last one.
std::vector<double> boundaries(const CsgTree& t, const Vec3d& o, const Vec3d& d) {
    std::vector<double> out;
    double tnear = 0.0;
    while (auto h = t.intersect(o, d, tnear, INFINITY)) {
        out.push_back(h->t);
        tnear = h->t;
        if (out.size() > 16) break;
    }
    return out;
}

TEST(Csg, LensIsTheIntersectionOfTwoSpheres) {
    const CsgTree lens = two_spheres(CsgOp::intersection);
    // At x = 0.2 the ray is 0.7 from A's centre and 0.3 from B's: it is inside B over
    // |z| < sqrt(0.91) and inside A over |z| < sqrt(0.51), so the lens is A's chord.
    const Vec3d o(0.2, 0, -5), d(0, 0, 1);
    const double h = std::sqrt(0.51);
    auto in = lens.intersect(o, d, 0.0, INFINITY);
    ASSERT_TRUE(in);
    EXPECT_NEAR(in->t, 5.0 - h, 1e-12);
    EXPECT_EQ(in->leaf, 0u);
    EXPECT_EQ(in->material, 1u);
    expect_vec(in->normal, Vec3d(0.7, 0, -h));
    // Leaving from that point (the ray starts on leaf 0): the far side of A's chord.
    const Vec3d p = o + d * in->t;
    auto out = lens.intersect(p, d, 0.0, INFINITY, 0, 1e-9);
    ASSERT_TRUE(out);
    EXPECT_NEAR(out->t, 2.0 * h, 1e-12);
    EXPECT_EQ(out->leaf, 0u);
    expect_vec(out->normal, Vec3d(0.7, 0, h));
    // At x = 0.8 the ray misses A, so it misses the lens although it crosses B.
    EXPECT_FALSE(lens.intersect(Vec3d(0.8, 0, -5), d, 0.0, INFINITY));
    EXPECT_TRUE(lens.inside(Vec3d(0, 0, 0)));
    EXPECT_FALSE(lens.inside(Vec3d(1.2, 0, 0)));
    // Bounds: the intersection of the spheres' boxes.
    Vec3d lo, hi;
    lens.bounds(lo, hi);
    EXPECT_NEAR(lo.x, -0.5, 1e-9);
    EXPECT_NEAR(hi.x, 0.5, 1e-9);
    EXPECT_NEAR(hi.y, 1.0, 1e-9);
}

TEST(Csg, SphereMinusBoxShowsTheBoxFaceTurnedOutwards) {
    CsgTree t;
    const auto s = t.add_leaf(sphere({0, 0, 0}, 1), 1);
    const auto b = t.add_leaf(box({0, -2, -2}, {2, 2, 2}), 2); // removes x > 0
    t.add_node(CsgOp::difference, {s, b});
    t.finish();
    // Through the removed half: nothing.
    EXPECT_FALSE(t.intersect(Vec3d(0.5, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY));
    // Through the kept half: the sphere at z = -sqrt(1 - 0.25).
    auto a = t.intersect(Vec3d(-0.5, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->t, 5.0 - std::sqrt(0.75), 1e-12);
    EXPECT_EQ(a->leaf, 0u);
    // Along -x from x = 5: the box is entered at x = 2 and the sphere at x = 1, both inside the
    // removed part; the box's face x = 0 is the cut, with the solid's outward normal +x (the
    // box's own normal there is -x) and the box's material.
    auto c = t.intersect(Vec3d(5, 0, 0), Vec3d(-1, 0, 0), 0.0, INFINITY);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->t, 5.0, 1e-12);
    EXPECT_EQ(c->leaf, 1u);
    EXPECT_EQ(c->material, 2u);
    expect_vec(c->normal, Vec3d(1, 0, 0));
    // Bounds: the first child's box.
    Vec3d lo, hi;
    t.bounds(lo, hi);
    EXPECT_NEAR(hi.x, 1.0, 1e-9);
}

TEST(Csg, InverseIsTheComplementWithNormalsTurned) {
    CsgTree t;
    const auto s = t.add_leaf(sphere({0, 0, 0}, 1), 1);
    const auto g = t.add_node(CsgOp::group, {s});
    t.set_inverse(g, true);
    t.finish();
    EXPECT_FALSE(t.inside(Vec3d(0, 0, 0)));
    EXPECT_TRUE(t.inside(Vec3d(2, 0, 0)));
    // From the centre the ray enters the inverse at the sphere: its outward normal is inwards.
    auto h = t.intersect(Vec3d(0, 0, 0), Vec3d(1, 0, 0), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 1.0, 1e-12);
    expect_vec(h->normal, Vec3d(-1, 0, 0));
    Vec3d lo, hi;
    t.bounds(lo, hi);
    EXPECT_TRUE(std::isinf(lo.x) && std::isinf(hi.z));
}

TEST(Csg, UnionKeepsInnerSurfacesAndMergeRemovesThem) {
    const Vec3d o(-5, 0, 0), d(1, 0, 0);
    // POV-Ray's union is a group: A's entry, B's entry, A's exit, B's exit.
    const std::vector<double> group = boundaries(two_spheres(CsgOp::group), o, d);
    ASSERT_EQ(group.size(), 4u);
    EXPECT_NEAR(group[0], 3.5, 1e-12);
    EXPECT_NEAR(group[1], 4.5, 1e-12);
    EXPECT_NEAR(group[2], 5.5, 1e-12);
    EXPECT_NEAR(group[3], 6.5, 1e-12);
    // merge: only the outer surface.
    const std::vector<double> merged = boundaries(two_spheres(CsgOp::merge), o, d);
    ASSERT_EQ(merged.size(), 2u);
    EXPECT_NEAR(merged[0], 3.5, 1e-12);
    EXPECT_NEAR(merged[1], 6.5, 1e-12);
    // Inside a union the inner surfaces show too: (A ∪ B) ∩ C with C = the slab |x| ≤ 1 keeps
    // B's entry at x = -0.5 and A's exit at x = 0.5 (POV-Ray keeps every union surface point
    // inside the other children).
    CsgTree t;
    const auto a = t.add_leaf(sphere({-0.5, 0, 0}, 1), 1);
    const auto b = t.add_leaf(sphere({0.5, 0, 0}, 1), 2);
    const auto u = t.add_node(CsgOp::group, {a, b});
    const auto c = t.add_leaf(box({-1, -2, -2}, {1, 2, 2}), 3);
    t.add_node(CsgOp::intersection, {u, c});
    t.finish();
    const std::vector<double> cut = boundaries(t, o, d);
    ASSERT_EQ(cut.size(), 4u);
    EXPECT_NEAR(cut[0], 4.0, 1e-12); // the box face x = -1
    EXPECT_NEAR(cut[1], 4.5, 1e-12);
    EXPECT_NEAR(cut[2], 5.5, 1e-12);
    EXPECT_NEAR(cut[3], 6.0, 1e-12);
}

TEST(Csg, NestsDeeply) {
    // ((S_100 ∩ S_99) ∩ …) ∩ S_0 with radii 1 + k/100: the innermost sphere, 100 levels down.
    CsgTree t;
    std::uint32_t node = t.add_leaf(sphere({0, 0, 0}, 2.0), 0);
    for (int k = 99; k >= 0; --k) {
        const auto s = t.add_leaf(sphere({0, 0, 0}, 1.0 + k / 100.0), static_cast<unsigned>(k));
        node = t.add_node(CsgOp::intersection, {node, s});
    }
    t.finish();
    auto h = t.intersect(Vec3d(0, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.0, 1e-12);
    EXPECT_EQ(h->material, 0u);
    expect_vec(h->normal, Vec3d(0, 0, -1));
}

TEST(Csg, ClippedByKeepsThePartInsideAndAddsNoSurface) {
    // A sphere clipped by the half-space y ≤ 0: a bowl, open at the top.
    CsgTree t;
    const auto s = t.add_leaf(sphere({0, 0, 0}, 1), 1);
    const auto g = t.add_node(CsgOp::group, {s});
    const auto p = t.add_leaf(plane({0, 1, 0}, 0.0), 2);
    t.set_clip(g, p);
    // add_node made g before p: the root must be the last node, so wrap it.
    t.add_node(CsgOp::group, {g});
    t.finish();
    // Straight down through the opening: the clip adds no lid, so the ray meets the inside of
    // the bowl at y = -1, leaving the solid (normal along the ray).
    auto h = t.intersect(Vec3d(0, 5, 0), Vec3d(0, -1, 0), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 6.0, 1e-12);
    EXPECT_EQ(h->leaf, 0u);
    expect_vec(h->normal, Vec3d(0, -1, 0));
    // Above the cut nothing is left; below it the sphere is whole.
    EXPECT_FALSE(t.intersect(Vec3d(0, 0.5, -5), Vec3d(0, 0, 1), 0.0, INFINITY));
    auto low = t.intersect(Vec3d(0, -0.5, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(low);
    EXPECT_NEAR(low->t, 5.0 - std::sqrt(0.75), 1e-12);
    EXPECT_TRUE(t.inside(Vec3d(0, -0.5, 0)));
    EXPECT_FALSE(t.inside(Vec3d(0, 0.5, 0)));
    // The intersection with the same half-space has the lid.
    CsgTree lid;
    const auto s2 = lid.add_leaf(sphere({0, 0, 0}, 1), 1);
    const auto p2 = lid.add_leaf(plane({0, 1, 0}, 0.0), 2);
    lid.add_node(CsgOp::intersection, {s2, p2});
    lid.finish();
    auto top = lid.intersect(Vec3d(0, 5, 0), Vec3d(0, -1, 0), 0.0, INFINITY);
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->t, 5.0, 1e-12);
    EXPECT_EQ(top->material, 2u);
    expect_vec(top->normal, Vec3d(0, 1, 0));
}

TEST(Csg, BoundedByGatesRaysButDoesNotCutTheSurface) {
    // A sphere of radius 2 bounded by a sphere of radius 1 at the same centre (POV-Ray's
    // bounded_by, csg.h): a ray that meets the bound sees the whole sphere, whose surface lies
    // outside the bound; one that misses the bound sees nothing, though it crosses the sphere.
    CsgTree t;
    const auto s = t.add_leaf(sphere({0, 0, 0}, 2), 1);
    const auto g = t.add_node(CsgOp::group, {s});
    const auto b = t.add_leaf(sphere({0, 0, 0}, 1), 2);
    t.set_bound(g, b);
    t.add_node(CsgOp::group, {g});
    t.finish();
    // Along z through the centre: the big sphere at z = -2 (t = 3), outside the bound.
    auto h = t.intersect(Vec3d(0, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 3.0, 1e-12);
    EXPECT_EQ(h->leaf, 0u);
    expect_vec(h->normal, Vec3d(0, 0, -1));
    // At height 1.5 the line misses the bound (radius 1) but crosses the sphere (radius 2).
    EXPECT_FALSE(t.intersect(Vec3d(0, 1.5, -5), Vec3d(0, 0, 1), 0.0, INFINITY));
    // A ray that starts inside the bound sees the sphere: it leaves it at z = 2 (t = 2).
    auto from_inside = t.intersect(Vec3d(0, 0, 0), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(from_inside);
    EXPECT_NEAR(from_inside->t, 2.0, 1e-12);
    // One that has passed the bound (only behind it, t < tnear) sees nothing, though the
    // sphere is still ahead of it: the bound is met only ahead of the ray.
    EXPECT_FALSE(t.intersect(Vec3d(0, 0, 1.5), Vec3d(0, 0, 1), 0.0, INFINITY));
    // As a point query the bound clips.
    EXPECT_TRUE(t.inside(Vec3d(0, 0, 0.5)));
    EXPECT_FALSE(t.inside(Vec3d(0, 0, 1.5)));
    // The box is the bound's.
    Vec3d lo, hi;
    t.bounds(lo, hi);
    EXPECT_NEAR(hi.x, 1.0, 1e-6);
    EXPECT_NEAR(lo.y, -1.0, 1e-6);
}

TEST(Csg, CoincidentFacesOfADifferenceLeaveAHoleNotAFilm) {
    // A cube minus a block whose front face lies exactly on the cube's (z = -1): a pocket.
    CsgTree t;
    const auto a = t.add_leaf(box({-1, -1, -1}, {1, 1, 1}), 1);
    const auto b = t.add_leaf(box({-0.5, -0.5, -1}, {0.5, 0.5, 0}), 2);
    t.add_node(CsgOp::difference, {a, b});
    t.finish();
    // Into the pocket: its floor at z = 0, facing the ray.
    auto h = t.intersect(Vec3d(0, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 5.0, 1e-12);
    EXPECT_EQ(h->leaf, 1u);
    expect_vec(h->normal, Vec3d(0, 0, -1));
    // Beside the pocket: the cube's face.
    auto f = t.intersect(Vec3d(0.75, 0, -5), Vec3d(0, 0, 1), 0.0, INFINITY);
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->t, 4.0, 1e-12);
    // An intersection of two cubes sharing that face keeps it.
    CsgTree both;
    const auto c = both.add_leaf(box({-1, -1, -1}, {1, 1, 1}), 1);
    const auto e = both.add_leaf(box({-0.5, -0.5, -1}, {0.5, 0.5, 0}), 2);
    both.add_node(CsgOp::intersection, {c, e});
    both.finish();
    const std::vector<double> hits = boundaries(both, Vec3d(0, 0, -5), Vec3d(0, 0, 1));
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0], 4.0, 1e-12);
    EXPECT_NEAR(hits[1], 5.0, 1e-12);
}

TEST(Csg, OpenCylinderClassifiesByItsCappedVolume) {
    // POV-Ray, measured: intersection { cylinder { -y, y, 0.5 open } sphere { 0, 0.8 } } seen
    // from above shows the sphere's cap inside the cylinder's radius, so an open cylinder's
    // inside is still the capped volume; its tube is a surface where it is inside the sphere.
    CsgTree t;
    SolidShape c;
    c.kind = SolidKind::cylinder;
    c.a = Vec3d(0, -1, 0);
    c.b = Vec3d(0, 1, 0);
    c.r0 = 0.5;
    c.open = true;
    const auto cyl = t.add_leaf(c, 1);
    const auto s = t.add_leaf(sphere({0, 0, 0}, 0.8), 2);
    t.add_node(CsgOp::intersection, {cyl, s});
    t.finish();
    auto top = t.intersect(Vec3d(0.2, 5, 0), Vec3d(0, -1, 0), 0.0, INFINITY);
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->t, 5.0 - std::sqrt(0.64 - 0.04), 1e-12);
    EXPECT_EQ(top->material, 2u);
    auto side = t.intersect(Vec3d(-5, 0, 0), Vec3d(1, 0, 0), 0.0, INFINITY);
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->t, 4.5, 1e-12);
    EXPECT_EQ(side->material, 1u);
    expect_vec(side->normal, Vec3d(-1, 0, 0));
    // Outside the radius the sphere is not inside the cylinder: nothing.
    EXPECT_FALSE(t.intersect(Vec3d(0.6, 5, 0), Vec3d(0, -1, 0), 0.0, INFINITY));
}

TEST(Csg, TransformedLeavesAreIntersectedInTheirOwnSpace) {
    // A unit sphere scaled by (2, 1, 1) and moved to x = 3, minus nothing: an ellipsoid leaf.
    CsgTree t;
    SolidShape s = sphere({0, 0, 0}, 1);
    s.to_render = scaling(Vec3d(2, 1, 1)) * translation(Vec3d(3, 0, 0));
    s.to_object = s.to_render.inverse();
    const auto l = t.add_leaf(s, 1);
    t.add_node(CsgOp::merge, {l});
    t.finish();
    auto h = t.intersect(Vec3d(-5, 0, 0), Vec3d(1, 0, 0), 0.0, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 6.0, 1e-12); // x = 3 - 2
    expect_vec(h->normal, Vec3d(-1, 0, 0));
}

} // namespace
} // namespace glint
