// Speed/accuracy trade of uniform Catmull–Clark refinement (docs/subdivision.md): for the cube
// [-1, 1]³ at levels 0..5, the rendered surface's distance from the limit surface (world units
// and pixels at a fixed camera), triangles, bytes of the refined mesh, refinement time.
//
// Error measure: the rendered mesh is flat triangles between limit points. Its worst points are
// the middles of its edges and of its quad diagonals; the limit surface point they approximate
// is the limit of the vertex the next level inserts there (uniform refinement numbers level
// n + 1 as children of vertices, then of faces, then of edges, each in level-n order). The
// maximum of those distances is the chordal error. Also printed: the distance of the refined
// control points from their limit points (what the limit projection removes).
//
// Usage: bench_subdiv [max_level=5] — prints a markdown table.
#include "glint/geometry/subdivision.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

using namespace glint;

namespace {

const std::vector<Vec3d> k_cube = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

SubdivisionDesc cube(int level) {
    SubdivisionDesc d;
    d.level = level;
    d.face_sizes = {4, 4, 4, 4, 4, 4};
    d.face_indices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
    return d;
}

// The bench camera: perspective, fov 40°, 640 × 480, at (0, 0, 6) looking at the origin.
const Vec3d k_camera(0.0, 0.0, 6.0);
constexpr double k_fov_degrees = 40.0;
constexpr int k_rows = 480;

double pixels(double world_error, const Vec3d& at) {
    const double pixel =
        2.0 * (at - k_camera).length() * std::tan(radians(k_fov_degrees) / 2.0) / k_rows;
    return world_error / pixel;
}

struct MaxError {
    double world = 0.0, pixels = 0.0;
    std::vector<double> all;
    void add(double e, const Vec3d& at) {
        world = std::max(world, e);
        pixels = std::max(pixels, ::pixels(e, at));
        all.push_back(e);
    }
};

// Chordal error of `coarse` (level n, quads split into triangles 2f, 2f + 1 along (v0, v2))
// against the limit points of `fine` (level n + 1).
MaxError chordal_error(const SubdividedMesh& coarse, const SubdividedMesh& fine) {
    MaxError e;
    const std::size_t nv = coarse.positions.size(), nf = coarse.face_count;
    for (std::size_t f = 0; f < nf; ++f) {
        const Vec3d& a = coarse.positions[coarse.indices[6 * f]];
        const Vec3d& c = coarse.positions[coarse.indices[6 * f + 2]];
        const Vec3d mid = (a + c) * 0.5; // the diagonal's middle
        e.add((mid - fine.positions[nv + f]).length(), mid);
    }
    for (std::size_t k = 0; k < coarse.edges.size() / 2; ++k) {
        const Vec3d mid =
            (coarse.positions[coarse.edges[2 * k]] + coarse.positions[coarse.edges[2 * k + 1]]) *
            0.5;
        e.add((mid - fine.positions[nv + nf + k]).length(), mid);
    }
    return e;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    const int max_level = argc > 1 ? std::atoi(argv[1]) : 5;
    SubdivideOptions keep;
    keep.keep_control_points = true;
    std::printf("| level | triangles | vertices | mesh bytes | refine ms (median of 5) | "
                "control point to limit (world) | chordal error, max (world) | chordal error, max "
                "(pixels) | chordal error, median (world) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (int level = 0; level <= max_level; ++level) {
        std::vector<double> ms;
        SubdividedMesh mesh;
        for (int run = 0; run < 5; ++run) {
            const auto t0 = std::chrono::steady_clock::now();
            mesh = subdivide(k_cube, {}, cube(level));
            const auto t1 = std::chrono::steady_clock::now();
            ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
        const SubdividedMesh coarse = subdivide(k_cube, {}, cube(level), keep);
        const SubdividedMesh fine = subdivide(k_cube, {}, cube(level + 1));
        const MaxError chordal = chordal_error(coarse, fine);
        double control = 0.0;
        for (std::size_t i = 0; i < coarse.positions.size(); ++i)
            control = std::max(control, (coarse.control_points[i] - coarse.positions[i]).length());
        // As the renderer keeps it (MeshRecord): float positions and normals, uint32 indices.
        const std::size_t bytes =
            mesh.positions.size() * 2 * 3 * sizeof(float) + mesh.indices.size() * sizeof(unsigned);
        std::printf("| %d | %zu | %zu | %zu | %.3f | %.3g | %.3g | %.3g | %.3g |\n", level,
                    mesh.indices.size() / 3, mesh.positions.size(), bytes, median(ms), control,
                    chordal.world, chordal.pixels, median(chordal.all));
    }
    return 0;
}
