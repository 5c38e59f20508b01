// One extruded glyph of a `text` solid (glint/geometry/glyph.h). The glyph is the prism
// {(x, y, z) : (x, y) in the outline's filled region, z0 ≤ z ≤ z1}. On the line o + t·d its
// membership changes only where the line's xy shadow crosses the outline (inside the z slab) and
// where the line crosses the slab's planes z0, z1 (inside the region), so:
//  1. every outline segment is intersected with the 2D line o_xy + t·d_xy. A quadratic Bézier
//     against a line is one quadratic in the curve parameter s: with f(P) = d_xy × (P − o_xy) the
//     signed distance to the line, f(s) has the Bernstein coefficients f(P0), f(P1), f(P2)
//     (Farin, "Curves and Surfaces for CAGD", §5 — Bernstein form, convex hull property), solved
//     with the cancellation-free formula q = −(B + sgn B·√Δ)/2, s = q/A, C/q (numerics.md §1,
//     RTG ch. 7) inside its sign bracket, bisection where rounding pushes it outside;
//     A cubic Bézier (a prism's cubic or Bézier spline) gives a cubic f(s) with the Bernstein
//     coefficients f(P0) … f(P3): split at the roots of f′ (a quadratic, the same stable formula),
//     f is monotonic on each piece, and a piece whose ends differ in sign class holds exactly one
//     crossing, found by bisection on that class;
//  2. each crossing counts ±1 to the winding number by the direction f changes sign, with f = 0
//     counted as positive, the crossing rule of the point-in-polygon winding test (Hormann &
//     Agathos, "The point in polygon problem for arbitrary polygons", CGTA 20, 2001) extended to
//     curves: a line through a joint of two segments, or touching a curve, is counted once or
//     not at all, never twice;
//  3. a walk along the sorted crossings keeps the winding number and reports only the crossings
//     where the fill state changes (so overlapping contours, as non-zero filling allows, have no
//     inner walls), and the slab planes where the region is filled.
// All of it in double on the exact outline: no tessellation, so no tessellation error.
#include "quadratic.h"
#include "solid_kinds.h"

#include "glint/geometry/glyph.h"

#include <algorithm>
#include <cmath>

namespace glint::solid_detail {

namespace {

struct Event {
    double t;
    int dw;        // change of the winding number as t increases
    double nx, ny; // a normal of the outline there, sign not yet chosen
};

inline double bernstein(double a, double b, double c, double s) {
    const double u = 1.0 - s;
    return u * u * a + 2.0 * u * s * b + s * s * c;
}

// The root of the quadratic with Bernstein coefficients f0, f1, f2 in [a, b], where the sign
// class (negative / not negative) of f differs between a and b.
double bracketed_root(double f0, double f1, double f2, double a, double b) {
    const double qa = f0 - 2.0 * f1 + f2, qb = 2.0 * (f1 - f0), qc = f0;
    const double scale = std::fabs(f0) + 2.0 * std::fabs(f1) + std::fabs(f2);
    double roots[2];
    int n = 0;
    if (std::fabs(qa) <= 1e-14 * scale) {
        if (qb != 0.0) roots[n++] = -qc / qb; // a straight segment: f is linear in s
    } else {
        const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
        const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
        roots[n++] = q / qa;
        if (q != 0.0) roots[n++] = qc / q;
    }
    for (int i = 0; i < n; ++i)
        if (roots[i] >= a && roots[i] <= b) return roots[i];
    // Rounding put the closed-form root just outside: bisect the bracket to full precision.
    const bool neg_a = bernstein(f0, f1, f2, a) < 0.0;
    for (int i = 0; i < 80 && a < b; ++i) {
        const double m = 0.5 * (a + b);
        if (m <= a || m >= b) break;
        if ((bernstein(f0, f1, f2, m) < 0.0) == neg_a)
            a = m;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

inline double bernstein3(double a, double b, double c, double d, double s) {
    const double u = 1.0 - s;
    return u * u * u * a + 3.0 * u * s * (u * b + s * c) + s * s * s * d;
}

// The crossings of a cubic Bézier segment with the line f = 0 (f's Bernstein coefficients f0 …
// f3): as (param, change of winding) pairs, at most 3.
int cubic_crossings(const double f[4], double s_out[3], int dw_out[3]) {
    // f′(s) / 3 has the Bernstein coefficients f1 − f0, f2 − f1, f3 − f2: a quadratic
    // a s² + 2 b s + c in the power basis, its turns by the stable pair of quadratic.h.
    const double d0 = f[1] - f[0], d1 = f[2] - f[1], d2 = f[3] - f[2];
    const double a = d0 - 2.0 * d1 + d2, b = d1 - d0, c = d0;
    double edges[4] = {0.0, 1.0, 1.0, 1.0};
    int n = 1;
    double turns[2];
    int nt = 0;
    if (a == 0.0) {
        if (b != 0.0) turns[nt++] = -c / (2.0 * b);
    } else if (b * b - a * c > 0.0) { // a double root is no turn
        nt = stable_quadratic(a, b, c, b * b - a * c, turns);
    }
    std::sort(turns, turns + nt);
    for (int i = 0; i < nt; ++i)
        if (turns[i] > 0.0 && turns[i] < 1.0) edges[n++] = turns[i];
    edges[n++] = 1.0;
    auto value = [&](double s) { return bernstein3(f[0], f[1], f[2], f[3], s); };
    int count = 0;
    for (int i = 0; i + 1 < n; ++i) {
        double lo = edges[i], hi = edges[i + 1];
        const bool neg_lo = value(lo) < 0.0, neg_hi = value(hi) < 0.0;
        if (neg_lo == neg_hi) continue;
        for (int k = 0; k < 100; ++k) {
            const double m = 0.5 * (lo + hi);
            if (m <= lo || m >= hi) break;
            ((value(m) < 0.0) == neg_lo ? lo : hi) = m;
        }
        s_out[count] = 0.5 * (lo + hi);
        dw_out[count++] = neg_lo ? 1 : -1;
    }
    return count;
}

// Every crossing of the outline with the 2D line f(x, y) = a x + b y + c = 0, unsorted, each at
// the t that `param` gives its point.
template <class Param>
void collect_line_events(const GlyphOutline& g, double a_, double b_, double c_, const Param& param,
                         std::vector<Event>& events) {
    auto f = [&](double x, double y) { return a_ * x + b_ * y + c_; };
    // The whole outline on one side of the line (its box's corners are): nothing to do.
    const bool c0 = f(g.lo[0], g.lo[1]) < 0.0, c1 = f(g.hi[0], g.lo[1]) < 0.0,
               c2 = f(g.lo[0], g.hi[1]) < 0.0, c3 = f(g.hi[0], g.hi[1]) < 0.0;
    if (c0 == c1 && c1 == c2 && c2 == c3) return;
    auto add = [&](const GlyphSegment& sg, double f0, double f1, double f2, double a, double b) {
        const double s = bracketed_root(f0, f1, f2, a, b);
        const double px = bernstein(sg.x0, sg.x1, sg.x2, s), py = bernstein(sg.y0, sg.y1, sg.y2, s);
        double tx = (1.0 - s) * (sg.x1 - sg.x0) + s * (sg.x2 - sg.x1);
        double ty = (1.0 - s) * (sg.y1 - sg.y0) + s * (sg.y2 - sg.y1);
        if (tx == 0.0 && ty == 0.0) {
            tx = sg.x2 - sg.x0;
            ty = sg.y2 - sg.y0;
        }
        const bool neg_a = bernstein(f0, f1, f2, a) < 0.0;
        events.push_back(Event{param(px, py), neg_a ? 1 : -1, ty, -tx});
    };
    for (const GlyphSegment& sg : g.segments) {
        if (sg.cubic) {
            const double fc[4] = {f(sg.x0, sg.y0), f(sg.x1, sg.y1), f(sg.x2, sg.y2),
                                  f(sg.x3, sg.y3)};
            const bool m0 = fc[0] < 0.0, m1 = fc[1] < 0.0, m2 = fc[2] < 0.0, m3 = fc[3] < 0.0;
            if (m0 == m1 && m1 == m2 && m2 == m3) continue; // convex hull property
            double ss[3];
            int dws[3];
            const int nc = cubic_crossings(fc, ss, dws);
            for (int i = 0; i < nc; ++i) {
                const double s = ss[i];
                const double px = bernstein3(sg.x0, sg.x1, sg.x2, sg.x3, s);
                const double py = bernstein3(sg.y0, sg.y1, sg.y2, sg.y3, s);
                // The tangent: the derivative's Bernstein form, quadratic in s.
                double tx = bernstein(sg.x1 - sg.x0, sg.x2 - sg.x1, sg.x3 - sg.x2, s);
                double ty = bernstein(sg.y1 - sg.y0, sg.y2 - sg.y1, sg.y3 - sg.y2, s);
                if (tx == 0.0 && ty == 0.0) {
                    tx = sg.x3 - sg.x0;
                    ty = sg.y3 - sg.y0;
                }
                events.push_back(Event{param(px, py), dws[i], ty, -tx});
            }
            continue;
        }
        const double f0 = f(sg.x0, sg.y0), f1 = f(sg.x1, sg.y1), f2 = f(sg.x2, sg.y2);
        const bool n0 = f0 < 0.0, n1 = f1 < 0.0, n2 = f2 < 0.0;
        if (n0 == n1 && n1 == n2) continue; // convex hull property: no sign change
        if (n0 != n2) {
            add(sg, f0, f1, f2, 0.0, 1.0); // exactly one change between the ends
            continue;
        }
        // Equal end classes: two changes when f's extremum inside (0, 1) lies on the other side.
        const double qa = f0 - 2.0 * f1 + f2;
        if (qa == 0.0) continue;
        const double sv = (f0 - f1) / qa;
        if (!(sv > 0.0 && sv < 1.0)) continue;
        if ((bernstein(f0, f1, f2, sv) < 0.0) == n0) continue;
        add(sg, f0, f1, f2, 0.0, sv);
        add(sg, f0, f1, f2, sv, 1.0);
    }
}

// Every crossing of the outline with the 2D line (ox, oy) + t·(dx, dy), unsorted: f is the
// signed distance d × (P − o), positive on the line's left.
void collect_events(const GlyphOutline& g, double ox, double oy, double dx, double dy,
                    std::vector<Event>& events) {
    const double l2 = dx * dx + dy * dy;
    collect_line_events(
        g, -dy, dx, dy * ox - dx * oy,
        [&](double px, double py) { return ((px - ox) * dx + (py - oy) * dy) / l2; }, events);
}

} // namespace

int glyph_winding_impl(const GlyphOutline& g, double x, double y) {
    // Along +x through the point: the winding number at t = 0 sums the crossings before it.
    std::vector<Event> events;
    collect_events(g, x, y, 1.0, 0.0, events);
    int w = 0;
    for (const Event& e : events)
        if (e.t < 0.0) w += e.dw;
    return w;
}

namespace {

// The conic sweep (a prism's conic_sweep, glint/geometry/glyph.h): the cone over the outline from
// the origin, {λ·(x, y, 1) : (x, y) in the region, λ ∈ [z0, z1]}. A line o + t·d lies in the
// plane through the origin with normal n = o × d, which meets the plane z = 1 in the 2D line
// n·(x, y, 1) = 0: the curve points it crosses there are the directions of the line's wall
// crossings (a central projection keeps lines straight), and each one's t solves
// (o + t d) × C = 0 for C = (x, y, 1). On z ∈ [z0, z1] (one side of the apex, validation sees to
// it) the projection of the line moves monotonically, so the region's even-odd state, known at
// the slab's first point, flips at each wall crossing.
void conic_crossings(const GlyphOutline& g, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    double ta = -INFINITY, tb = INFINITY;
    if (d.z == 0.0) {
        if (!(o.z > g.z0 && o.z < g.z1)) return;
    } else {
        ta = (g.z0 - o.z) / d.z;
        tb = (g.z1 - o.z) / d.z;
        if (ta > tb) std::swap(ta, tb);
    }
    const Vec3d n = o.cross(d);
    thread_local std::vector<Event> events;
    events.clear();
    collect_line_events(
        g, n.x, n.y, n.z,
        [&](double px, double py) {
            const Vec3d c(px, py, 1.0), dc = d.cross(c);
            const double l2 = dc.dot(dc);
            return l2 > 0.0 ? -o.cross(c).dot(dc) / l2 : NAN;
        },
        events);
    // A curve point whose direction from the apex is the line's own gives no t (NaN): the line
    // runs along that wall's generator and does not cross it. Dropped before sorting.
    events.erase(std::remove_if(events.begin(), events.end(),
                                [](const Event& e) { return !std::isfinite(e.t); }),
                 events.end());
    std::sort(events.begin(), events.end(),
              [](const Event& a, const Event& b) { return a.t < b.t; });
    // At z = 0 the cap is the apex, a point: the line is outside the cone next to it.
    auto filled_at = [&](double t) {
        const Vec3d p = o + d * t;
        return p.z != 0.0 && glyph_filled(g, glyph_winding_impl(g, p.x / p.z, p.y / p.z));
    };
    // Inside just after ta (a cap), or nowhere at t → −∞ (a line parallel to the caps runs to
    // the outline's outside at both ends).
    bool inside = d.z != 0.0 && filled_at(ta);
    if (inside) push(out, ta, Vec3d(0.0, 0.0, d.z > 0.0 ? -1.0 : 1.0));
    for (const Event& e : events) {
        if (!(e.t > ta && e.t < tb)) continue;
        inside = !inside;
        const Vec3d p = o + d * e.t;
        const Vec3d c(p.x / p.z, p.y / p.z, 1.0);
        // The wall through the direction c along the outline's tangent (−ny, nx).
        Vec3d wall = c.cross(Vec3d(-e.ny, e.nx, 0.0));
        if ((wall.dot(d) < 0.0) != inside) wall = -wall;
        push(out, e.t, wall);
    }
    // Leaving through the far cap (not the apex: there the walls have closed in already).
    if (inside && d.z != 0.0 && (d.z > 0.0 ? g.z1 : g.z0) != 0.0)
        push(out, tb, Vec3d(0.0, 0.0, d.z > 0.0 ? 1.0 : -1.0));
}

} // namespace

void glyph_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    const GlyphOutline& g = *s.glyph;
    if (g.conic) {
        conic_crossings(g, o, d, out);
        return;
    }
    if (d.z == 0.0 && !(o.z > g.z0 && o.z < g.z1)) return; // parallel to the slab, outside it
    const double l2 = d.x * d.x + d.y * d.y;
    if (l2 == 0.0) {
        // Along z: the xy point is fixed, so the line meets both planes or nothing.
        if (d.z == 0.0 || !glyph_filled(g, glyph_winding_impl(g, o.x, o.y))) return;
        push(out, (g.z0 - o.z) / d.z, Vec3d(0.0, 0.0, -1.0));
        push(out, (g.z1 - o.z) / d.z, Vec3d(0.0, 0.0, 1.0));
        return;
    }
    thread_local std::vector<Event> events;
    events.clear();
    collect_events(g, o.x, o.y, d.x, d.y, events);
    std::sort(events.begin(), events.end(),
              [](const Event& a, const Event& b) { return a.t < b.t; });
    // The winding number just before / just after t (the line starts outside, at t = −∞).
    auto winding_at = [&](double t, bool after) {
        int w = 0;
        for (const Event& e : events) {
            if (after ? e.t > t : e.t >= t) break;
            w += e.dw;
        }
        return w;
    };
    int w = 0;
    for (const Event& e : events) {
        const bool before = glyph_filled(g, w);
        w += e.dw;
        const bool now = glyph_filled(g, w);
        if (before == now) continue;
        const double z = o.z + e.t * d.z;
        // On a slab plane exactly, the plane's crossing below decides (both happen at one t).
        if (!(z > g.z0 && z < g.z1)) continue;
        // Outward: against the ray where it enters the region, along it where it leaves.
        const double along = e.nx * d.x + e.ny * d.y;
        const double sign = (along < 0.0) == now ? 1.0 : -1.0;
        push(out, e.t, Vec3d(sign * e.nx, sign * e.ny, 0.0));
    }
    if (d.z != 0.0) {
        for (const double zc : {g.z0, g.z1}) {
            const double tc = (zc - o.z) / d.z;
            const double nz = zc == g.z0 ? -1.0 : 1.0;
            // Entering the slab, the region just after the plane decides; leaving, just before.
            const bool entering = nz * d.z < 0.0;
            if (glyph_filled(g, winding_at(tc, entering))) push(out, tc, Vec3d(0.0, 0.0, nz));
        }
    }
}

bool glyph_inside(const SolidShape& s, const Vec3d& p) {
    const GlyphOutline& g = *s.glyph;
    if (g.conic)
        return p.z > g.z0 && p.z < g.z1 &&
               glyph_filled(g, glyph_winding_impl(g, p.x / p.z, p.y / p.z));
    return p.z > g.z0 && p.z < g.z1 && glyph_filled(g, glyph_winding_impl(g, p.x, p.y));
}

void glyph_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    const GlyphOutline& g = *s.glyph;
    if (g.conic) {
        // The outline's box scaled by z, at the slab's ends (linear in z).
        lo = Vec3d(INFINITY, INFINITY, g.z0);
        hi = Vec3d(-INFINITY, -INFINITY, g.z1);
        for (double z : {g.z0, g.z1})
            for (int k = 0; k < 2; ++k)
                for (double v : {g.lo[k] * z, g.hi[k] * z}) {
                    lo[k] = std::min(lo[k], v);
                    hi[k] = std::max(hi[k], v);
                }
        return;
    }
    lo = Vec3d(g.lo[0], g.lo[1], g.z0);
    hi = Vec3d(g.hi[0], g.hi[1], g.z1);
}

} // namespace glint::solid_detail

namespace glint {

int glyph_winding(const GlyphOutline& g, double x, double y) {
    return solid_detail::glyph_winding_impl(g, x, y);
}

} // namespace glint
