// Superquadric ellipsoid (POV-Ray 3.7 manual §3.4.5.1.14 "Superquadric Ellipsoid"; Barr,
// "Superquadrics and Angle-Preserving Transformations", IEEE CG&A 1(1), 1981): with the
// east-west exponent e = r0 and the north-south exponent n = r1,
//   (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1,
// inside the box [−1, 1]³; e = n = 1 is the unit sphere, small e and n approach the box.
//
// The implicit function as written spans hundreds of orders of magnitude for small exponents
// (|x|^20 for e = 0.1), so the root search runs on its radial gauge instead:
//   G(p) = ((|x|^(2/e) + |y|^(2/e))^(e/2) ^ (2/n) + |z|^(2/n))^(n/2),
// homogeneous of degree 1 (G(s·p) = s·G(p)), so G − 1 changes like a distance near the surface;
// each power sum is computed as m·(1 + (small/m)^k)^(1/k) with m the larger term, which neither
// overflows nor underflows. The search: the line is clipped to the box (outside it G > 1), the
// chord is cut into pieces, and every piece whose ends differ in sign of G − 1 is narrowed by the
// Illinois variant of regula falsi (Dowell & Jarratt, BIT 11, 1971) until the bracket is below
// 1e−12 of the chord. For e, n ≤ 2 the solid is convex, G (a gauge of a convex set) is convex along
// the line, and a ray meets it at most twice: the minimum of G on the chord (golden-section search)
// separates the two crossings, so none is missed however short the chord. Pinched shapes (e or n
// above 2) rely on the samples: a chord through a cusp shorter than a piece can be missed. Normals
// come from the analytic gradient.
#include "solid_kinds.h"

#include <algorithm>
#include <cmath>

namespace glint::solid_detail {

namespace {

constexpr int k_steps = 64; // pieces of the chord for pinched shapes
constexpr double k_margin = 1e-6;

// (a^k + b^k)^(1/k) for a, b ≥ 0, k > 0, without overflow or underflow.
double power_sum(double a, double b, double k) {
    const double m = std::max(a, b), s = std::min(a, b);
    if (m == 0.0) return 0.0;
    return m * std::pow(1.0 + std::pow(s / m, k), 1.0 / k);
}

// The gauge G (above): 1 on the surface, below 1 inside.
double gauge(double e, double n, const Vec3d& p) {
    const double xy = power_sum(std::fabs(p.x), std::fabs(p.y), 2.0 / e);
    return power_sum(xy, std::fabs(p.z), 2.0 / n);
}

// ∇ of (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) at a point on the surface, up to the factor
// 2/n: its x part is s·wx/x with s = (xy term)^(2/n) and wx = |x|^(2/e)/(|x|^(2/e) + |y|^(2/e)),
// the share of x in the xy sum (written so for the same range reasons as the gauge).
Vec3d gradient(double e, double n, const Vec3d& p) {
    const double ax = std::fabs(p.x), ay = std::fabs(p.y), az = std::fabs(p.z);
    const double xy = power_sum(ax, ay, 2.0 / e);
    const double s = xy > 0.0 ? std::pow(xy, 2.0 / n) : 0.0;
    auto share = [&](double a, double b) { // a^(2/e) / (a^(2/e) + b^(2/e))
        if (a == 0.0) return 0.0;
        if (b == 0.0) return 1.0;
        return 1.0 / (1.0 + std::pow(b / a, 2.0 / e));
    };
    Vec3d g(0.0);
    if (p.x != 0.0) g.x = s * share(ax, ay) / p.x;
    if (p.y != 0.0) g.y = s * share(ay, ax) / p.y;
    if (p.z != 0.0) g.z = std::pow(az, 2.0 / n) / p.z;
    // Cusps (e or n above 2, on an axis plane) make a part infinite: keep its direction.
    const double big = std::max({std::fabs(g.x), std::fabs(g.y), std::fabs(g.z)});
    if (!std::isfinite(big)) {
        for (int k = 0; k < 3; ++k) g[k] = std::isinf(g[k]) ? (g[k] > 0 ? 1.0 : -1.0) : 0.0;
    } else if (big == 0.0) {
        g = p; // only at the origin, never on the surface
    }
    return g;
}

} // namespace

void superellipsoid_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d,
                              CrossingList& out) {
    const double e = s.r0, n = s.r1;
    // Clip the line to the box [−1, 1]³ grown by k_margin (slabs): outside [−1, 1]³ G > 1,
    // and the margin keeps the chord's ends outside after rounding (for small exponents the
    // surface lies within 1e−8 of the box's faces, closer than the clipped point's rounding).
    double t0 = -INFINITY, t1 = INFINITY;
    constexpr double w = 1.0 + k_margin;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            if (std::fabs(o[k]) > w) return;
            continue;
        }
        double a = (-w - o[k]) / d[k], b = (w - o[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (!(t0 < t1)) return;
    auto f = [&](double t) { return gauge(e, n, o + d * t) - 1.0; };
    const double tol = 1e-12 * (t1 - t0);
    auto refine = [&](double a, double fa, double b, double fb) {
        // Illinois: regula falsi that halves the stale end's value when one end repeats.
        int side = 0;
        for (int i = 0; i < 200 && b - a > tol; ++i) {
            double c = (a * fb - b * fa) / (fb - fa);
            if (!(c > a && c < b)) c = 0.5 * (a + b);
            const double fc = f(c);
            if (fc == 0.0) return c;
            if ((fc < 0.0) == (fa < 0.0)) {
                a = c;
                fa = fc;
                if (side == -1) fb *= 0.5;
                side = -1;
            } else {
                b = c;
                fb = fc;
                if (side == 1) fa *= 0.5;
                side = 1;
            }
        }
        return 0.5 * (a + b);
    };
    auto emit = [&](double t) { push(out, t, gradient(e, n, o + d * t)); };
    auto bracket = [&](double a, double fa, double b, double fb) {
        if ((fa < 0.0) != (fb < 0.0)) emit(refine(a, fa, b, fb));
    };
    // The smallest G − 1 on [lo, hi] by golden-section search, stopped as soon as a point inside
    // turns up; with its position in `at`.
    auto minimum = [&](double lo, double hi, double& at) {
        constexpr double g = 0.6180339887498949;
        double c1 = hi - g * (hi - lo), c2 = lo + g * (hi - lo);
        double f1 = f(c1), f2 = f(c2);
        for (int k = 0; k < 80 && std::min(f1, f2) >= 0.0 && hi - lo > tol; ++k) {
            if (f1 < f2) {
                hi = c2;
                c2 = c1;
                f2 = f1;
                c1 = hi - g * (hi - lo);
                f1 = f(c1);
            } else {
                lo = c1;
                c1 = c2;
                f1 = f2;
                c2 = lo + g * (hi - lo);
                f2 = f(c2);
            }
        }
        at = f1 < f2 ? c1 : c2;
        return std::min(f1, f2);
    };
    if (e <= 2.0 && n <= 2.0) {
        // Convex: G is convex along the line, so its minimum on the chord splits it into one
        // piece that enters and one that leaves; no minimum below 1, no crossing.
        double m;
        const double fm = minimum(t0, t1, m);
        if (!(fm < 0.0)) return;
        bracket(t0, f(t0), m, fm);
        bracket(m, fm, t1, f(t1));
        return;
    }
    // Pinched (e or n above 2): sign changes between k_steps samples, and in a piece outside
    // at both ends but near the surface at one of them (G − 1 below 8 times the piece's length:
    // a grazing ray past a sharp edge, where chords are short over a wide band of rays) the
    // minimum between, as in the convex case.
    const double dlen = d.length();
    double a = t0, fa = f(t0);
    for (int i = 1; i <= k_steps; ++i) {
        const double b = i == k_steps ? t1 : t0 + (t1 - t0) * i / k_steps;
        const double fb = f(b);
        double m;
        if (fa >= 0.0 && fb >= 0.0 && std::min(fa, fb) < 8.0 * (b - a) * dlen) {
            const double fm = minimum(a, b, m);
            if (fm < 0.0) {
                bracket(a, fa, m, fm);
                bracket(m, fm, b, fb);
            }
        } else {
            bracket(a, fa, b, fb);
        }
        a = b;
        fa = fb;
    }
}

bool superellipsoid_inside(const SolidShape& s, const Vec3d& p) {
    return std::fabs(p.x) < 1.0 && std::fabs(p.y) < 1.0 && std::fabs(p.z) < 1.0 &&
           gauge(s.r0, s.r1, p) < 1.0;
}

void superellipsoid_bounds(const SolidShape&, Vec3d& lo, Vec3d& hi) {
    lo = Vec3d(-1.0 - k_margin);
    hi = Vec3d(1.0 + k_margin);
}

} // namespace glint::solid_detail
