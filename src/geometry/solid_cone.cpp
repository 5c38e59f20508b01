// Cylinder and (truncated) cone between base centre a and cap centre b, radius r0 at the base and
// r1 at the cap (a cylinder has r1 = r0), with flat end caps unless `open` — POV-Ray 3.7 manual
// §3.4.1.2 "Cone" and §3.4.1.4 "Cylinder". Worked on the axis frame: with u the unit axis and
// h = (p − a)·u, the side is |p − a − h u| = R(h), R(h) = r0 + k h, k = (r1 − r0)/L, 0 ≤ h ≤ L.
#include "solid_kinds.h"

#include <cmath>

namespace glint::solid_detail {

namespace {

struct Frame {
    Vec3d u;       // unit axis, base → cap
    double length; // L
    double r_base, r_cap, k;
};

Frame frame_of(const SolidShape& s) {
    Frame f;
    const Vec3d w = s.b - s.a;
    f.length = w.length();
    f.u = w / f.length;
    f.r_base = s.r0;
    f.r_cap = s.kind == SolidKind::cylinder ? s.r0 : s.r1;
    f.k = (f.r_cap - f.r_base) / f.length;
    return f;
}

} // namespace

namespace {

void crossings_from(const SolidShape& s, const Vec3d& o, const Vec3d& d, double t_shift,
                    CrossingList& out);

} // namespace

void cone_crossings(const SolidShape& s, const Vec3d& o, const Vec3d& d, CrossingList& out) {
    // The origin moved along the line to its closest approach to the axis' midpoint (RTG II
    // ch. 34, Wald: "move the ray origin near the primitive"): then |o − a| is bounded by the
    // solid's size for every line that can hit it, and C = |orad|² − R² keeps its precision for a
    // small solid far away (a needle cone 10 away lost 3 % of its radius without it).
    const double dd = d.dot(d);
    if (!(dd > 0.0)) return;
    const double t_shift = -(o - (s.a + s.b) * 0.5).dot(d) / dd;
    crossings_from(s, o + d * t_shift, d, t_shift, out);
}

namespace {

void crossings_from(const SolidShape& s, const Vec3d& o, const Vec3d& d, double t_shift,
                    CrossingList& out) {
    const Frame f = frame_of(s);
    const Vec3d oq = o - s.a;
    const double oh = oq.dot(f.u), dh = d.dot(f.u);
    const Vec3d orad = oq - f.u * oh, drad = d - f.u * dh;

    // Side: |orad + t drad|² = (R0 + k dh t)² with R0 = R(oh), i.e. A t² + 2B t + C = 0.
    const double r0 = f.r_base + f.k * oh;
    const double kdh = f.k * dh;
    const double a = drad.dot(drad) - kdh * kdh;
    const double b = orad.dot(drad) - r0 * kdh;
    double c, disc;
    if (f.k == 0.0) {
        // Cylinder: the perpendicular-distance discriminant of RTG ch. 7 in the plane across
        // the axis, bounded by the radius rather than by |orad|² (numerics.md §1).
        const double ol = orad.length();
        c = (ol - r0) * (ol + r0);
        if (a > 0.0) {
            const double l = (orad - drad * (b / a)).length();
            disc = a * (r0 - l) * (r0 + l);
        } else {
            disc = -1.0;
        }
    } else {
        c = orad.dot(orad) - r0 * r0;
        disc = b * b - a * c;
    }
    auto side = [&](double t) {
        const double h = oh + dh * t;
        if (!(h >= 0.0 && h <= f.length)) return;
        // Gradient of |rad| − R(h): the radial unit vector minus k along the axis.
        const Vec3d rad = orad + drad * t;
        const double rl = rad.length();
        if (!(rl > 0.0)) return; // the apex: no normal, and a crossing of zero width
        push(out, t + t_shift, rad / rl - f.u * f.k);
    };
    const double scale = drad.dot(drad) + kdh * kdh;
    if (std::fabs(a) > 1e-14 * scale) {
        if (disc >= 0.0) {
            // Stable roots (Press et al., Numerical Recipes §5.6): q = −(B + sign(B)√Δ).
            const double q = -(b + std::copysign(std::sqrt(disc), b));
            if (q != 0.0) {
                side(c / q);
                side(q / a);
            } else if (c == 0.0) {
                side(0.0);
            }
        }
    } else if (b != 0.0) {
        // The line parallel to a generator of the cone: one root of 2B t + C = 0.
        side(-c / (2.0 * b));
    }

    if (s.open || dh == 0.0) return;
    // End caps: the planes h = 0 (normal −u) and h = L (normal +u), within their radius.
    auto cap = [&](double h, double radius, double sign) {
        if (!(radius > 0.0)) return;
        const double t = (h - oh) / dh;
        const Vec3d rad = orad + drad * t;
        if (rad.dot(rad) <= radius * radius) push(out, t + t_shift, f.u * sign);
    };
    cap(0.0, f.r_base, -1.0);
    cap(f.length, f.r_cap, 1.0);
}

} // namespace

bool cone_inside(const SolidShape& s, const Vec3d& p) {
    const Frame f = frame_of(s);
    const Vec3d q = p - s.a;
    const double h = q.dot(f.u);
    if (!(h > 0.0 && h < f.length)) return false;
    const double radius = f.r_base + f.k * h;
    return (q - f.u * h).length() < radius;
}

void cone_bounds(const SolidShape& s, Vec3d& lo, Vec3d& hi) {
    // Each end disc of radius R and unit normal u spans R·√(1 − u_i²) along axis i.
    const Frame f = frame_of(s);
    for (int i = 0; i < 3; ++i) {
        const double e = std::sqrt(std::max(0.0, 1.0 - f.u[i] * f.u[i]));
        lo[i] = std::min(s.a[i] - f.r_base * e, s.b[i] - f.r_cap * e);
        hi[i] = std::max(s.a[i] + f.r_base * e, s.b[i] + f.r_cap * e);
    }
}

} // namespace glint::solid_detail
