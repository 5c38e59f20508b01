#include "glint/geometry/analytic.h"

#include <cmath>
#include <limits>

namespace glint {

namespace {
constexpr double k_miss = std::numeric_limits<double>::infinity();

double accept(double t, double tnear, double tfar) {
    return (t >= tnear && t <= tfar) ? t : k_miss;
}
} // namespace

double intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tnear,
                        double tfar, bool from_surface) {
    const Vec3d f = o - c;
    const double a = d.dot(d);
    const double b_half = f.dot(d); // b′ = b/2 of a t² + 2 b′ t + c = 0
    if (from_surface) {
        if (b_half >= 0.0) return k_miss; // leaving the sphere: nothing more to hit on it
        return accept(-2.0 * b_half / a, tnear, tfar);
    }
    const Vec3d perpendicular = f - d * (b_half / a);
    const double l = perpendicular.length();
    const double disc = (r - l) * (r + l); // Δ′ / a, see RTG ch. 7 eq. 7
    if (disc < 0.0) return k_miss;
    const double flen = f.length();
    const double cc = (flen - r) * (flen + r);
    const double sqrt_delta = std::sqrt(a * disc);
    const double q = -(b_half + std::copysign(sqrt_delta, b_half));
    if (q == 0.0) return k_miss; // origin on the surface and tangent: no proper crossing
    double t0 = cc / q;
    double t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    const double first = accept(t0, tnear, tfar);
    return first != k_miss ? first : accept(t1, tnear, tfar);
}

double intersect_plane(const Vec3d& o, const Vec3d& d, const Vec3d& q, const Vec3d& n, double tnear,
                       double tfar, bool from_surface) {
    if (from_surface) return k_miss;
    const double denom = n.dot(d);
    if (denom == 0.0) return k_miss; // parallel: a ray in the plane sees it edge-on
    return accept(n.dot(q - o) / denom, tnear, tfar);
}

} // namespace glint
