// Sphere and plane in the solid form (CSG leaves; the sphere/plane fast paths of analytic.cpp
// stay as they are for plain scenes).
#include "quadratic.h"
#include "solid_kinds.h"

#include <cmath>

namespace glint::solid_detail {

// Both roots of |o + t·d − c|² = r² with the perpendicular-distance discriminant and the stable
// root of Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller 2019) and c = (|f|−r)(|f|+r)
// (numerics.md §1), as intersect_sphere computes them.
void sphere_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const Vec3d f = o - s.a;
    const double a = d.dot(d);
    if (!(a > 0.0)) return;
    const double b_half = f.dot(d);
    const Vec3d perpendicular = f - d * (b_half / a);
    const double l = perpendicular.length();
    const double disc = (s.r0 - l) * (s.r0 + l);
    if (disc < 0.0 || (s.r1 > 0.0 && disc <= s.r1)) return; // r1: graze tolerance (solid.h)
    const double flen = f.length();
    const double c = (flen - s.r0) * (flen + s.r0);
    // q = 0: the line through the centre with the origin on it (a = 0 is handled above).
    double roots[2];
    const int n = stable_quadratic(a, b_half, c, a * disc, roots);
    for (int i = 0; i < n; ++i) push(out, roots[i], (o + d * roots[i] - s.a) / s.r0);
}

bool sphere_inside(const SolidShape& s, const Vec3d& p) {
    return (p - s.a).length() < s.r0;
}

void sphere_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    lo = s.a - Vec3d(s.r0);
    hi = s.a + Vec3d(s.r0);
}

// The half-space a·p ≤ r0: one crossing where the line meets its boundary plane.
void plane_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const double denom = s.a.dot(d);
    if (denom == 0.0) return; // parallel: the line never crosses the boundary
    push(out, (s.r0 - s.a.dot(o)) / denom, s.a);
}

bool plane_inside(const SolidShape& s, const Vec3d& p) {
    return s.a.dot(p) < s.r0;
}

} // namespace glint::solid_detail
