#pragma once
// Planar n-gons, convex or concave, become triangles by ear clipping (Eberly, "Triangulation by
// Ear Clipping", 2002) in the polygon's dominant projection plane.
#include "glint/core/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

struct Triangulation {
    std::vector<std::uint32_t> indices; // three per triangle, into the polygon's vertices
    std::string problem;                // non-empty when the polygon cannot be triangulated
};

// Newell's method: the area-weighted normal of a (possibly concave) polygon; its length is
// twice the area.
Vec3d newell_normal(const std::vector<Vec3d>& vertices);

// Fails (problem set) for fewer than 3 vertices, zero area, a vertex repeating the one before
// it, non-planar or self-intersecting outlines. The triangles keep the polygon's winding.
Triangulation triangulate_polygon(const std::vector<Vec3d>& vertices);

} // namespace glint
