#include "triangle_error.h"

#include <algorithm>
#include <cmath>

namespace glint::accel {

namespace {

constexpr double k_unit_roundoff = 1.0 / 16777216.0; // 2^-24, float unit roundoff

// Safety factor over the first-order terms below: each term counts one rounding per operand,
// Embree's arithmetic rounds each a few times (pbrt-v4 uses γ(7) for its triangle bound).
// Measured (tests/extremes/mesh_offset_test.cpp): the offset is followed by a one-ulp step
// per component (ray.cpp), so a factor of 0.5 still left no self-hit there; 0.25 with term
// (a) or (b) left out let the instanced cube hit itself on 312 of 600 rays, and 8 without
// term (b) let a long tilted sliver hit itself on 47 of 240.
constexpr double k_ulps = 8.0;

Vec3d abs(const Vec3d& v) {
    return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)};
}

} // namespace

double triangle_offset_bound(const TriangleHitFrame& f) {
    // Object-space normal of the float vertices.
    const Vec3d e1 = f.v1 - f.v0, e2 = f.v2 - f.v0;
    const Vec3d ng = e1.cross(e2);
    const double ng_len = ng.length();
    if (!(ng_len > 0.0)) return 0.0; // degenerate: never hit (Embree rejects det = 0)
    const Vec3d n = ng / ng_len;
    const Vec3d an = abs(n);

    // (b) Embree's triangle test runs in float on the vertices relative to the ray origin
    // (robust Plücker test, Woop, Benthin & Wald, JCGT 2(1) 2013; Möller–Trumbore likewise
    // on edges). First order: rounding v_j − o moves each vertex by ε|w_j,i| per component,
    // which moves the plane at the origin by at most Σ_i |n_i|·max_j |w_j,i|; rounding the
    // cross product Ng errs by ε(|e1_a e2_b| + |e1_b e2_a|) in component i, which tilts the
    // plane and moves it at distance w by Σ_i δNg_i·|w_i| / |Ng|. Both vanish for the
    // in-plane components of an axis-aligned triangle, whose float test is exact.
    Vec3d w(0.0);
    for (const Vec3d& v : {f.v0, f.v1, f.v2}) {
        const Vec3d d = abs(v - f.p);
        w = Vec3d(std::max(w.x, d.x), std::max(w.y, d.y), std::max(w.z, d.z));
    }
    const Vec3d a1 = abs(e1), a2 = abs(e2);
    const Vec3d dng(a1.y * a2.z + a1.z * a2.y, a1.z * a2.x + a1.x * a2.z,
                    a1.x * a2.y + a1.y * a2.x);
    double object = an.dot(w) + dng.dot(w) / ng_len;

    // (c) An instance: Embree moves the origin into object space with a float matrix, which
    // rounds object component i by ε(Σ_k |M⁻¹_ki||o_k| + |t_i|) (row vectors, Imath); the
    // origin o is the hit point in render space.
    double scale = 1.0; // render distance per object distance along the normal: 1/|M^-T n|
    Vec3d p = f.p;
    if (f.to_render) {
        p = transform_point(*f.to_render, f.p);
        const Mat4d& m = *f.to_object;
        const Vec3d ap = abs(p);
        for (int i = 0; i < 3; ++i)
            object += an[i] * (std::fabs(m[0][i]) * ap.x + std::fabs(m[1][i]) * ap.y +
                               std::fabs(m[2][i]) * ap.z + std::fabs(m[3][i]));
        scale = 1.0 / transform_normal(*f.to_object, n).length();
    }

    // (a) The float origin: rounding the render-space hit point moves it by ε|p_i| per
    // component, i.e. by Σ_i |n_i||p_i| along the normal (pbrt-v4 OffsetRayOrigin, |n|·pError).
    Vec3d nr = f.to_render ? transform_normal(*f.to_object, n) : n;
    nr = nr / nr.length();
    const double render = abs(nr).dot(abs(p));

    const double bound = k_ulps * k_unit_roundoff * (render + object * scale);
    // A floor far below any feature, so an origin exactly on an axis-aligned plane through 0
    // still moves off it by a normal float (render threads flush denormals to zero: an origin
    // 1 denormal above the plane would be on it, and hit it at t = 0).
    return std::max(bound, 1e-24 / std::max(ng_len, 1e-6));
}

} // namespace glint::accel
