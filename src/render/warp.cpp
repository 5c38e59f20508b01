// POV-Ray's warps (glint/render/warp.h), each formula as measured against POV-Ray 3.7.0.10
// (docs/povray-compat.md "Warps" lists the points and the values it printed).
#include "glint/render/warp.h"

#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

constexpr double k_pi = 3.141592653589793;
constexpr double k_two_pi = 6.283185307179586;

// The angle round y as a fraction of a turn in [0, 1), from +x towards +z: the image map's u
// (§3.4.7.7.2), which the mapping warps share ("these warps use the same mapping as the image
// maps use", §3.4.7.5.5.7).
double around_y(const Vec3d& q) {
    const double u = std::atan2(q.z, q.x) / k_two_pi;
    return u < 0.0 ? u + 1.0 : u;
}

// The mapped point (u, v, d) placed by the unit orientation o. Measured over 14 orientations
// (the six axes, <1,1,0>, <1,0,1>, <0,1,1>, <-1,1,0>, <1,-1,0>, <1,0,-1>, <0,1,-1>, <0,-1,1> and
// <1,2,3>): POV-Ray's result is linear in (u, v, d), with the columns below. It is not a
// rotation: for <1,1,0> the u and v columns are not orthogonal, and -z gives minus the identity.
// Along +z it is the identity.
Vec3d orient(const Vec3d& o, const Vec3d& w) {
    return Vec3d(o.y + o.z, 0.0, -o.x) * w.x + Vec3d(0.0, o.x + o.z, o.y) * w.y +
           Vec3d(o.x, -o.y, o.z) * w.z;
}

Vec3d repeat(const WarpStep& s, Vec3d q) {
    // The one axis the width lies along (validation asks for exactly one non-zero component).
    const int a = s.vector.x != 0.0 ? 0 : s.vector.y != 0.0 ? 1 : 2;
    const double w = s.vector[a];
    // Copy n holds [n·w, (n+1)·w) (for a negative width, (n+1)·w to n·w): measured, copy -1 of
    // `repeat 2*x` holds [-2, 0), and `repeat -2*x` gives -1.7 at 2.3 (copy -2).
    const double n = std::floor(q[a] / w);
    double local = q[a] - n * w;
    // "The first copy of the pattern in the positive direction from the axis is not flipped. The
    // next farther is" (§3.4.7.5.5.2): odd copies mirror. Measured: along the repeat axis the
    // slice is reversed (w - local), across it the axis is negated (y -> -y), and the offset is
    // added after the mirror.
    if (std::fmod(n, 2.0) != 0.0) {
        for (int b = 0; b < 3; ++b) {
            if (s.flip[b] == 0.0) continue;
            if (b == a)
                local = w - local;
            else
                q[b] = -q[b];
        }
    }
    q[a] = local;
    return q + s.offset * n;
}

Vec3d black_hole(const WarpStep& s, const Vec3d& q) {
    // The centre of the cell q lies in, for the repeated axes (§3.4.7.5.5.1: "the center of the
    // black hole does not specify an absolute location in your scene but an offset into each
    // block").
    Vec3d centre = s.vector;
    for (int a = 0; a < 3; ++a)
        if (s.offset[a] != 0.0) centre[a] += s.offset[a] * std::floor(q[a] / s.offset[a]);
    const Vec3d v = q - centre;
    const double d = v.length();
    if (!(d < s.radius) || d == 0.0) return q;
    // The manual's closeness c (1 at the centre, 0 on the sphere) to the power falloff, times
    // strength, "clipped to a maximum of the original distance from the center". Measured:
    // `black_hole <0,0,0>, 1` moves 0.5 to 0.625 = 0.5·(1 + 0.5²): POV-Ray pushes the
    // evaluation point outwards (the pattern is sucked in), and `inverse` pulls it in.
    const double c = 1.0 - d / s.radius;
    const double force = std::min(1.0, s.strength * std::pow(c, s.falloff));
    return centre + v * (s.inverse_hole ? 1.0 - force : 1.0 + force);
}

// The mapping warps (§3.4.7.5.5.7): u, v as the image map's, and the distance d ("sphere:
// distance from origin, cylinder: distance from y-axis, torus: distance from major radius") as
// the third coordinate; dist_exp scales u and v by d^dist_exp (the cylinder's v, its height, is
// not scaled: measured). On the axis (the origin for the sphere) POV-Ray leaves the point as it
// is (measured: `cylindrical orientation y` keeps <0,2,0>).
Vec3d spherical(const WarpStep& s, const Vec3d& q) {
    const double d = q.length();
    if (d == 0.0) return q;
    const double scale = std::pow(d, s.dist_exp);
    const double v = 0.5 + std::asin(std::clamp(q.y / d, -1.0, 1.0)) / k_pi; // linear in latitude
    return orient(s.vector, Vec3d(around_y(q) * scale, v * scale, d));
}

Vec3d cylindrical(const WarpStep& s, const Vec3d& q) {
    const double rho = std::hypot(q.x, q.z);
    if (rho == 0.0) return q;
    return orient(s.vector, Vec3d(around_y(q) * std::pow(rho, s.dist_exp), q.y, rho));
}

Vec3d toroidal(const WarpStep& s, const Vec3d& q) {
    const double rho = std::hypot(q.x, q.z);
    if (rho == 0.0) return q;
    // v: the angle round the tube, from the inner rim (0) over the outer one (0.5), as the
    // image map's torus. On the major circle itself (d = 0) POV-Ray's v is not a number; here
    // atan2(0, 0) = 0 makes it 0.5.
    const double d = std::hypot(rho - s.major_radius, q.y);
    const double scale = std::pow(d, s.dist_exp);
    double v = (std::atan2(q.y, rho - s.major_radius) + k_pi) / k_two_pi;
    if (v >= 1.0) v -= 1.0; // on the inner rim (atan2(+0, -r) = π): 0, as measured
    return orient(s.vector, Vec3d(around_y(q) * scale, v * scale, d));
}

// "The pattern in the XY-plane is extruded along the Z-axis. The pigment can be taken from an
// other plane, by specifying the optional vector (normal of the plane) and float (distance
// along the normal)" (§3.4.7.5.5.7). Measured: (x, y, distance) placed by the normal as the
// mapping warps place (u, v, d); z is dropped.
Vec3d planar(const WarpStep& s, const Vec3d& q) {
    return orient(s.vector, Vec3d(q.x, q.y, s.distance));
}

// The box's uv layout (§3.4.5.1.1 "Box" uv mapping, referenced by §3.4.7.5.5.7): the faces of
// the cube the point projects onto unfold into the unit square, a cross of four faces across
// (x-, z+, x+, z- in u quarters) with y+ above and y- below z+ (v thirds). Measured face by
// face; a tie goes to x, then y. The third coordinate is the largest |component|. At the
// origin POV-Ray's u and v are not numbers; here the point is left as it is.
Vec3d cubic(const Vec3d& q) {
    const double ax = std::abs(q.x), ay = std::abs(q.y), az = std::abs(q.z);
    const double m = std::max({ax, ay, az});
    if (m == 0.0) return q;
    const double x = q.x / m, y = q.y / m, z = q.z / m;
    double u, v;
    if (ax >= ay && ax >= az) {
        u = q.x > 0.0 ? 0.625 - 0.125 * z : 0.125 + 0.125 * z;
        v = 0.5 + y / 6.0;
    } else if (ay >= az) {
        u = 0.375 + 0.125 * x;
        v = q.y > 0.0 ? 5.0 / 6.0 - z / 6.0 : 1.0 / 6.0 + z / 6.0;
    } else {
        u = q.z > 0.0 ? 0.375 + 0.125 * x : 0.875 - 0.125 * x;
        v = 0.5 + y / 6.0;
    }
    return Vec3d(u, v, m);
}

} // namespace

Vec3d warp_point(const WarpStep& step, const Vec3d& q) {
    switch (step.kind) {
    case WarpStep::Kind::transform:
        return transform_point(step.inverse, q);
    case WarpStep::Kind::repeat:
        return repeat(step, q);
    case WarpStep::Kind::black_hole:
        return black_hole(step, q);
    case WarpStep::Kind::turbulence: {
        Turbulence t;
        t.amount = step.vector;
        t.octaves = step.octaves;
        t.omega = step.omega;
        t.lambda = step.lambda;
        return q + turbulence_offset(q, t);
    }
    case WarpStep::Kind::planar:
        return planar(step, q);
    case WarpStep::Kind::spherical:
        return spherical(step, q);
    case WarpStep::Kind::cylindrical:
        return cylindrical(step, q);
    case WarpStep::Kind::toroidal:
        return toroidal(step, q);
    case WarpStep::Kind::cubic:
        return cubic(q);
    }
    return q;
}

Vec3d warp_point(const WarpList& warps, Vec3d q) {
    for (auto it = warps.rbegin(); it != warps.rend(); ++it) {
        // Validation bounds every parameter, but a far point through a large dist_exp, or a
        // repeat width of 1e-300, can still overflow: such a step leaves the point as it was,
        // so no pattern ever sees a NaN.
        const Vec3d w = warp_point(*it, q);
        if (is_finite(w)) q = w;
    }
    return q;
}

} // namespace glint
