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

// An outline with holes (POV-Ray's polygon with sub-polygons inside it, whose even-odd rule,
// reference manual §3.4.5.2.5, leaves holes where two overlap). The holes are bridged into the
// outline (Eberly 2002, §5 "Polygons with holes": each hole, the one reaching farthest in +x
// first, is joined at its rightmost vertex to a vertex of the outline it can see) and the
// result ear-clipped. Indices are into the outline's vertices followed by each hole's, in order.
// Fails (problem set, naming the hole) for a hole that is not simple, not in the outline's
// plane, not strictly inside the outline, or that touches, crosses or contains another hole.
Triangulation triangulate_polygon(const std::vector<Vec3d>& outline,
                                  const std::vector<std::vector<Vec3d>>& holes);

// POV-Ray's polygon of sub-polygons (reference manual §3.4.5.2.5: "In places where an even number
// of polygons overlaps a hole appears") as outlines with their holes: a loop inside an even
// number of others is an outline, one inside an odd number a hole of the loop right around it.
// Loops must be coplanar and apart (touching allowed) or nested without touching; `problem`
// names two that cross, or touch while one is inside the other.
struct PolygonRegion {
    std::vector<Vec3d> outline;
    std::vector<std::vector<Vec3d>> holes;
};
std::vector<PolygonRegion> even_odd_regions(const std::vector<std::vector<Vec3d>>& loops,
                                            std::string& problem);

} // namespace glint
