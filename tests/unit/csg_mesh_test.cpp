// Closed meshes as CSG leaves (glint/geometry/mesh_solid.h) against the analytic solids they
// tessellate exactly: a cube mesh and the box solid must give the same boundaries and normals
// along every ray, whatever the triangles' winding, through edges and vertices, under a
// transform, and past the 32 crossings a CrossingList holds. The triangles are found by a real
// Embree scene (src/accel/mesh_line_query.cpp).
#include "accel/mesh_line_query.h"
#include "glint/geometry/csg.h"
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace glint {
namespace {

SolidShape box(const Vec3d& lo, const Vec3d& hi) {
    SolidShape s;
    s.kind = SolidKind::box;
    s.a = lo;
    s.b = hi;
    return s;
}

SolidShape sphere(const Vec3d& c, double r) {
    SolidShape s;
    s.kind = SolidKind::sphere;
    s.a = c;
    s.r0 = r;
    return s;
}

// The 12 triangles of the box [lo, hi], appended to vertices/indices; `flip_every` > 0 turns
// every flip_every-th triangle's winding (the parity rule ignores winding).
void append_cube(const Vec3d& lo, const Vec3d& hi, std::vector<Vec3d>& vertices,
                 std::vector<std::uint32_t>& indices, int flip_every = 0) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (int c = 0; c < 8; ++c)
        vertices.emplace_back((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    // Outward winding, two triangles per face; corner c has bits (x, y, z).
    const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    int n = 0;
    for (const auto& f : faces)
        for (const auto& tri : {std::array<std::uint32_t, 3>{f[0], f[1], f[2]},
                                std::array<std::uint32_t, 3>{f[0], f[2], f[3]}}) {
            const bool flip = flip_every > 0 && ++n % flip_every == 0;
            indices.push_back(base + tri[0]);
            indices.push_back(base + (flip ? tri[2] : tri[1]));
            indices.push_back(base + (flip ? tri[1] : tri[2]));
        }
}

SolidShape mesh_leaf(std::vector<Vec3d> vertices, std::vector<std::uint32_t> indices) {
    SolidShape s;
    s.kind = SolidKind::mesh;
    s.mesh = make_mesh_solid(std::move(vertices), std::move(indices), Vec3d(0.3, 0.5, 1.0));
    return s;
}

SolidShape cube_mesh(const Vec3d& lo, const Vec3d& hi, int flip_every = 0) {
    std::vector<Vec3d> v;
    std::vector<std::uint32_t> i;
    append_cube(lo, hi, v, i, flip_every);
    return mesh_leaf(std::move(v), std::move(i));
}

// A committed tree `op`(first, second) whose mesh leaves have their Embree queries.
struct Built {
    explicit Built(const SolidShape& first, const SolidShape* second = nullptr,
                   CsgOp op = CsgOp::difference, const Mat4d& place = Mat4d()) {
        CsgRecord record;
        auto placed = [&](SolidShape s) {
            s.to_render = s.to_render * place;
            s.to_object = s.to_render.inverse();
            return s;
        };
        std::vector<std::uint32_t> children{record.tree.add_leaf(placed(first), 1)};
        if (second) children.push_back(record.tree.add_leaf(placed(*second), 2));
        record.tree.add_node(second ? op : CsgOp::group, children);
        record.tree.finish();
        records.push_back(std::move(record));
        accel::attach_mesh_line_queries(records);
    }
    const CsgTree& tree() const { return records[0].tree; }
    std::vector<CsgRecord> records;
};

struct Boundary {
    double t;
    Vec3d normal;
    std::uint32_t leaf;
};

// Every boundary along the ray, by repeated queries from the last one.
std::vector<Boundary> boundaries(const CsgTree& t, const Vec3d& o, const Vec3d& d) {
    std::vector<Boundary> out;
    double tnear = -1e9;
    while (auto h = t.intersect(o, d, tnear, INFINITY)) {
        out.push_back({h->t, h->normal, h->leaf});
        tnear = h->t;
        if (out.size() > 200) break;
    }
    return out;
}

void expect_same(const std::vector<Boundary>& mesh, const std::vector<Boundary>& exact,
                 const std::string& what) {
    ASSERT_EQ(mesh.size(), exact.size()) << what;
    for (std::size_t i = 0; i < mesh.size(); ++i) {
        EXPECT_NEAR(mesh[i].t, exact[i].t, 1e-12 * (1.0 + std::fabs(exact[i].t))) << what;
        EXPECT_NEAR((mesh[i].normal - exact[i].normal).length(), 0.0, 1e-12) << what;
        EXPECT_EQ(mesh[i].leaf, exact[i].leaf) << what;
    }
}

TEST(CsgMesh, ACubeMeshMinusASphereIsTheBoxMinusTheSphereAlongRandomRays) {
    const SolidShape ball = sphere({0.4, 0.2, 0.0}, 1.1);
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}), &ball);
    const Built exact(box({-1, -1, -1}, {1, 1, 1}), &ball);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int with_hits = 0;
    for (int k = 0; k < 2000; ++k) {
        const Vec3d o(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
        const Vec3d target(1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng));
        const auto e = boundaries(exact.tree(), o, target - o);
        with_hits += e.empty() ? 0 : 1;
        expect_same(boundaries(mesh.tree(), o, target - o), e, "ray " + std::to_string(k));
    }
    EXPECT_GT(with_hits, 1500);
}

TEST(CsgMesh, WindingDoesNotMatter) {
    const SolidShape ball = sphere({0.0, 0.0, 0.9}, 0.7);
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}, 3), &ball, CsgOp::intersection);
    const Built exact(box({-1, -1, -1}, {1, 1, 1}), &ball, CsgOp::intersection);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const Vec3d o(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
        const Vec3d d = Vec3d(0.0, 0.0, 0.9) + Vec3d(u(rng), u(rng), u(rng)) * 0.8 - o;
        expect_same(boundaries(mesh.tree(), o, d), boundaries(exact.tree(), o, d),
                    "ray " + std::to_string(k));
    }
}

TEST(CsgMesh, ALineThroughAFaceDiagonalOrAVertexCrossesOnce) {
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}));
    // Each face is two triangles sharing the diagonal from corner 0 (or its opposite): the line
    // x = y = 0.25 meets the faces z = ±1 on their diagonals.
    const auto diag = boundaries(mesh.tree(), {0.25, 0.25, 5.0}, {0, 0, -1});
    ASSERT_EQ(diag.size(), 2u);
    EXPECT_DOUBLE_EQ(diag[0].t, 4.0);
    EXPECT_DOUBLE_EQ(diag[1].t, 6.0);
    EXPECT_NEAR((diag[0].normal - Vec3d(0, 0, 1)).length(), 0.0, 1e-15);
    EXPECT_NEAR((diag[1].normal - Vec3d(0, 0, -1)).length(), 0.0, 1e-15);
    // The main diagonal enters at corner (1, 1, 1) and leaves at (−1, −1, −1), where three faces
    // and up to six triangles meet.
    const auto corner = boundaries(mesh.tree(), {3, 3, 3}, {-1, -1, -1});
    ASSERT_EQ(corner.size(), 2u);
    EXPECT_DOUBLE_EQ(corner[0].t, 2.0);
    EXPECT_DOUBLE_EQ(corner[1].t, 4.0);
}

TEST(CsgMesh, ALineTouchingAnEdgeFromOutsideMissesIt) {
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}));
    // Through the edge x = 1, z = 1 at y = 0.5, at 45° to both faces it joins.
    EXPECT_TRUE(boundaries(mesh.tree(), {0, 0.5, 2}, {1, 0, -1}).empty());
}

TEST(CsgMesh, ATransformedMeshMatchesTheTransformedBox) {
    const Mat4d place = rotation({0.3, 1.0, -0.4}, 37.0) * scaling({2.0, 0.5, 1.5}) *
                        translation({10.0, -3.0, 4.0});
    const SolidShape ball = sphere({0.8, 0.8, 0.8}, 0.6);
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}), &ball, CsgOp::merge, place);
    const Built exact(box({-1, -1, -1}, {1, 1, 1}), &ball, CsgOp::merge, place);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const Vec3d o = Vec3d(10, -3, 4) + Vec3d(u(rng), u(rng), u(rng)) * 8.0;
        const Vec3d d = Vec3d(10, -3, 4) + Vec3d(u(rng), u(rng), u(rng)) * 2.0 - o;
        expect_same(boundaries(mesh.tree(), o, d), boundaries(exact.tree(), o, d),
                    "ray " + std::to_string(k));
    }
}

TEST(CsgMesh, AMeshFarFromTheOriginIsAsExactAsTheBox) {
    // Vertices at 1e6, where a float step is 1/16: the Embree scene takes them about the
    // mesh's centre, and the crossings are computed in double from the double vertices.
    const Vec3d far(1e6, -2e6, 3e6);
    const SolidShape ball = sphere(far + Vec3d(0.5, 0.5, 0.0), 0.9);
    const Built mesh(cube_mesh(far - Vec3d(1.0), far + Vec3d(1.0)), &ball);
    const Built exact(box(far - Vec3d(1.0), far + Vec3d(1.0)), &ball);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const Vec3d o = far + Vec3d(u(rng), u(rng), u(rng)) * 4.0;
        // Aimed within 1e-4 of an edge or a corner of the cube, where a face rounded to float
        // would be off by 400 times that.
        Vec3d target(u(rng) > 0.0 ? 1.0 : -1.0, u(rng) > 0.0 ? 1.0 : -1.0, u(rng));
        target += Vec3d(u(rng), u(rng), 0.0) * 1e-4;
        const Vec3d d = far + target - o;
        const auto e = boundaries(exact.tree(), o, d);
        const auto m = boundaries(mesh.tree(), o, d);
        ASSERT_EQ(m.size(), e.size()) << "ray " << k;
        for (std::size_t i = 0; i < m.size(); ++i) {
            EXPECT_NEAR(m[i].t, e[i].t, 1e-9) << "ray " << k;
            EXPECT_EQ(m[i].leaf, e[i].leaf) << "ray " << k;
        }
    }
}

TEST(CsgMesh, LinesAimedWithinFloatRoundingOfAnEdgeCrossAsTheBoxDoes) {
    // Aimed within 1e-9 of the cube's edges and corners, far below Embree's float rounding
    // (about 1e-7 here): Embree may name the neighbour of the face the exact line crosses;
    // the faces sharing a corner with it are tested again in double (without that, this
    // test fails). Every line crosses the closed surface an even number of times.
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}));
    const Built exact(box({-1, -1, -1}, {1, 1, 1}));
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 4000; ++k) {
        const Vec3d o(5.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng));
        Vec3d target(u(rng) > 0.0 ? 1.0 : -1.0, u(rng) > 0.0 ? 1.0 : -1.0, u(rng));
        if (k % 4 == 0) target.z = target.z > 0.0 ? 1.0 : -1.0; // a corner
        target += Vec3d(u(rng), u(rng), u(rng)) * 1e-9;
        const auto e = boundaries(exact.tree(), o, target - o);
        const auto m = boundaries(mesh.tree(), o, target - o);
        // At a silhouette the box may report a chord of zero length that the mesh drops:
        // compare the chords longer than the rounding.
        auto chords = [](const std::vector<Boundary>& b) {
            std::vector<double> out;
            for (std::size_t i = 0; i + 1 < b.size(); i += 2)
                if (b[i + 1].t - b[i].t > 1e-6) out.push_back(b[i].t);
            return out;
        };
        const auto ce = chords(e), cm = chords(m);
        ASSERT_EQ(cm.size(), ce.size()) << "ray " << k;
        EXPECT_EQ(m.size() % 2, 0u) << "ray " << k;
        for (std::size_t i = 0; i < cm.size(); ++i) EXPECT_NEAR(cm[i], ce[i], 1e-9) << "ray " << k;
    }
}

TEST(CsgMesh, AMeshCrossingALineFortyTimesKeepsEveryCrossing) {
    // 20 unit cubes in a row along x, one mesh: the x axis crosses it 40 times, more than the
    // 32 a CrossingList holds.
    std::vector<Vec3d> v;
    std::vector<std::uint32_t> i;
    for (int k = 0; k < 20; ++k)
        append_cube({2.0 * k, -0.5, -0.5}, {2.0 * k + 1.0, 0.5, 0.5}, v, i);
    const SolidShape slab = box({-1, -0.25, -1}, {100, 0.25, 1});
    const Built mesh(mesh_leaf(v, i), &slab, CsgOp::intersection);
    const auto b = boundaries(mesh.tree(), {-10, 0.1, 0.2}, {1, 0, 0});
    ASSERT_EQ(b.size(), 40u);
    for (int k = 0; k < 20; ++k) {
        EXPECT_DOUBLE_EQ(b[2 * k].t, 10.0 + 2.0 * k);
        EXPECT_DOUBLE_EQ(b[2 * k + 1].t, 11.0 + 2.0 * k);
        EXPECT_EQ(b[2 * k].normal.x, -1.0);
        EXPECT_EQ(b[2 * k + 1].normal.x, 1.0);
    }
}

TEST(CsgMesh, APointStraightBelowAnApexIsInside) {
    // A pyramid whose apex has coordinates no double holds exactly (0.1, 0.3, …), and points
    // straight below it: the inside vector [0, 0, 1] runs exactly through the apex, where the
    // rounded signs of the spokes around it may count it 0 or 2 times; the inside test asks two
    // more directions and takes the majority. Measured: along the inside vector alone, 51 of
    // these 600 points were taken as outside.
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    int inside = 0;
    for (int k = 0; k < 200; ++k) {
        const Vec3d apex(u(rng), u(rng), 0.7 + 0.5 * u(rng));
        std::vector<Vec3d> v{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, apex};
        std::vector<std::uint32_t> i{0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
        SolidShape s;
        s.kind = SolidKind::mesh;
        s.mesh = make_mesh_solid(v, i, Vec3d(0, 0, 1));
        const Built mesh(s);
        for (const double f : {0.1, 0.5, 0.9})
            inside += mesh.tree().inside({apex.x, apex.y, apex.z * f}) ? 1 : 0;
    }
    EXPECT_EQ(inside, 600);
}

TEST(CsgMesh, TheInsideTestCountsCrossingsAlongTheInsideVector) {
    const Built mesh(cube_mesh({-1, -1, -1}, {1, 1, 1}));
    EXPECT_TRUE(mesh.tree().inside({0.0, 0.0, 0.0}));
    EXPECT_TRUE(mesh.tree().inside({0.99, -0.99, 0.5}));
    EXPECT_FALSE(mesh.tree().inside({1.01, 0.0, 0.0}));
    EXPECT_FALSE(mesh.tree().inside({0.0, 0.0, -1.5})); // the inside vector crosses it twice
    EXPECT_FALSE(mesh.tree().inside({0.0, 0.0, 5.0}));
}

} // namespace
} // namespace glint
