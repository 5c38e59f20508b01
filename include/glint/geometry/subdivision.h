#pragma once
// Subdivision surfaces through OpenSubdiv's Far layer: a polygon cage with creases and corners
// becomes triangles on the limit surface (Catmull & Clark 1978; Loop 1987; sharp and semi-sharp
// creases after DeRose, Kass & Truong, SIGGRAPH 1998). OpenSubdiv does the refinement; this file
// only describes the cage, validates it and turns the refined faces into triangles.
#include "glint/core/error.h"
#include "glint/core/math.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace glint {

enum class SubdivisionScheme { catmull_clark, loop };

// OpenSubdiv's Sdc::Options::VtxBoundaryInterpolation.
enum class SubdivisionBoundary { none, edge_only, edge_and_corner };

// Sharpness as OpenSubdiv reads it: 0 smooth, >= 10 infinitely sharp, semi-sharp in between.
inline constexpr double k_max_sharpness = 10.0;
// Uniform refinement beyond this is refused (a cube at level 8 is already 1.5 M triangles).
inline constexpr int k_max_subdivision_level = 8;
// README "Limits": refined triangles beyond this, per mesh and in all the scene's subdivided
// meshes together, are refused at validation, before anything is refined. Refinement, the
// refined mesh and its Embree copy peak at about 225 bytes a triangle (a cube at level 8,
// 786,432 triangles: 189 MB maximum RSS for the whole render), so 5 M triangles is about 1.1 GB;
// the former 50 M passed validation and then ran out of memory.
inline constexpr std::uint64_t k_max_subdivision_triangles = 5'000'000;

struct SubdivisionCrease {
    std::uint32_t a = 0, b = 0; // cage vertex indices of the edge
    double sharpness = 0.0;
};

struct SubdivisionCorner {
    std::uint32_t vertex = 0;
    double sharpness = 0.0;
};

struct SubdivisionDesc {
    SubdivisionScheme scheme = SubdivisionScheme::catmull_clark;
    int level = 0; // uniform refinement level (for adaptive ones, the level chosen at validation)
    // Adaptive: refine until the cage's largest projected edge, halved once per level, is below
    // this many pixels (0 = fixed `level`).
    double pixel_tolerance = 0.0;
    SubdivisionBoundary boundary = SubdivisionBoundary::edge_and_corner;
    std::vector<std::uint32_t> face_sizes;   // vertices per cage face
    std::vector<std::uint32_t> face_indices; // the faces' vertex indices, face after face
    std::vector<SubdivisionCrease> creases;
    std::vector<SubdivisionCorner> corners;
    SourceLoc loc;       // of the `subdivision` value, for errors found after validation
    std::string subject; // e.g. `shapes[0] key "subdivision"`
};

// Triangles a uniform refinement to `level` yields: Loop quarters every triangle per level;
// Catmull–Clark turns an n-gon into n quads at level 1 and quarters quads after that; every quad
// is output as two triangles (an n-gon at level 0 as n − 2).
std::uint64_t subdivided_triangle_count(const SubdivisionDesc& desc, int level);

// Problems of the cage as OpenSubdiv sees it: Far errors while building the topology (reported
// through Far's error callback), non-manifold edges and vertices. Empty when the cage is usable.
std::vector<std::string> check_subdivision_cage(std::size_t vertex_count,
                                                const SubdivisionDesc& desc);

struct SubdividedMesh {
    std::vector<Vec3d> positions;       // on the limit surface
    std::vector<Vec3d> normals;         // unit limit normals (cross product of the limit tangents)
    std::vector<double> uvs;            // two per vertex, when the cage has uvs
    std::vector<std::uint32_t> indices; // three per triangle
    // The refined control points of the last level, before projection to the limit (only with
    // SubdivideOptions::keep_control_points): what the limit positions converge from.
    std::vector<Vec3d> control_points;
    // The last level's edges as vertex pairs, in OpenSubdiv's edge order (only with
    // keep_control_points). Uniform refinement numbers the next level's vertices children of
    // vertices first, then of faces, then of edges, each in this level's order: the bench uses
    // that to find the limit point a triangle edge's midpoint approximates.
    std::vector<std::uint32_t> edges;
    std::size_t face_count = 0; // faces of the last level (before splitting quads)
};

struct SubdivideOptions {
    bool keep_control_points = false;
};

// Refines `vertices` (and `uvs`, two per vertex, or empty) uniformly to desc.level. The cage
// must have passed check_subdivision_cage; a Far error here throws Error(scene) at desc.loc.
SubdividedMesh subdivide(const std::vector<Vec3d>& vertices, const std::vector<double>& uvs,
                         const SubdivisionDesc& desc, const SubdivideOptions& options = {});

} // namespace glint
