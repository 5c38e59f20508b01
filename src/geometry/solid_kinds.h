#pragma once
// Per-kind object-space halves of the solid contract (glint/geometry/solid.h). solid.cpp carries
// rays into object space, calls these, and carries normals back. Every function here works on the
// whole line o + t·d (t ∈ ℝ); normals are object-space, outward, not necessarily unit.
#include "glint/geometry/solid.h"

namespace glint::solid_detail {

// Appends a crossing; the caller sorts.
inline void push(CrossingList& out, double t, const Vec3d& normal) {
    if (out.count < k_max_crossings) out.at[out.count++] = SolidCrossing{t, normal};
}

void sphere_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool sphere_inside(const SolidShape& s, const Vec3d& p);
void sphere_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

void plane_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool plane_inside(const SolidShape& s, const Vec3d& p);

void box_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool box_inside(const SolidShape& s, const Vec3d& p);
void box_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

// Cylinder and cone share the capped-quadric code (a cylinder is the cone with equal radii).
void cone_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool cone_inside(const SolidShape& s, const Vec3d& p);
void cone_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

void disc_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool disc_inside(const SolidShape& s, const Vec3d& p);
void disc_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

void torus_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool torus_inside(const SolidShape& s, const Vec3d& p);
void torus_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

void glyph_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool glyph_inside(const SolidShape& s, const Vec3d& p);
void glyph_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

// Implicit polynomial solids f < 0 (glint/geometry/polynomial.h): the quadric by the stable
// quadratic, polys of order 3 and 4 by root isolation (solid_poly.cpp). quadric_bounds is false
// when the surface is unbounded (lo, hi untouched); `solid`: the inside f < 0 is bounded too.
void quadric_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool quadric_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi, bool* solid);
void poly_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool poly_inside(const SolidShape& s, const Vec3d& p);

// The superquadric ellipsoid (solid_superellipsoid.cpp).
void superellipsoid_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d,
                              CrossingList& out);
bool superellipsoid_inside(const SolidShape& s, const Vec3d& p);
void superellipsoid_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

// The lathe (solid_lathe.cpp).
void lathe_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out);
bool lathe_inside(const SolidShape& s, const Vec3d& p);
void lathe_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi);

} // namespace glint::solid_detail
