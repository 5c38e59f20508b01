#pragma once
// Implicit polynomial surfaces f(x, y, z) = 0 of total degree `order` (POV-Ray 3.7 manual
// §3.4.5.3 "Poly", "Quartic", §3.4.5.3.6 "Quadric"); the solid is f < 0. The coefficients are
// kept in POV-Ray's order, the manual's table of terms: the monomials x^i y^j z^k, i + j + k ≤ n,
// by descending i, then descending j, then descending k (order 2: x², xy, xz, x, y², yz, y, z²,
// z, 1), so a scene's list is stored as written and exported back unchanged.
#include "glint/core/math.h"

#include <vector>

namespace glint {

// The highest order glint solves (the univariate polynomial along a ray has at most this degree).
inline constexpr int k_max_poly_order = 4;

// (n + 1)(n + 2)(n + 3) / 6 terms (manual §3.4.5.3.2).
constexpr int poly_term_count(int order) {
    return (order + 1) * (order + 2) * (order + 3) / 6;
}

struct Polynomial3 {
    int order = 2;
    std::vector<double> c; // poly_term_count(order) coefficients, POV-Ray's order
};

// f(p), and ∇f(p) when `gradient` is given.
double poly_value(const Polynomial3& f, const Vec3d& p, Vec3d* gradient);

// The coefficients of g(s) = f(o + s·d), s ∈ ℝ: out[k] multiplies s^k, k = 0 … order.
void poly_on_line(const Polynomial3& f, const Vec3d& o, const Vec3d& d, double* out);

} // namespace glint
