// Disc: the annulus r1 ≤ |p − a| ≤ r0 of the plane through a with unit normal b (POV-Ray 3.7
// manual §3.4.2.1 "Disc"; r1 = 0 is a full disc). Its inside is the half-space below it,
// (p − a)·b < 0, as POV-Ray's, so the normal points along b.
#include "solid_kinds.h"

#include <cmath>

namespace glint::solid_detail {

void disc_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const double denom = s.b.dot(d);
    if (denom == 0.0) return;
    const double t = (s.a - o).dot(s.b) / denom;
    Vec3d q = o + d * t - s.a;
    q -= s.b * s.b.dot(q); // back onto the plane: removes the error growing with t
    const double r2 = q.dot(q);
    if (r2 <= s.r0 * s.r0 && r2 >= s.r1 * s.r1) push(out, t, s.b);
}

bool disc_inside(const SolidShape& s, const Vec3d& p) {
    return (p - s.a).dot(s.b) < 0.0;
}

void disc_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    for (int i = 0; i < 3; ++i) {
        const double e = s.r0 * std::sqrt(std::max(0.0, 1.0 - s.b[i] * s.b[i]));
        lo[i] = s.a[i] - e;
        hi[i] = s.a[i] + e;
    }
}

} // namespace glint::solid_detail
