#pragma once
// The bounding box of a convex polyhedron given by half-spaces: what a CSG intersection of planes
// (shapes2.inc's Tetrahedron … Icosahedron, a box cut by a plane) occupies. Without it such an
// object has the unbounded box of its planes, and every ray of the scene runs its full CSG
// classification (issue 15: incdemo/shapes2.pov, 22 times POV-Ray's trace time).
#include "glint/core/math.h"

#include <vector>

namespace glint {

// The closed half-space n·p ≤ c (render space; n need not be unit).
struct HalfSpace {
    Vec3d n{0.0};
    double c = 0.0;
};

// At most this many half-spaces are used (vertex enumeration is cubic in their number); with
// more, tighten_box_by_half_spaces leaves the box as it is.
inline constexpr std::size_t k_max_bounding_half_spaces = 64;

// Shrinks [lower, upper] (components may be ±infinity) to a box that still holds
// {p : n_j·p ≤ c_j for all j} ∩ [lower, upper], by enumerating the polyhedron's vertices (every
// three independent planes among the half-spaces and the box's finite faces, kept when they
// satisfy all the others; O'Rourke, "Computational Geometry in C", 2nd ed., §7.2 on vertex
// enumeration). The result is padded by the rounding error of each vertex, so it never cuts the
// solid. Leaves the box unchanged when the polyhedron is unbounded within it, when no vertex is
// found, or past k_max_bounding_half_spaces. Returns true when it changed the box.
bool tighten_box_by_half_spaces(const std::vector<HalfSpace>& half_spaces, Vec3d& lower,
                                Vec3d& upper);

} // namespace glint
