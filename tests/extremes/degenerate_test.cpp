// Degenerate geometry (numerics.md §5, §7 case 26): zero-area, collinear and repeated-index mesh
// triangles are skipped with one warning per scene (they can never be hit properly and have no
// normal); polygons with zero area or a repeated vertex are rejected with a clear error;
// pbrt-v4's Triangle.BadCases ray and a grazing ray past a thin sliver give no false hit.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// The camera sits at the origin, so render space is world space.
const std::string k_header = "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n";

// One proper triangle (0, 1, 2) in z = −5 and three degenerate ones: collinear (3, 4, 5) on the
// line y = 0.5, zero-area repeated index (0, 0, 1) and all three the same vertex (2, 2, 2).
const std::string k_mesh = k_header +
                           "shapes:\n  - type: mesh\n"
                           "    vertices: [[-1, -1, -5], [1, -1, -5], [0, 1, -5], [-1, 0.5, -4], "
                           "[0, 0.5, -4], [1, 0.5, -4]]\n"
                           "    triangles: [[3, 4, 5], [0, 1, 2], [0, 0, 1], [2, 2, 2]]\n";

} // namespace

TEST(Degenerate, ZeroAreaMeshTrianglesAreSkippedWithOneWarning) {
    auto rs = test::render_scene(k_mesh);
    ASSERT_EQ(rs->warnings.size(), 1u);
    EXPECT_EQ(rs->warnings[0], "test.yaml:4:5: mesh: 3 of 4 triangles have zero area and are "
                               "skipped (they can never be hit)");
    RayCounters counters;
    // Rays at the vertices and edge midpoints of the degenerate triangles hit nothing there:
    // the collinear one at z = −4 would be in front of the proper one.
    for (const Vec3d& target : {Vec3d(-1, 0.5, -4), Vec3d(0, 0.5, -4), Vec3d(0.5, 0.5, -4),
                                Vec3d(1, 0.5, -4), Vec3d(-1, -1, -5), Vec3d(0, -1, -5)}) {
        const Hit h = rs->accel->intersect(
            test::make_ray(Vec3f(0.0f), to_float(target.normalized())), counters);
        if (h.valid()) {
            EXPECT_NEAR(h.position.z, -5.0f, 1e-5f) << target; // only the proper triangle
            EXPECT_TRUE(is_finite(h.geometric_normal));
            EXPECT_NEAR(h.geometric_normal.z, 1.0f, 1e-6f);
        }
    }
    // The proper triangle is there: its centroid is hit head-on.
    const Hit centre = rs->accel->intersect(
        test::make_ray(Vec3f(0.0f), to_float(Vec3d(0, -1.0 / 3, -5).normalized())), counters);
    ASSERT_TRUE(centre.valid());
    EXPECT_NEAR(centre.position.z, -5.0f, 1e-5f);
}

TEST(Degenerate, ZeroAreaTrianglesOfManyMeshesGiveOneWarningByPosition) {
    // Eleven meshes (lines 4-14), each with one collinear triangle of two: one warning with the
    // total, the first five by position (lines 4-8: sorted as text, line 10 would come first)
    // and how many more.
    std::string scene = k_header + "shapes:\n";
    for (int i = 0; i < 11; ++i)
        scene += "  - {type: mesh, vertices: [[0, 0, -5], [1, 0, -5], [2, 0, -5], [0, 1, -5]], "
                 "triangles: [[0, 1, 2], [0, 1, 3]]}\n";
    auto rs = test::render_scene(scene);
    ASSERT_EQ(rs->warnings.size(), 1u);
    EXPECT_EQ(rs->warnings[0],
              "11 triangles have zero area and are skipped (they can never be hit), in 11 meshes: "
              "test.yaml:4:5 (1 of 2 triangles); test.yaml:5:5 (1 of 2 triangles); test.yaml:6:5 "
              "(1 of 2 triangles); test.yaml:7:5 (1 of 2 triangles); test.yaml:8:5 (1 of 2 "
              "triangles); and 6 more");
}

TEST(Degenerate, MeshOfOnlyDegenerateTrianglesRendersNothing) {
    auto rs = test::render_scene(k_header + "shapes: [{type: mesh, vertices: [[0, 0, -1], "
                                            "[1, 0, -1], [2, 0, -1]], triangles: [[0, 1, 2]]}]\n");
    ASSERT_EQ(rs->warnings.size(), 1u);
    EXPECT_EQ(rs->warnings[0], "test.yaml:3:10: mesh: 1 of 1 triangles have zero area and are "
                               "skipped (they can never be hit)");
    const RenderResult r = render(*rs, RenderOptions{});
    EXPECT_EQ(nonfinite_values(r.film), 0u);
    for (float v : r.film.rgb) ASSERT_EQ(v, 0.0f);
}

TEST(Degenerate, PolygonsWithZeroAreaOrRepeatedVerticesAreRejected) {
    const std::string pre = "glint: 1\nshapes: [{type: polygon, vertices: ";
    EXPECT_EQ(scene_errors(pre + "[[0, 0, 0], [1, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}]\n"),
              std::vector<std::string>{
                  "test.yaml:2:36: error: shapes[0] key \"vertices\": polygon has a repeated "
                  "vertex: vertex 2 equals vertex 1 (expected consecutive vertices to differ; "
                  "the outline closes by itself, so the first vertex is not repeated at the end)"});
    EXPECT_EQ(scene_errors(pre + "[[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0]]}]\n"),
              std::vector<std::string>{
                  "test.yaml:2:36: error: shapes[0] key \"vertices\": polygon has a repeated "
                  "vertex: vertex 3 equals vertex 0 (expected consecutive vertices to differ; "
                  "the outline closes by itself, so the first vertex is not repeated at the end)"});
    EXPECT_EQ(scene_errors(pre + "[[0, 0, 0], [0, 0, 0], [0, 0, 0]]}]\n"),
              std::vector<std::string>{"test.yaml:2:36: error: shapes[0] key \"vertices\": "
                                       "polygon has zero area (all its vertices are collinear "
                                       "or repeated)"});
    EXPECT_EQ(scene_errors(pre + "[[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]]}]\n"),
              std::vector<std::string>{"test.yaml:2:36: error: shapes[0] key \"vertices\": "
                                       "polygon has zero area (all its vertices are collinear "
                                       "or repeated)"});
}

TEST(Degenerate, PolygonWithAVertexOnAnEdgeIsExactlyItsSquare) {
    // A unit square with an extra vertex in the middle of one edge is a valid outline; it must
    // cover exactly the square (ambient-only, orthographic, pixel centres away from the edges).
    const RenderResult r = render_yaml(R"(glint: 1
image: {resolution: [20, 20]}
camera: {type: orthographic, height: 2, position: [0.5, 0.5, 5], look_at: [0.5, 0.5, 0]}
integrator: {type: whitted, ambient: 1}
materials: {m: {type: hall, color: 1}}
shapes: [{type: polygon, material: m, vertices: [[0, 0, 0], [0.5, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}]
)");
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            const double px = 0.5 + 2.0 * ((x + 0.5) / 20 - 0.5),
                         py = 0.5 + 2.0 * (0.5 - (y + 0.5) / 20);
            const bool inside = px > 0 && px < 1 && py > 0 && py < 1;
            EXPECT_EQ(r.film.pixel(x, y)[0], inside ? 1.0f : 0.0f) << x << "," << y;
        }
}

TEST(Degenerate, PbrtBadCaseGivesNoFalseHit) {
    // pbrt-v4 shapes_test.cpp Triangle.BadCases: three vertices that differ only in y (a
    // triangle collapsed onto a line, so glint skips it with the warning) and a ray that passes
    // it; tMax = 0.9999 of the unnormalised direction.
    auto rs = test::render_scene(
        k_header + "shapes: [{type: mesh, vertices: [[-1113.45459, -79.049614, -56.2431908], "
                   "[-1113.45459, -87.0922699, -56.2431908], [-1113.45459, -79.2090149, "
                   "-56.2431908]], triangles: [[0, 1, 2]]}]\n");
    ASSERT_EQ(rs->warnings.size(), 1u);
    EXPECT_EQ(rs->warnings[0], "test.yaml:3:10: mesh: 1 of 1 triangles have zero area and are "
                               "skipped (they can never be hit)");
    Ray ray = test::make_ray(Vec3f(-1081.47925f, 99.9999542f, 87.7701111f),
                             Vec3f(-32.1072998f, -183.355865f, -144.607635f));
    ray.tfar = 0.9999f;
    RayCounters counters;
    EXPECT_FALSE(rs->accel->intersect(ray, counters).valid());
    EXPECT_FALSE(rs->accel->occluded(ray, counters));
}

TEST(Degenerate, ThinSliverIsHitOnlyInsideIt) {
    // A proper but thin triangle (1e-4 wide, 10 long) in z = −5, and rays towards points just
    // outside its long edge and just inside it (numerics.md §5: slivers and near-parallel rays
    // are the classic false-hit case, Embree #387).
    auto rs =
        test::render_scene(k_header + "shapes: [{type: mesh, vertices: [[-5, 0, -5], "
                                      "[5, 0, -5], [5, 1e-4, -5]], triangles: [[0, 1, 2]]}]\n");
    EXPECT_TRUE(rs->warnings.empty());
    RayCounters counters;
    int hits = 0;
    for (int i = 1; i <= 9; ++i) {
        const double x = -5.0 + i; // the sliver is 1e-4·(x + 5)/10 tall here
        const double top = 1e-4 * (x + 5.0) / 10.0;
        const Hit in = rs->accel->intersect(
            test::make_ray(Vec3f(0.0f), to_float(Vec3d(x, 0.5 * top, -5).normalized())), counters);
        hits += in.valid();
        EXPECT_FALSE(rs->accel
                         ->intersect(test::make_ray(Vec3f(0.0f),
                                                    to_float(Vec3d(x, 1.5 * top, -5).normalized())),
                                     counters)
                         .valid())
            << x;
        EXPECT_FALSE(
            rs->accel
                ->intersect(
                    test::make_ray(Vec3f(0.0f), to_float(Vec3d(x, -0.5 * top, -5).normalized())),
                    counters)
                .valid())
            << x;
    }
    EXPECT_EQ(hits, 9);
}
