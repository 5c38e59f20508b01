// Implicit polynomial solids f(p) < 0 (POV-Ray 3.7 manual §3.4.5.3.2–6: poly, cubic, quartic,
// quadric), in object space, on the solid contract of glint/geometry/solid.h.
//
// The ray is first re-parameterised from its point of closest approach p to the object-space
// origin, with a unit direction u (Wald, RTG II ch. 34, "move the origin near the primitive", as
// the torus and cone do): POV-Ray's polynomials are written about their origin, so for every
// line that comes near the surface the coefficients of g(s) = f(p + s u) stay of the size of the
// shape's own terms instead of |o|^n, and a far camera costs no precision.
//
// Quadric: g is a quadratic a s² + 2b s + c, solved by the stable formula of the sphere
// (quadratic.h); a = 0 (the line along an asymptotic direction: parallel to a cylinder's axis,
// a paraboloid's axis, a cone's generator) leaves the one root of 2b s + c = 0.
//
// Poly (order 3, 4): g's turning points (the roots of g′, found down the derivative sequence
// g′, g″, … as the torus' quartic.h does: Collins & Akritas's isolation by derivatives) split the
// line into pieces on which g is monotonic, so each holds at most one root; where the ends of a
// piece differ in sign, the root is found by safeguarded Newton (bisection whenever Newton leaves
// the bracket) on f evaluated at p + s u itself, the full polynomial with its analytic gradient,
// so a crossing lies exactly where the inside test f < 0 changes. The line is searched within
// Cauchy's classical bound on the roots of g, |s| < 1 + max_k |g_k / g_n|, capped at k_reach. A
// tangent (a double root without a sign change) is not a crossing.
//
// Normal: ∇f, outward since the inside is f < 0.
#include "glint/geometry/polynomial.h"
#include "quadratic.h"
#include "quartic.h"
#include "solid_kinds.h"
#include "univariate.h"

#include <algorithm>
#include <cmath>

namespace glint::solid_detail {

namespace {

// The farthest object-space distance along a line searched for roots (the validator's
// coordinate limit is 1e15).
constexpr double k_reach = 1e16;

struct Line {
    Vec3d p, u;
    double t0 = 0.0, dlen = 0.0; // t = (t0 + s) / dlen
};

bool shifted(const Vec3d& o, const Vec3d& d, Line& l) {
    l.dlen = d.length();
    if (!(l.dlen > 0.0)) return false;
    l.u = d / l.dlen;
    l.t0 = -o.dot(l.u);
    l.p = o + l.u * l.t0;
    return true;
}

void push_at(const SolidShape& s, const Line& l, double sv, CrossingList& out) {
    Vec3d grad;
    poly_value(*s.poly, l.p + l.u * sv, &grad);
    push(out, (l.t0 + sv) / l.dlen, grad);
}

} // namespace

void quadric_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    Line l;
    if (!shifted(o, d, l)) return;
    double g[3];
    poly_on_line(*s.poly, l.p, l.u, g);
    const double a = g[2], b = 0.5 * g[1], c = g[0];
    if (a == 0.0) {
        if (b != 0.0) push_at(s, l, -c / (2.0 * b), out);
        return;
    }
    double roots[2];
    const int n = stable_quadratic(a, b, c, b * b - a * c, roots);
    // A double root (Δ′ = 0) is a tangent: no crossing, as the poly solver has it.
    if (n == 2 && roots[0] == roots[1]) return;
    for (int i = 0; i < n; ++i) push_at(s, l, roots[i], out);
}

bool quadric_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi, bool* solid) {
    // f = xᵀM x + L·x + J with M the symmetric matrix of the second-order terms. When M is
    // definite (Sylvester's criterion: leading minors all > 0 for M or for −M) the surface is
    // the ellipsoid (x − c)ᵀM(x − c) = −k about the centre c = −M⁻¹L / 2, k = J + L·c / 2, whose
    // extent along axis i is √(−k (M⁻¹)_ii) (the support function of an ellipsoid, Boyd &
    // Vandenberghe, "Convex Optimization" §8.4.1).
    const std::vector<double>& q = s.poly->c; // x², xy, xz, x, y², yz, y, z², z, 1
    const double m[3][3] = {{q[0], 0.5 * q[1], 0.5 * q[2]},
                            {0.5 * q[1], q[4], 0.5 * q[5]},
                            {0.5 * q[2], 0.5 * q[5], q[7]}};
    const Vec3d lin(q[3], q[6], q[8]);
    const double m1 = m[0][0], m2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    const bool positive = m1 > 0.0 && m2 > 0.0 && det > 0.0;
    const bool negative = m1 < 0.0 && m2 > 0.0 && det < 0.0;
    if (solid) *solid = positive;
    if (!positive && !negative) return false;
    // M⁻¹ by the adjugate.
    double inv[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
            inv[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
        }
    Vec3d c;
    for (int i = 0; i < 3; ++i)
        c[i] = -0.5 * (inv[i][0] * lin.x + inv[i][1] * lin.y + inv[i][2] * lin.z);
    const double k = q[9] + 0.5 * lin.dot(c);
    for (int i = 0; i < 3; ++i) {
        // Padded by a relative 1e-9 for the rounding of the inverse (an empty surface, −k with
        // the wrong sign, gets a point).
        const double e =
            std::sqrt(std::max(0.0, -k * inv[i][i])) * (1.0 + 1e-9) + 1e-12 * std::fabs(c[i]);
        lo[i] = c[i] - e;
        hi[i] = c[i] + e;
    }
    return true;
}

void poly_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    Line l;
    if (!shifted(o, d, l)) return;
    double g[k_max_poly_order + 1] = {};
    poly_on_line(*s.poly, l.p, l.u, g);
    int n = s.poly->order;
    while (n > 0 && g[n] == 0.0) --n;
    if (n == 0) return;
    double reach = 0.0;
    for (int k = 0; k < n; ++k) reach = std::max(reach, std::fabs(g[k] / g[n]));
    reach = std::min(1.0 + reach, k_reach);
    double dg[k_max_poly_order] = {}, turns[k_max_poly_order + 2] = {};
    for (int k = 0; k < n; ++k) dg[k] = (k + 1) * g[k + 1];
    const int n_turns = univariate_roots(dg, n - 1, -reach, reach, turns);
    auto f = [&](double sv, double& v, double& dv) {
        Vec3d grad;
        v = poly_value(*s.poly, l.p + l.u * sv, &grad);
        dv = grad.dot(l.u);
    };
    double roots[k_max_poly_order + 2] = {};
    const int count = roots_between(f, turns, n_turns, -reach, reach, roots);
    for (int i = 0; i < count; ++i) push_at(s, l, roots[i], out);
}

bool poly_inside(const SolidShape& s, const Vec3d& p) {
    return poly_value(*s.poly, p, nullptr) < 0.0;
}

} // namespace glint::solid_detail
