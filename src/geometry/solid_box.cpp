// Axis-aligned box [a, b] in object space by the slab method (Kay & Kajiya, "Ray Tracing Complex
// Scenes", SIGGRAPH 1986; the IEEE-robust form of Williams, Barrus, Morley, Shirley, "An
// Efficient and Robust Ray-Box Intersection Algorithm", JGT 10(1), 2005). A rotated or sheared
// box is this box under its transform (solid.cpp).
#include "solid_kinds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::solid_detail {

void box_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    double t_in = -std::numeric_limits<double>::infinity();
    double t_out = std::numeric_limits<double>::infinity();
    int in_axis = -1, out_axis = -1;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            // Parallel to the slab: the whole line is inside it or outside it. Testing this
            // explicitly avoids 0·∞ = NaN when the origin lies on a face (Williams et al. §3).
            if (o[k] < s.a[k] || o[k] > s.b[k]) return;
            continue;
        }
        const double inv = 1.0 / d[k];
        double t0 = (s.a[k] - o[k]) * inv;
        double t1 = (s.b[k] - o[k]) * inv;
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > t_in) {
            t_in = t0;
            in_axis = k;
        }
        if (t1 < t_out) {
            t_out = t1;
            out_axis = k;
        }
    }
    // An empty or single-point interval (the line touching an edge or corner) is no crossing.
    // Each slab distance (a - o)·(1/d) carries at most 3 rounding errors (subtraction,
    // reciprocal, product: |δt| ≤ 3u|t| to first order, Higham, "Accuracy and Stability of
    // Numerical Algorithms", 2nd ed., §2.2), so an interval no longer than both ends' bounds
    // together cannot be told from a touch. A ray aimed exactly at an edge then misses the box
    // whatever the rounding, as in POV-Ray (measured: a box whose bottom edge a camera ray meets
    // exactly is not hit; the same box lowered by 1e-12 is).
    constexpr double u = std::numeric_limits<double>::epsilon() / 2.0;
    if (in_axis < 0 || !(t_out - t_in > 6.0 * u * std::max(std::fabs(t_in), std::fabs(t_out))))
        return;
    Vec3d n_in(0.0), n_out(0.0);
    n_in[in_axis] = d[in_axis] > 0.0 ? -1.0 : 1.0; // entering through the face d points into
    n_out[out_axis] = d[out_axis] > 0.0 ? 1.0 : -1.0;
    push(out, t_in, n_in);
    push(out, t_out, n_out);
}

bool box_inside(const SolidShape& s, const Vec3d& p) {
    for (int k = 0; k < 3; ++k)
        if (!(p[k] > s.a[k] && p[k] < s.b[k])) return false;
    return true;
}

void box_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    lo = s.a;
    hi = s.b;
}

} // namespace glint::solid_detail
