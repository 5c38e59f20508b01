#pragma once
// A closed triangle mesh as a CSG leaf: POV-Ray 3.7's `mesh { … inside_vector V }` (reference
// manual §3.4.2.2.3 "Mesh": a mesh with an inside_vector is a solid; a point is inside when a ray
// from it along V crosses the mesh an odd number of times). Along a CSG ray the same parity rule
// gives the leaf's interval list: of all the crossings of the whole line, sorted by t, the
// first enters, the second leaves, and so on (Roth 1982 §3 classifies with such lists), so the
// triangles' winding does not matter.
//
// Finding every triangle a line meets needs a BVH, which Embree builds (src/accel/, where every
// rtc call lives): the commit stage gives each mesh leaf a TriangleLineQuery before the first
// ray (SolidShape::mesh_query). Embree decides in float, so which triangles the line crosses is
// decided again here, in double, for the triangles it names and their neighbours, with edge
// tests that agree between the two triangles of every edge (solid_mesh.cpp): the parity is
// exact, and each crossing's t comes from the triangle's plane in double, as exact as the other
// solids'.
#include "glint/core/math.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace glint {

struct SolidShape;
struct SolidCrossing;

// Names every triangle the segment o + s·d, s ∈ [0, s_max] (object space) meets or passes
// within the query's rounding of; unsorted, possibly with repeats. Safe to call from many
// threads at once.
class TriangleLineQuery {
  public:
    virtual ~TriangleLineQuery() = default;
    virtual void triangles_met(const Vec3d& o, const Vec3d& d, double s_max,
                               std::vector<std::uint32_t>& out) const = 0;
};

struct MeshSolid {
    std::vector<Vec3d> vertices;        // object space
    std::vector<std::uint32_t> indices; // three per triangle
    Vec3d inside_vector{0.0, 0.0, 1.0}; // the point query's ray direction (not zero)
    Vec3d lower{0.0}, upper{0.0};       // object-space box of the vertices
    // Every vertex's representative of its position, and the triangles around each
    // representative (around[around_first[c], around_first[c + 1])), for the neighbours of a
    // triangle Embree names (solid_mesh.cpp).
    std::vector<std::uint32_t> welded, around_first, around;
};

// Each vertex's representative among the vertices at its exact position (POV-Ray's triangles,
// and many exports, repeat a shared corner rather than index it): the lowest index there.
std::vector<std::uint32_t> weld_by_position(const std::vector<Vec3d>& vertices);

// An edge (between distinct positions, as representatives) that an odd number of triangles
// share, the first in (from, to) order; none for a closed mesh.
struct OpenEdge {
    std::uint32_t from, to;
    std::size_t triangles;
};
std::optional<OpenEdge> find_open_edge(const std::vector<Vec3d>& vertices,
                                       const std::vector<std::uint32_t>& indices);

// The mesh of `vertices` and `indices` with its box computed; no query yet.
std::shared_ptr<MeshSolid> make_mesh_solid(std::vector<Vec3d> vertices,
                                           std::vector<std::uint32_t> indices,
                                           const Vec3d& inside_vector);

// Every crossing of the render-space line o + t·d with the mesh leaf `shape` (kind mesh), sorted,
// normals render-space and unit, oriented by parity (the first against d). A line through a
// shared edge or vertex is one crossing, not two; a line touching the surface at an edge from
// outside (a silhouette) none, or two at the same t. Without a query the mesh has no crossings.
void mesh_solid_crossings(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                          std::vector<SolidCrossing>& out);

// The parity rule at a render-space point, along the inside_vector.
bool mesh_solid_inside(const SolidShape& shape, const Vec3d& p);

} // namespace glint
