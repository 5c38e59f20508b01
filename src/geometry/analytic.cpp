#include "glint/geometry/analytic.h"

#include <cmath>
#include <limits>

namespace glint {

namespace {

template <typename T> T accept(T t, T tnear, T tfar) {
    return (t >= tnear && t <= tfar) ? t : std::numeric_limits<T>::infinity();
}

// The same formulas in either precision: double is the default and the reference; float is the
// `quality.precision: float` knob, whose error docs/speed-accuracy.md measures against double.
template <typename T>
T sphere(const Imath::Vec3<T>& o, const Imath::Vec3<T>& d, const Imath::Vec3<T>& c, T r, T tnear,
         T tfar, bool from_surface, T graze_tolerance = T(0)) {
    constexpr T miss = std::numeric_limits<T>::infinity();
    const Imath::Vec3<T> f = o - c;
    const T a = d.dot(d);
    const T b_half = f.dot(d); // b′ = b/2 of a t² + 2 b′ t + c = 0
    if (from_surface) {
        if (b_half >= T(0)) return miss; // leaving the sphere: nothing more to hit on it
        return accept(T(-2) * b_half / a, tnear, tfar);
    }
    const Imath::Vec3<T> perpendicular = f - d * (b_half / a);
    const T l = perpendicular.length();
    const T disc = (r - l) * (r + l); // Δ′ / a, see RTG ch. 7 eq. 7
    if (disc < T(0) || (graze_tolerance > T(0) && disc <= graze_tolerance)) return miss;
    const T flen = f.length();
    const T cc = (flen - r) * (flen + r);
    const T sqrt_delta = std::sqrt(a * disc);
    const T q = -(b_half + std::copysign(sqrt_delta, b_half));
    if (q == T(0)) return miss; // origin on the surface and tangent: no proper crossing
    T t0 = cc / q;
    T t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    const T first = accept(t0, tnear, tfar);
    return first != miss ? first : accept(t1, tnear, tfar);
}

template <typename T>
T plane(const Imath::Vec3<T>& o, const Imath::Vec3<T>& d, const Imath::Vec3<T>& q,
        const Imath::Vec3<T>& n, T tnear, T tfar, bool from_surface) {
    if (from_surface) return std::numeric_limits<T>::infinity();
    const T denom = n.dot(d);
    // Parallel: a ray in the plane sees it edge-on.
    if (denom == T(0)) return std::numeric_limits<T>::infinity();
    return accept(n.dot(q - o) / denom, tnear, tfar);
}

} // namespace

double intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tnear,
                        double tfar, bool from_surface, double graze_tolerance) {
    return sphere(o, d, c, r, tnear, tfar, from_surface, graze_tolerance);
}

double intersect_plane(const Vec3d& o, const Vec3d& d, const Vec3d& q, const Vec3d& n, double tnear,
                       double tfar, bool from_surface) {
    return plane(o, d, q, n, tnear, tfar, from_surface);
}

float intersect_sphere_float(const Vec3f& o, const Vec3f& d, const Vec3f& c, float r, float tnear,
                             float tfar, bool from_surface) {
    return sphere(o, d, c, r, tnear, tfar, from_surface);
}

float intersect_plane_float(const Vec3f& o, const Vec3f& d, const Vec3f& q, const Vec3f& n,
                            float tnear, float tfar, bool from_surface) {
    return plane(o, d, q, n, tnear, tfar, from_surface);
}

} // namespace glint
