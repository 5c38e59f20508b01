#include "glint/render/fresnel.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace glint {

namespace {
double safe_sqrt(double x) {
    return std::sqrt(std::max(0.0, x));
}
} // namespace

double fresnel_dielectric(double cos_i, double eta) {
    cos_i = std::clamp(cos_i, -1.0, 1.0);
    if (cos_i < 0.0) {
        eta = 1.0 / eta;
        cos_i = -cos_i;
    }
    if (eta == 1.0) return 0.0; // no interface: 0/0 at cos_i = 0 otherwise
    const double sin2_i = 1.0 - cos_i * cos_i;
    const double sin2_t = sin2_i / (eta * eta);
    if (sin2_t >= 1.0) return 1.0; // total internal reflection, tested before the sqrt
    const double cos_t = safe_sqrt(1.0 - sin2_t);
    const double r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return std::clamp((r_parallel * r_parallel + r_perpendicular * r_perpendicular) / 2.0, 0.0,
                      1.0);
}

double fresnel_conductor(double cos_i, double eta, double k) {
    cos_i = std::clamp(std::fabs(cos_i), 0.0, 1.0);
    using complex = std::complex<double>;
    const complex e(eta, k);
    const double sin2_i = 1.0 - cos_i * cos_i;
    const complex sin2_t = sin2_i / (e * e);
    const complex cos_t = std::sqrt(1.0 - sin2_t);
    const complex r_parallel = (e * cos_i - cos_t) / (e * cos_i + cos_t);
    const complex r_perpendicular = (cos_i - e * cos_t) / (cos_i + e * cos_t);
    const double r = (std::norm(r_parallel) + std::norm(r_perpendicular)) / 2.0;
    return std::isfinite(r) ? std::clamp(r, 0.0, 1.0) : 1.0;
}

double fresnel_schlick(double cos_i, double eta) {
    cos_i = std::clamp(cos_i, -1.0, 1.0);
    if (cos_i < 0.0) {
        eta = 1.0 / eta;
        cos_i = -cos_i;
    }
    const double r0 = ((eta - 1.0) / (eta + 1.0)) * ((eta - 1.0) / (eta + 1.0));
    double c = cos_i;
    if (eta < 1.0) {
        // Into the less dense medium Schlick must use the transmitted angle.
        const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
        if (sin2_t >= 1.0) return 1.0;
        c = safe_sqrt(1.0 - sin2_t);
    }
    const double m = 1.0 - c;
    return r0 + (1.0 - r0) * m * m * m * m * m;
}

double fresnel_band(const Fresnel& f, int band, double cos_i, double relative_ior,
                    double outside_ior) {
    switch (f.model) {
    case FresnelModel::constant:
        return f.constant[band];
    case FresnelModel::dielectric:
        return fresnel_dielectric(cos_i, relative_ior);
    case FresnelModel::schlick:
        return fresnel_schlick(cos_i, relative_ior);
    case FresnelModel::conductor:
        return fresnel_conductor(cos_i, f.eta[band] / outside_ior, f.k[band] / outside_ior);
    }
    return f.constant[band];
}

Color fresnel_reflectance(const Fresnel& f, double cos_i, double relative_ior, double outside_ior) {
    switch (f.model) {
    case FresnelModel::constant:
        return f.constant;
    case FresnelModel::dielectric:
        return Color(static_cast<float>(fresnel_dielectric(cos_i, relative_ior)));
    case FresnelModel::schlick:
        return Color(static_cast<float>(fresnel_schlick(cos_i, relative_ior)));
    case FresnelModel::conductor: {
        Color r;
        for (int b = 0; b < Color::k_bands; ++b)
            r[b] = static_cast<float>(
                fresnel_conductor(cos_i, f.eta[b] / outside_ior, f.k[b] / outside_ior));
        return r;
    }
    }
    return f.constant;
}

std::optional<Vec3d> refract(const Vec3d& d, const Vec3d& n, double eta) {
    const double cos_i = -d.dot(n);
    const double inv = 1.0 / eta; // n_i / n_t
    const double k = 1.0 - inv * inv * (1.0 - cos_i * cos_i);
    if (k < 0.0) return std::nullopt;
    return (d * inv + n * (inv * cos_i - std::sqrt(k))).normalized();
}

Color transmittance_over(const Color& per_unit, double distance) {
    Color out;
    for (int b = 0; b < Color::k_bands; ++b) {
        const double t = per_unit[b];
        if (t >= 1.0 || distance <= 0.0)
            out[b] = 1.0f; // clear medium, or no path
        else if (t <= 0.0 || std::isinf(distance))
            out[b] = 0.0f; // opaque, or endless path
        else
            out[b] = static_cast<float>(std::exp(distance * std::log(t)));
    }
    return out;
}

} // namespace glint
