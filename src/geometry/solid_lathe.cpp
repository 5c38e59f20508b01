// The lathe (glint/geometry/lathe.h) on the solid contract of glint/geometry/solid.h, in object
// space: the curve (r(t), y(t)) of each segment, turned about y.
//
// A line p + s·u (u unit, p its point nearest the origin, as the poly solids re-parameterise)
// is at distance ρ(s) from the axis with ρ² = A s² + B s + C, A = u_x² + u_z², B = 2 (p_x u_x +
// p_z u_z), C = p_x² + p_z². It meets a segment where y(t) = p_y + u_y s and r(t)² = ρ²(s).
// - Steep lines (|u_y| ≥ k_shallow): eliminating s = (y(t) − p_y) / u_y gives
//     P(t) = A q² + B u_y q + u_y² (C − r²) = 0,  q = y(t) − p_y,
//   of degree 2 for a linear segment and 6 for a cubic one (POV-Ray's manual: "a quadratic
//   polynomial has to be solved for the linear spline lathe"); its roots on [0, 1] are isolated
//   down the derivative sequence (univariate.h).
// - Shallow lines: P's two roots for the near and far side of the turned curve draw together as
//   u_y → 0 (a double root at u_y = 0, where no sign change is left to find), so instead the
//   line is taken as level first: q(t) = 0 (a cubic), then the two s of ρ² = r(t)².
// Both then refine (s, t) by Newton's method on the pair of equations, which is well
// conditioned wherever the line is not tangent to the surface.
//
// Normals: the curve's normal (y′, −ρ′) in the (ρ, y) half-plane, turned to the hit's azimuth.
// Outward is set by order along the line: for a bounded solid the line starts outside, so the
// crossings enter and leave in turn (the CSG contract reads exactly that).
#include "glint/geometry/lathe.h"
#include "quadratic.h"
#include "solid_kinds.h"
#include "univariate.h"

#include <algorithm>
#include <cmath>

namespace glint::solid_detail {

namespace {

constexpr double k_shallow = 1e-5;

struct Line {
    Vec3d p, u;
    double t0 = 0.0, dlen = 0.0; // render t = (t0 + s) / dlen
    double A = 0.0, B = 0.0, C = 0.0;
    double rho2(double s) const { return (A * s + B) * s + C; }
};

struct Hit {
    double s;
    Vec3d normal;
    int segment;
    double t;
};

// out = a · b for polynomials of degrees na and nb (coefficients by ascending power).
void product(const double* a, int na, const double* b, int nb, double* out) {
    for (int k = 0; k <= na + nb; ++k) out[k] = 0.0;
    for (int i = 0; i <= na; ++i)
        for (int j = 0; j <= nb; ++j) out[i + j] += a[i] * b[j];
}

// Newton's method on F(t, s) = (y(t) − p_y − u_y s, r(t)² − ρ²(s)); keeps the result only when
// it lowers the residual.
void polish(const LatheSegment& g, const Line& l, double& t, double& s) {
    auto residual = [&](double tt, double ss, double& f1, double& f2) {
        const double r = lathe_eval(g.r, tt);
        f1 = lathe_eval(g.y, tt) - l.p.y - l.u.y * ss;
        f2 = r * r - l.rho2(ss);
        return std::fabs(f1) + std::fabs(f2);
    };
    double f1, f2;
    const double start = residual(t, s, f1, f2);
    double tt = t, ss = s, best = start;
    for (int i = 0; i < 6 && best > 0.0; ++i) {
        const double r = lathe_eval(g.r, tt), dr = lathe_slope(g.r, tt);
        const double j11 = lathe_slope(g.y, tt), j12 = -l.u.y;
        const double j21 = 2.0 * r * dr, j22 = -(2.0 * l.A * ss + l.B);
        const double det = j11 * j22 - j12 * j21;
        if (!(std::fabs(det) > 0.0)) break;
        const double nt = tt + (-f1 * j22 + j12 * f2) / det;
        const double ns = ss + (-j11 * f2 + f1 * j21) / det;
        if (!std::isfinite(nt) || !std::isfinite(ns) || nt < -0.01 || nt > 1.01) break;
        const double now = residual(nt, ns, f1, f2);
        if (!(now < best)) break;
        best = now;
        tt = nt;
        ss = ns;
    }
    if (best < start) {
        t = std::clamp(tt, 0.0, 1.0);
        s = ss;
    }
}

Vec3d curve_normal(const LatheSegment& g, const Line& l, double t, double s) {
    const Vec3d q = l.p + l.u * s;
    const double rho = std::hypot(q.x, q.z);
    const Vec3d e = rho > 0.0 ? Vec3d(q.x / rho, 0.0, q.z / rho) : Vec3d(1.0, 0.0, 0.0);
    // ρ = |r(t)|, so ρ′ = sign(r) r′.
    const double dr = std::copysign(1.0, lathe_eval(g.r, t)) * lathe_slope(g.r, t);
    const double dy = lathe_slope(g.y, t);
    const Vec3d n = e * dy - Vec3d(0.0, dr, 0.0);
    return n.length() > 0.0 ? n : e;
}

} // namespace

void lathe_crossings(const SolidShape& sh, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const LatheProfile& L = *sh.lathe;
    Line l;
    l.dlen = d.length();
    if (!(l.dlen > 0.0)) return;
    l.u = d / l.dlen;
    l.t0 = -o.dot(l.u);
    l.p = o + l.u * l.t0;
    l.A = l.u.x * l.u.x + l.u.z * l.u.z;
    l.B = 2.0 * (l.p.x * l.u.x + l.p.z * l.u.z);
    l.C = l.p.x * l.p.x + l.p.z * l.p.z;
    // The line's nearest approach to the axis is beyond every segment: no crossing.
    if (l.A > 0.0 && l.C - l.B * l.B / (4.0 * l.A) > L.r_max * L.r_max * (1.0 + 1e-9)) return;
    const bool shallow = std::fabs(l.u.y) < k_shallow;
    Hit hits[k_max_crossings];
    int n_hits = 0;
    auto add = [&](int k, const LatheSegment& g, double t, double s) {
        polish(g, l, t, s);
        if (n_hits < k_max_crossings) hits[n_hits++] = Hit{s, curve_normal(g, l, t, s), k, t};
    };
    for (int k = 0; k < static_cast<int>(L.segments.size()); ++k) {
        const LatheSegment& g = L.segments[k];
        double q[4] = {g.y[0] - l.p.y, g.y[1], g.y[2], g.y[3]};
        if (shallow) {
            // The segment's heights must reach the line's (within what its slope adds over the
            // segment's width).
            const double reach = std::fabs(l.u.y) * 4.0 * (g.r_max + std::sqrt(l.C));
            if (l.p.y < g.y_lo - reach || l.p.y > g.y_hi + reach) continue;
            double ts[3];
            const int nt = univariate_roots(q, 3, 0.0, 1.0, ts);
            for (int i = 0; i < nt; ++i) {
                const double r = lathe_eval(g.r, ts[i]);
                // A s² + B s + C − r² = 0, stable form a s² + 2 b s + c.
                const double b = 0.5 * l.B, c = l.C - r * r;
                double ss[2];
                const int ns = stable_quadratic(l.A, b, c, b * b - l.A * c, ss);
                if (ns == 2 && ss[0] == ss[1]) continue; // tangent
                for (int j = 0; j < ns; ++j) add(k, g, ts[i], ss[j]);
            }
            continue;
        }
        // The s-range of the segment's height slab; the line must come within r_max there.
        double sa = (g.y_lo - l.p.y) / l.u.y, sb = (g.y_hi - l.p.y) / l.u.y;
        if (sa > sb) std::swap(sa, sb);
        const double nearest = l.A > 0.0 ? std::clamp(-l.B / (2.0 * l.A), sa, sb) : sa;
        if (l.rho2(nearest) > g.r_max * g.r_max * (1.0 + 1e-9) + 1e-300) continue;
        double q2[7], r2[7], P[7];
        product(q, 3, q, 3, q2);
        product(g.r, 3, g.r, 3, r2);
        const double uy = l.u.y;
        for (int j = 0; j <= 6; ++j)
            P[j] = l.A * q2[j] + (j <= 3 ? l.B * uy * q[j] : 0.0) - uy * uy * r2[j];
        P[0] += uy * uy * l.C;
        double ts[6];
        const int nt = univariate_roots(P, 6, 0.0, 1.0, ts);
        for (int i = 0; i < nt; ++i) add(k, g, ts[i], (lathe_eval(g.y, ts[i]) - l.p.y) / uy);
    }
    std::sort(hits, hits + n_hits, [](const Hit& a, const Hit& b) { return a.s < b.s; });
    // A crossing through the point two joined segments share is found by both: keep one.
    int kept = 0;
    for (int i = 0; i < n_hits; ++i) {
        if (kept > 0) {
            const Hit& a = hits[kept - 1];
            const Hit& b = hits[i];
            const bool shared_end =
                (b.segment == a.segment + 1 && L.segments[a.segment].joins_next &&
                 a.t > 1.0 - 1e-7 && b.t < 1e-7) ||
                (a.segment == b.segment + 1 && L.segments[b.segment].joins_next &&
                 b.t > 1.0 - 1e-7 && a.t < 1e-7);
            if (shared_end && std::fabs(a.s - b.s) <= 1e-7 * (1.0 + std::fabs(a.s))) continue;
        }
        hits[kept++] = hits[i];
    }
    for (int i = 0; i < kept; ++i) {
        Vec3d n = hits[i].normal;
        const bool enters = i % 2 == 0;
        if ((n.dot(l.u) < 0.0) != enters) n = -n;
        push(out, (l.t0 + hits[i].s) / l.dlen, n);
    }
}

bool lathe_inside(const SolidShape& sh, const Vec3d& p) {
    const LatheProfile& L = *sh.lathe;
    const double rho = std::hypot(p.x, p.z);
    if (rho < L.r_min || p.y < L.y_lo || p.y > L.y_hi) return false;
    int count = 0;
    for (const LatheSegment& g : L.segments) {
        if (p.y < g.y_lo || p.y > g.y_hi) continue;
        const double q[4] = {g.y[0] - p.y, g.y[1], g.y[2], g.y[3]};
        double ts[3];
        const int nt = univariate_roots(q, 3, 0.0, 1.0, ts);
        for (int i = 0; i < nt; ++i) {
            if (ts[i] == 1.0 && g.joins_next) continue; // the next segment's t = 0
            if (std::fabs(lathe_eval(g.r, ts[i])) > rho) ++count;
        }
    }
    return count % 2 == 1;
}

void lathe_bounds(const SolidShape& sh, Vec3d& lo, Vec3d& hi) {
    const LatheProfile& L = *sh.lathe;
    const double pad = 1e-9 * std::max({L.r_max, std::fabs(L.y_lo), std::fabs(L.y_hi), 1e-300});
    lo = Vec3d(-L.r_max - pad, L.y_lo - pad, -L.r_max - pad);
    hi = Vec3d(L.r_max + pad, L.y_hi + pad, L.r_max + pad);
}

} // namespace glint::solid_detail
