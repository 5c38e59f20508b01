// Subdivision surfaces through OpenSubdiv (src/geometry/subdivision.cpp) against closed-form
// limit rules and measured convergence: Catmull–Clark vertex limits (Halstead, Kass & DeRose,
// SIGGRAPH 1993), Loop limits (Hoppe et al., SIGGRAPH 1994), B-spline crease curves (DeRose,
// Kass & Truong, SIGGRAPH 1998), boundary rules, triangle counts, adaptive levels.
#include "glint/geometry/subdivision.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace glint;

namespace {

// The cube [-1, 1]³, faces wound counter-clockwise seen from outside.
const std::vector<Vec3d> k_cube = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

SubdivisionDesc cube_desc(int level) {
    SubdivisionDesc d;
    d.level = level;
    d.face_sizes = {4, 4, 4, 4, 4, 4};
    d.face_indices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
    d.subject = "test";
    return d;
}

// The crease loop around the top face (y = 1): edges 3-2, 2-6, 6-7, 7-3.
void crease_top(SubdivisionDesc& d, double sharpness) {
    d.creases = {{3, 2, sharpness}, {2, 6, sharpness}, {6, 7, sharpness}, {7, 3, sharpness}};
}

double max_error(const SubdividedMesh& m) {
    double e = 0.0;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        e = std::max(e, (m.control_points[i] - m.positions[i]).length());
    return e;
}

void expect_near(const Vec3d& a, const Vec3d& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(SubdivCube, CornerLimitIsTheClosedFormValenceThreeRule) {
    // Limit of a valence-n vertex: (n² p + 4 Σ e_j + Σ f_j) / (n (n + 5)), e_j its edge
    // neighbours, f_j the opposite corners of its quads. Corner (1, 1, 1): n = 3, Σ e = (1, 1, 1),
    // Σ f = (−1, −1, −1): (9 + 4 − 1) / 24 = 1/2 per axis.
    const SubdividedMesh m = subdivide(k_cube, {}, cube_desc(0));
    ASSERT_EQ(m.positions.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        expect_near(m.positions[i], k_cube[i] * 0.5, 1e-7);
        // By symmetry the limit normal points along the diagonal, outwards.
        expect_near(m.normals[i], k_cube[i] / std::sqrt(3.0), 1e-6);
    }
}

TEST(SubdivCube, LimitPointsDoNotMoveWithLevelAndVerticesOfVerticesComeFirst) {
    // Uniform refinement numbers a level's children of vertices first (in the parent order); a
    // vertex's limit point is the same at every level.
    const SubdividedMesh l2 = subdivide(k_cube, {}, cube_desc(2));
    const SubdividedMesh l3 = subdivide(k_cube, {}, cube_desc(3));
    for (std::size_t i = 0; i < l2.positions.size(); ++i)
        expect_near(l3.positions[i], l2.positions[i], 1e-6);
    expect_near(l3.positions[6], Vec3d(0.5), 1e-6);
}

TEST(SubdivCube, ControlPointsConvergeToTheLimitAboutFourTimesPerLevel) {
    // Max distance of the refined level-n control points from their limit points: monotone and
    // shrinking about 4× per level, as the refinement's second differences do (the control
    // points converge to the limit as h²). Measured: 0.866, 0.199, 0.0476, 0.0118, 0.00294,
    // 0.000733, ... (4.0–4.35× per level).
    std::vector<double> errors;
    for (int level = 0; level <= 6; ++level) {
        SubdivideOptions o;
        o.keep_control_points = true;
        errors.push_back(max_error(subdivide(k_cube, {}, cube_desc(level), o)));
    }
    EXPECT_NEAR(errors[0], std::sqrt(3.0) / 2.0, 1e-7); // corner (1,1,1) -> (0.5,0.5,0.5)
    for (std::size_t l = 1; l < errors.size(); ++l) {
        EXPECT_LT(errors[l], errors[l - 1]) << l;
        EXPECT_GT(errors[l - 1] / errors[l], 3.5) << l;
        EXPECT_LT(errors[l - 1] / errors[l], 4.5) << l;
    }
    EXPECT_LT(errors[6], 2e-3);
}

namespace {

// Distances of the rendered level-n surface (flat triangles between limit points) from the limit
// surface at its edge and quad-diagonal middles, against the limit points that level n + 1
// inserts there (children of faces numbered after those of vertices, then children of edges).
std::vector<double> chordal_errors(int level) {
    SubdivideOptions keep;
    keep.keep_control_points = true;
    const SubdividedMesh coarse = subdivide(k_cube, {}, cube_desc(level), keep);
    const SubdividedMesh fine = subdivide(k_cube, {}, cube_desc(level + 1), keep);
    const std::size_t nv = coarse.positions.size(), nf = coarse.face_count;
    std::vector<double> out;
    for (std::size_t f = 0; f < nf; ++f) {
        const std::uint32_t* q = &coarse.indices[6 * f]; // quad f = triangles 2f, 2f + 1
        const std::uint32_t quad[4] = {q[0], q[1], q[2], q[5]};
        // The numbering: the face's child is its centroid (Catmull–Clark face rule).
        Vec3d centroid(0.0);
        for (const std::uint32_t v : quad) centroid += coarse.control_points[v] / 4.0;
        EXPECT_LT((fine.control_points[nv + f] - centroid).length(), 1e-6) << f;
        const Vec3d mid = (coarse.positions[quad[0]] + coarse.positions[quad[2]]) / 2.0;
        out.push_back((mid - fine.positions[nv + f]).length());
    }
    for (std::size_t e = 0; e < coarse.edges.size() / 2; ++e) {
        const Vec3d a = coarse.positions[coarse.edges[2 * e]],
                    b = coarse.positions[coarse.edges[2 * e + 1]];
        out.push_back(((a + b) / 2.0 - fine.positions[nv + nf + e]).length());
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(SubdivCube, ChordalErrorShrinksFourTimesAwayFromExtraordinaryVertices) {
    // Away from the eight valence-3 vertices the limit is C² and the chordal error of flat
    // triangles falls as h², 4× per level (the median); at them it falls by 1/λ, λ the
    // subdominant eigenvalue (5 + cos(2π/3) + cos(π/3)·√(2(9 + cos(2π/3))))/16 = 0.4101 (Doo &
    // Sabin 1978; Halstead et al. 1993), i.e. 2.44× (the maximum). Measured (tools/bench_subdiv):
    // max 0.0139, 0.00555, 0.00227; median 0.00469, 0.00113, 0.000277 at levels 3, 4, 5.
    const double lambda =
        (5.0 + std::cos(2.0 * k_pi / 3.0) +
         std::cos(k_pi / 3.0) * std::sqrt(2.0 * (9.0 + std::cos(2.0 * k_pi / 3.0)))) /
        16.0;
    std::vector<double> max, median;
    for (int level = 2; level <= 5; ++level) {
        const std::vector<double> e = chordal_errors(level);
        max.push_back(e.back());
        median.push_back(e[e.size() / 2]);
    }
    for (std::size_t i = 1; i < max.size(); ++i) {
        EXPECT_LT(max[i], max[i - 1]);
        EXPECT_NEAR(median[i - 1] / median[i], 4.0, 0.4) << i;
    }
    EXPECT_NEAR(max[2] / max[3], 1.0 / lambda, 0.1);
    EXPECT_LT(max[3], 2.5e-3); // level 5: 0.27 px at the bench camera (docs/subdivision.md)
}

TEST(SubdivCube, NormalsPointOutOfTheSolidAndAreUnit) {
    const SubdividedMesh m = subdivide(k_cube, {}, cube_desc(3));
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(m.normals[i].length(), 1.0, 1e-9);
        // The limit of a convex symmetric cage is star-shaped around the origin.
        EXPECT_GT(m.normals[i].dot(m.positions[i].normalized()), 0.5) << i;
    }
    // Triangles are wound like the cage: counter-clockwise from outside.
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Vec3d a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                    c = m.positions[m.indices[t + 2]];
        EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0) << t / 3;
    }
}

TEST(SubdivCube, TriangleCountsMatchTheFormula) {
    for (int level = 0; level <= 4; ++level) {
        const SubdivisionDesc d = cube_desc(level);
        const SubdividedMesh m = subdivide(k_cube, {}, d);
        EXPECT_EQ(m.indices.size() / 3, subdivided_triangle_count(d, level)) << level;
    }
    EXPECT_EQ(subdivided_triangle_count(cube_desc(0), 0), 12u);
    EXPECT_EQ(subdivided_triangle_count(cube_desc(0), 3), 6u * 4u * 16u * 2u);
}

TEST(SubdivCrease, InfinitelySharpCreaseLoopIsAPlanarBSplineCurve) {
    // Sharpness 10 on the four edges of the top face: the top face stays flat in y = 1, and the
    // crease is the uniform cubic B-spline of the square: at a crease vertex the limit is
    // (p_prev + 4 p + p_next) / 6, so corner (1, 1, 1) -> (2/3, 1, 2/3).
    SubdivisionDesc d = cube_desc(4);
    crease_top(d, 10.0);
    const SubdividedMesh m = subdivide(k_cube, {}, d);
    expect_near(m.positions[6], Vec3d(2.0 / 3.0, 1.0, 2.0 / 3.0), 1e-6);
    double max_y = -1.0;
    int on_top = 0;
    for (const Vec3d& p : m.positions) {
        max_y = std::max(max_y, p.y);
        if (std::fabs(p.y - 1.0) < 1e-6) ++on_top;
    }
    EXPECT_NEAR(max_y, 1.0, 1e-6);
    // Level 4 of one quad: 17 × 17 vertices, all of them on the flat top.
    EXPECT_GE(on_top, 17 * 17);
    // The uncreased bottom corner (1, −1, 1) still moves in to the smooth limit.
    expect_near(m.positions[5] * Vec3d(1, 0, 1), Vec3d(0.5, 0, 0.5), 0.15);
    EXPECT_GT(m.positions[5].y, -0.75);
}

TEST(SubdivCrease, SharpCreaseShadesSharpWithAFaceNormalPerSide) {
    // Every triangle of the flat creased top face has the normal (0, 1, 0) at all three corners,
    // the crease vertices included (they are duplicated per face); the side faces' triangles
    // at the same crease points tilt away from it.
    SubdivisionDesc d = cube_desc(4);
    crease_top(d, 10.0);
    const SubdividedMesh m = subdivide(k_cube, {}, d);
    int top = 0, side_at_crease = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        bool all_top = true;
        for (int k = 0; k < 3; ++k)
            all_top = all_top && std::fabs(m.positions[m.indices[t + k]].y - 1.0) < 1e-6;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = m.indices[t + k];
            if (all_top) {
                EXPECT_GT(m.normals[i].y, 1.0 - 1e-9) << t / 3;
            } else if (std::fabs(m.positions[i].y - 1.0) < 1e-6) {
                EXPECT_LT(m.normals[i].y, 0.75) << t / 3; // a side face's corner on the crease
                ++side_at_crease;
            }
        }
        top += all_top ? 1 : 0;
    }
    EXPECT_EQ(top, 16 * 16 * 2);
    EXPECT_GT(side_at_crease, 0);
}

TEST(SubdivCrease, SemiSharpCreasesLieBetweenSmoothAndSharp) {
    // The corner's height rises monotonically with sharpness, from the smooth 1/2 to 1.
    double previous = 0.0;
    for (const double s : {0.0, 0.5, 1.0, 2.0, 3.0, 10.0}) {
        SubdivisionDesc d = cube_desc(5);
        crease_top(d, s);
        const double y = subdivide(k_cube, {}, d).positions[6].y;
        if (s == 0.0) {
            EXPECT_NEAR(y, 0.5, 1e-6);
        }
        if (s == 10.0) {
            EXPECT_NEAR(y, 1.0, 1e-6);
        }
        EXPECT_GT(y, previous) << s;
        previous = y;
    }
}

TEST(SubdivCrease, CornerSharpnessPinsAVertex) {
    SubdivisionDesc d = cube_desc(3);
    d.corners = {{6, 10.0}};
    const SubdividedMesh m = subdivide(k_cube, {}, d);
    expect_near(m.positions[6], Vec3d(1.0), 1e-6);
    expect_near(m.positions[0], Vec3d(-0.5), 1e-6); // the others are smooth
}

namespace {

// An open 3 × 3 grid of quads in z = 0 over [0, 3]², vertices (i, j) -> 4 j + i.
std::vector<Vec3d> grid_vertices() {
    std::vector<Vec3d> v;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) v.push_back(Vec3d(i, j, 0));
    return v;
}

SubdivisionDesc grid_desc(SubdivisionBoundary boundary) {
    SubdivisionDesc d;
    d.level = 2;
    d.boundary = boundary;
    for (std::uint32_t j = 0; j < 3; ++j)
        for (std::uint32_t i = 0; i < 3; ++i) {
            d.face_sizes.push_back(4);
            for (const std::uint32_t k : {4 * j + i, 4 * j + i + 1, 4 * j + i + 5, 4 * j + i + 4})
                d.face_indices.push_back(k);
        }
    return d;
}

} // namespace

TEST(SubdivBoundary, EdgeAndCornerPinsCornersEdgeOnlyRoundsThem) {
    const std::vector<Vec3d> v = grid_vertices();
    // edge-and-corner: the valence-2 corner is infinitely sharp and stays put.
    expect_near(subdivide(v, {}, grid_desc(SubdivisionBoundary::edge_and_corner)).positions[0],
                Vec3d(0, 0, 0), 1e-7);
    // edge-only: the corner is a smooth point of the boundary B-spline through (0, 1), (0, 0),
    // (1, 0): (p_prev + 4 p + p_next) / 6 = (1/6, 1/6).
    expect_near(subdivide(v, {}, grid_desc(SubdivisionBoundary::edge_only)).positions[0],
                Vec3d(1.0 / 6.0, 1.0 / 6.0, 0), 1e-7);
    // Both: a boundary edge vertex stays on the boundary line y = 0 and on the B-spline:
    // vertex (1, 0) with neighbours (0, 0), (2, 0) -> x = 1 (edge-only) ...
    const SubdividedMesh eo = subdivide(v, {}, grid_desc(SubdivisionBoundary::edge_only));
    expect_near(eo.positions[1], Vec3d(1, 0, 0), 1e-7);
    // ... and with the pinned corner the crease rule gives (0 + 4 + 2) / 6 = 1 as well.
    const SubdividedMesh ec = subdivide(v, {}, grid_desc(SubdivisionBoundary::edge_and_corner));
    expect_near(ec.positions[1], Vec3d(1, 0, 0), 1e-7);
}

TEST(SubdivBoundary, NoneDropsTheBoundaryFaces) {
    // Without boundary interpolation OpenSubdiv tags the boundary faces as holes: only the
    // centre face of the 3 × 3 grid has a surface, 16 quads (32 triangles) at level 2, and on a
    // uniform planar grid its limit is exactly the face [1, 2]².
    const SubdividedMesh none =
        subdivide(grid_vertices(), {}, grid_desc(SubdivisionBoundary::none));
    EXPECT_EQ(none.indices.size() / 3, 32u);
    for (const std::uint32_t i : none.indices) {
        const Vec3d& p = none.positions[i];
        // OpenSubdiv's refinement weights are floats: 1e-6.
        EXPECT_GT(p.x, 1.0 - 1e-6);
        EXPECT_LT(p.x, 2.0 + 1e-6);
        EXPECT_GT(p.y, 1.0 - 1e-6);
        EXPECT_LT(p.y, 2.0 + 1e-6);
    }
    EXPECT_EQ(
        subdivide(grid_vertices(), {}, grid_desc(SubdivisionBoundary::edge_only)).indices.size() /
            3,
        9u * 32u);
}

namespace {

// The octahedron with vertices on the axes, triangles counter-clockwise from outside.
const std::vector<Vec3d> k_octahedron = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

SubdivisionDesc octahedron_desc(int level) {
    SubdivisionDesc d;
    d.scheme = SubdivisionScheme::loop;
    d.level = level;
    d.face_sizes.assign(8, 3);
    d.face_indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    return d;
}

} // namespace

TEST(SubdivLoop, OctahedronVertexLimitIsLoopsRule) {
    // Loop's limit of a valence-n vertex: (1 − n χ) p + χ Σ q with χ = 1 / (n + 3 / (8 β)),
    // β = (5/8 − (3/8 + cos(2π/n)/4)²) / n. n = 4: β = 31/256, χ = 248/1760, and Σ q = 0 for
    // (1, 0, 0): the limit is 768/1760 = 0.43636... along the axis.
    const SubdividedMesh m = subdivide(k_octahedron, {}, octahedron_desc(3));
    EXPECT_EQ(m.indices.size() / 3, 8u * 64u);
    EXPECT_EQ(subdivided_triangle_count(octahedron_desc(3), 3), 8u * 64u);
    for (std::size_t i = 0; i < 6; ++i) {
        expect_near(m.positions[i], k_octahedron[i] * (768.0 / 1760.0), 1e-6);
        expect_near(m.normals[i], k_octahedron[i], 1e-6);
    }
}

TEST(SubdivCage, NonManifoldAndDegenerateCagesAreReported) {
    SubdivisionDesc d;
    d.face_sizes = {3, 3, 3};
    d.face_indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    std::vector<std::string> p = check_subdivision_cage(5, d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], "non-manifold edge (0, 1): 3 faces share it (expected at most 2)");
    d.face_sizes = {3, 3};
    d.face_indices = {0, 1, 2, 0, 1, 3};
    p = check_subdivision_cage(4, d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], "non-manifold edge (0, 1): its faces run along it in the same direction "
                    "(expected consistent winding)");
    d.face_sizes = {3, 3};
    d.face_indices = {0, 1, 2, 0, 3, 4};
    p = check_subdivision_cage(5, d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], "non-manifold vertex 0 (expected its faces to form one fan)");
    d.face_sizes = {3};
    d.face_indices = {0, 0, 0}; // three edges (0, 0), one report
    p = check_subdivision_cage(1, d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], "degenerate edge (0, 0): a face repeats a vertex (expected distinct vertices "
                    "along every face)");
    EXPECT_TRUE(check_subdivision_cage(8, cube_desc(2)).empty());
}

TEST(SubdivUvs, UvsAreRefinedWithThePositions) {
    // A flat open quad with uv = (x, y) / 2 and pinned corners: positions and uvs are refined
    // by the same (linear) rules, so uv stays (x, y) / 2 at every refined vertex.
    const std::vector<Vec3d> v = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    SubdivisionDesc d;
    d.level = 3;
    d.face_sizes = {4};
    d.face_indices = {0, 1, 2, 3};
    const SubdividedMesh m = subdivide(v, {0, 0, 1, 0, 1, 1, 0, 1}, d);
    ASSERT_EQ(m.uvs.size(), 2 * m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(m.uvs[2 * i], m.positions[i].x / 2.0, 1e-6);
        EXPECT_NEAR(m.uvs[2 * i + 1], m.positions[i].y / 2.0, 1e-6);
    }
}

// --- the scene format ------------------------------------------------------------------------

namespace {

std::string cube_scene(const std::string& subdivision, const std::string& camera) {
    return "glint: 1\nimage: {resolution: [100, 100]}\ncamera: " + camera +
           "\nshapes:\n  - type: mesh\n"
           "    vertices: [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],"
           "[-1,1,1]]\n"
           "    faces: [[0,3,2,1],[4,5,6,7],[0,1,5,4],[2,3,7,6],[1,2,6,5],[0,4,7,3]]\n"
           "    subdivision: " +
           subdivision + "\n";
}

const char* k_ortho = "{type: orthographic, height: 4, position: [0, 0, 10], look_at: [0, 0, 0]}";

} // namespace

TEST(SubdivScene, AdaptiveLevelHalvesTheLargestProjectedEdgeBelowTheTolerance) {
    // Orthographic, 4 world units over 100 rows: a pixel is 0.04, a cage edge of 2 is 50 px.
    // Halvings to reach <= 4 px: 50, 25, 12.5, 6.25, 3.125 -> level 4; to reach <= 1 px: 6.
    EXPECT_EQ(test::scene_desc(cube_scene("{adaptive: {pixel_tolerance: 4}}", k_ortho))
                  .shapes[0]
                  .subdivision->level,
              4);
    EXPECT_EQ(test::scene_desc(cube_scene("{adaptive: {pixel_tolerance: 1}}", k_ortho))
                  .shapes[0]
                  .subdivision->level,
              6);
    // Perspective, fov 90 from distance 10 to the edge midpoints nearest the camera (the front
    // face's edges, 9 away... every edge is measured from its midpoint): pixel = 2·d·1/100.
    // Edge (−1,−1,1)-(1,−1,1): midpoint (0, −1, 1), d = √82 -> 2 / 0.1811 = 11.04 px -> level 2
    // for 4 px (11.04 -> 5.52 -> 2.76).
    EXPECT_EQ(test::scene_desc(cube_scene("{adaptive: {pixel_tolerance: 4}}",
                                          "{fov: 90, position: [0, 0, 10], look_at: [0, 0, 0]}"))
                  .shapes[0]
                  .subdivision->level,
              2);
}

TEST(SubdivScene, AdaptiveDefinitionTakesItsNearestOrLargestPlacement) {
    const std::string yaml =
        "glint: 1\nimage: {resolution: [100, 100]}\ncamera: " + std::string(k_ortho) +
        "\ndefinitions:\n  blob:\n    type: mesh\n"
        "    vertices: [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],"
        "[-1,1,1]]\n"
        "    faces: [[0,3,2,1],[4,5,6,7],[0,1,5,4],[2,3,7,6],[1,2,6,5],[0,4,7,3]]\n"
        "    subdivision: {adaptive: {pixel_tolerance: 4}}\n"
        "shapes:\n  - {type: instance, of: blob}\n"
        "  - {type: instance, of: blob, transform: [{scale: 2}]}\n";
    // The doubled instance has 100 px edges: 100 -> 50 -> ... -> 3.125 is 5 halvings.
    EXPECT_EQ(test::scene_desc(yaml).definitions[0].shapes[0].subdivision->level, 5);
}

TEST(SubdivScene, SubdividedMeshRendersWithSmoothLimitNormals) {
    // The limit surface seen head-on by an orthographic camera: the centre pixel's shading
    // normal is the limit normal at the face centre, (0, 0, 1); a directional light along −z
    // gives k_dr·C·I = 1 there. The silhouette lies inside the cage (the limit shrinks).
    const std::string yaml = cube_scene("{level: 4}", k_ortho) +
                             "    material: m\nmaterials: {m: {type: hall, color: 1}}\n"
                             "lights: [{type: directional, direction: [0, 0, -1]}]\n";
    const Film f = test::render_film(yaml);
    EXPECT_NEAR(f.pixel(50, 50)[0], 1.0, 1e-3);
    EXPECT_NEAR(f.pixel(0, 50)[0], 0.0, 1e-7); // x = −1.98: outside the cage
    // Towards the silhouette the limit normal tilts and the shade falls smoothly: its second
    // differences along the row stay small (measured <= 0.011 up to x = 0.6; flat facets three
    // pixels wide would give jumps of the size of the slope there, 0.02 to 0.05).
    for (int c = 51; c <= 64; ++c) {
        const double second =
            f.pixel(c + 1, 50)[0] - 2.0 * f.pixel(c, 50)[0] + f.pixel(c - 1, 50)[0];
        EXPECT_LT(std::fabs(second), 0.012) << c;
    }
    EXPECT_LT(f.pixel(70, 50)[0], 0.95);
}

TEST(SubdivScene, FacesWithoutSubdivisionAreEarClippedPolygons) {
    // A concave L-shaped hexagon (area 3) and a triangle: 4 + 1 triangles covering area 3.5.
    const SceneDesc d = test::scene_desc(
        "glint: 1\nshapes:\n  - type: mesh\n"
        "    vertices: [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0], "
        "[3, 0, 0]]\n"
        "    faces: [[0, 1, 2, 3, 4, 5], [1, 6, 2]]\n");
    const ShapeDesc& s = d.shapes[0];
    EXPECT_FALSE(s.subdivision.has_value());
    ASSERT_EQ(s.indices.size(), 15u);
    double area = 0.0;
    for (std::size_t t = 0; t < s.indices.size(); t += 3) {
        const Vec3d a = s.vertices[s.indices[t]], b = s.vertices[s.indices[t + 1]],
                    c = s.vertices[s.indices[t + 2]];
        const double z = (b - a).cross(c - a).z;
        EXPECT_GT(z, 0.0); // the faces' counter-clockwise winding is kept
        area += z / 2.0;
    }
    EXPECT_NEAR(area, 3.5, 1e-12);
}
