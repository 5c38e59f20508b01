// Torus about the y axis, major radius R = r0, minor radius r = r1 (POV-Ray 3.7 manual §3.4.2.4
// "Torus"): (|q|² + R² − r²)² = 4R²(q_x² + q_z²).
//
// Precision (thin tori, grazing rays, far origins): the quartic in t of the textbook loses
// ~log2((|o|/r)⁴) bits to cancellation, and even a well-scaled quartic cannot tell the sign of
// (dist² − r²)·4R² below its rounding of ~ulp(R⁴), so it loses grazing crossings of thin tubes.
// So the quartic only says where to look, and the tube's own distance function decides:
//  1. the line is re-parameterised from its point p of closest approach to the centre with a unit
//     direction (the "move the origin near the primitive" of Wald, RTG II ch. 34, as Mitsuba does
//     for spheres): then p·d̂ = 0, the cubic term vanishes and every coefficient is bounded by the
//     torus' own size;
//  2. the turning points of that depressed quartic (quartic.h: roots of its derivative, isolated
//     between the closed-form roots of the second derivative) split the chord of the bounding
//     sphere into pieces with at most one crossing each, since the quartic factors as
//     (dist² − r²)((ρ + R)² + y² − r²) with a second factor > 0 for r < R;
//  3. in each piece whose ends differ in sign of g = dist − r (dist: distance to the tube's
//     centre circle, rounding ~ulp(R), not ulp(R⁴)), the crossing is found by safeguarded Newton
//     on g itself, to full double precision.
// tests/unit/solid_test.cpp measures the result against a long-double reference.
#include "quartic.h"
#include "solid_kinds.h"

#include <cmath>

namespace glint::solid_detail {

namespace {

// Distance from q to the centre circle of the tube (radius R in the xz plane), and its gradient.
double tube_distance(double big_r, const Vec3d& q, Vec3d* gradient) {
    const double rho = std::hypot(q.x, q.z);
    const Vec3d centre = rho > 0.0 ? Vec3d(q.x, 0.0, q.z) * (big_r / rho) : Vec3d(big_r, 0.0, 0.0);
    const Vec3d v = q - centre;
    const double dist = v.length();
    if (gradient) *gradient = dist > 0.0 ? v / dist : Vec3d(0.0, 1.0, 0.0);
    return dist;
}

} // namespace

void torus_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const double big_r = s.r0, r = s.r1;
    const double dlen = d.length();
    if (!(dlen > 0.0)) return;
    const Vec3d u = d / dlen;
    const double t0 = -o.dot(u); // closest approach, in units of length along u
    const Vec3d p = o + u * t0;
    const double p2 = p.dot(p);
    const double reach = big_r + r;
    if (p2 >= reach * reach) return; // the line misses the bounding sphere
    const double half_chord = std::sqrt((reach - std::sqrt(p2)) * (reach + std::sqrt(p2)));

    const double four_r2 = 4.0 * big_r * big_r;
    const double coeff_p = 2.0 * (p2 - big_r * big_r - r * r) + four_r2 * u.y * u.y;
    const double coeff_q = -2.0 * four_r2 * (p.x * u.x + p.z * u.z);

    // Every crossing lies on the chord of the bounding sphere; pad it by rounding.
    const double pad = 1e-12 * reach;
    const double lo = -half_chord - pad, hi = half_chord + pad;
    double turns[3];
    const int n_turns = depressed_quartic_turns(coeff_p, coeff_q, lo, hi, turns);
    auto g = [&](double sv, double& value, double& slope) {
        Vec3d grad;
        value = tube_distance(big_r, p + u * sv, &grad) - r;
        slope = grad.dot(u);
    };
    double roots[4];
    const int n = roots_between(g, turns, n_turns, lo, hi, roots);
    for (int i = 0; i < n; ++i) {
        Vec3d grad;
        tube_distance(big_r, p + u * roots[i], &grad);
        push(out, (t0 + roots[i]) / dlen, grad);
    }
}

bool torus_inside(const SolidShape& s, const Vec3d& p) {
    return tube_distance(s.r0, p, nullptr) < s.r1;
}

void torus_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    const double reach = s.r0 + s.r1;
    lo = Vec3d(-reach, -s.r1, -reach);
    hi = Vec3d(reach, s.r1, reach);
}

} // namespace glint::solid_detail
