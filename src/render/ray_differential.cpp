#include "glint/render/ray_differential.h"

#include <cmath>

namespace glint {

namespace {

bool finite(const Vec3d& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Vec3d transfer_one(const Vec3d& dp, const Vec3d& dd, const Vec3d& d, double t, const Vec3d& n) {
    const double dn = d.dot(n);
    const Vec3d moved = dp + dd * t;
    if (dn == 0.0) return moved; // grazing: no finite dt, keep the unprojected step
    return moved - d * (moved.dot(n) / dn);
}

} // namespace

SurfaceDifferential transfer(const RayDifferential& ray, const Vec3d& d, double t, const Vec3d& n) {
    return {transfer_one(ray.dodx, ray.dddx, d, t, n), transfer_one(ray.dody, ray.dddy, d, t, n)};
}

RayDifferential reflect(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                        const Vec3d& n, const Vec3d& dndx, const Vec3d& dndy) {
    const double dn = d.dot(n);
    const auto dr = [&](const Vec3d& dd, const Vec3d& dnd) {
        const double ddn = dd.dot(n) + d.dot(dnd); // d(D·N)
        return dd - (dnd * dn + n * ddn) * 2.0;
    };
    return {at.dpdx, at.dpdy, dr(ray.dddx, dndx), dr(ray.dddy, dndy)};
}

RayDifferential refract(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                        const Vec3d& t, const Vec3d& n, double eta, const Vec3d& dndx,
                        const Vec3d& dndy) {
    const double dn = d.dot(n), tn = t.dot(n);
    const double mu = eta * dn - tn;
    // T·N = 0 only at the critical angle, where the derivative is unbounded: keep η·dD there.
    const double dmu_per_ddn = tn != 0.0 ? eta - eta * eta * dn / tn : 0.0;
    const auto dt = [&](const Vec3d& dd, const Vec3d& dnd) {
        const double ddn = dd.dot(n) + d.dot(dnd);
        return dd * eta - (dnd * mu + n * (dmu_per_ddn * ddn));
    };
    return {at.dpdx, at.dpdy, dt(ray.dddx, dndx), dt(ray.dddy, dndy)};
}

RayDifferential scattered(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                          const Vec3d& out, const Vec3d& n, double crossing_eta) {
    const Vec3d zero(0.0);
    if (out.dot(n) * d.dot(n) < 0.0) {
        // Back to d's side: a mirror about the normal the two directions imply (a perturbed
        // shading normal included).
        const Vec3d h = out - d;
        const double len = h.length();
        return reflect(at, ray, d, len > 0.0 ? h / len : n, zero, zero);
    }
    // Through the surface. Snell keeps the tangential components in the ratio η (sin θt =
    // η sin θi); a straight continuation has η = 1 and dT = dD.
    const Vec3d dt = d - n * d.dot(n), ot = out - n * out.dot(n);
    const double dl = dt.length();
    const double eta = dl > 1e-9 ? ot.length() / dl : crossing_eta;
    return refract(at, ray, d, out, n, eta, zero, zero);
}

UvDifferential uv_differential(const SurfaceDifferential& at, const Vec3d& dpdu,
                               const Vec3d& dpdv) {
    const double a00 = dpdu.dot(dpdu), a01 = dpdu.dot(dpdv), a11 = dpdv.dot(dpdv);
    const double det = a00 * a11 - a01 * a01;
    if (!(det > 0.0) || !finite(at.dpdx) || !finite(at.dpdy)) return {};
    const double inv = 1.0 / det;
    const double b0x = dpdu.dot(at.dpdx), b1x = dpdv.dot(at.dpdx);
    const double b0y = dpdu.dot(at.dpdy), b1y = dpdv.dot(at.dpdy);
    UvDifferential uv;
    const double dudx = (a11 * b0x - a01 * b1x) * inv, dvdx = (a00 * b1x - a01 * b0x) * inv;
    const double dudy = (a11 * b0y - a01 * b1y) * inv, dvdy = (a00 * b1y - a01 * b0y) * inv;
    // pbrt-v4 clamps the derivatives to ±1e8 so that no texture sees an infinite footprint.
    const auto clamp = [](double x) {
        return std::isfinite(x) ? static_cast<float>(std::fmax(-1e8, std::fmin(1e8, x))) : 0.0f;
    };
    uv.dudx = clamp(dudx);
    uv.dvdx = clamp(dvdx);
    uv.dudy = clamp(dudy);
    uv.dvdy = clamp(dvdy);
    return uv;
}

} // namespace glint
