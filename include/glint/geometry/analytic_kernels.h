#pragma once
// The sphere and plane intersection formulas, inline: the user-geometry callbacks and the hit
// records call them for every candidate primitive, and the call through analytic.h (its
// arguments passed through memory) was a fifth of the callback's cost (issue 15). The same
// code in one place, so analytic.h's functions and the inlined ones give the same bits (no
// target here contracts a·b + c into an FMA: the build sets no -march).
#include <Imath/ImathVec.h>

#include <cmath>
#include <limits>
#include <utility>

namespace glint::analytic {

template <typename T> inline T accept(T t, T tnear, T tfar) {
    return (t >= tnear && t <= tfar) ? t : std::numeric_limits<T>::infinity();
}

// The same formulas in either precision: double is the default and the reference; float is the
// `quality.precision: float` knob, whose error docs/speed-accuracy.md measures against double.
template <typename T>
inline T sphere(const Imath::Vec3<T>& o, const Imath::Vec3<T>& d, const Imath::Vec3<T>& c, T r,
                T tnear, T tfar, bool from_surface, T graze_tolerance = T(0)) {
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
inline T plane(const Imath::Vec3<T>& o, const Imath::Vec3<T>& d, const Imath::Vec3<T>& q,
               const Imath::Vec3<T>& n, T tnear, T tfar, bool from_surface) {
    if (from_surface) return std::numeric_limits<T>::infinity();
    const T denom = n.dot(d);
    // Parallel: a ray in the plane sees it edge-on.
    if (denom == T(0)) return std::numeric_limits<T>::infinity();
    return accept(n.dot(q - o) / denom, tnear, tfar);
}

} // namespace glint::analytic
