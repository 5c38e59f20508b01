#pragma once
// The stable roots of a t² + 2b t + c = 0 (Press et al., Numerical Recipes §5.6):
// q = −(b + sign(b)√Δ′), t = {c/q, q/a}, which never subtracts nearly equal numbers. The reduced
// discriminant Δ′ = b² − a c (`delta`) is the caller's, so that each shape computes it in the form
// that keeps its precision (the sphere from the perpendicular distance, Ray Tracing Gems ch. 7).
#include <cmath>

namespace glint::solid_detail {

// Writes the roots (not sorted) and returns how many: 0 when Δ′ < 0 or q = 0 (a line through
// the origin tangent to the surface: no proper crossing), else 2.
inline int stable_quadratic(double a, double b, double c, double delta, double roots[2]) {
    if (!(delta >= 0.0)) return 0;
    const double q = -(b + std::copysign(std::sqrt(delta), b));
    if (q == 0.0) return 0;
    roots[0] = c / q;
    roots[1] = q / a;
    return 2;
}

} // namespace glint::solid_detail
