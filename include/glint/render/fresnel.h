#pragma once
// Fresnel reflectance and refraction, numerically safe at grazing incidence, at eta = 1, at
// cosθ = 0 and beyond the critical angle (numerics.md §3). All in double internally.
#include "glint/core/color.h"
#include "glint/core/math.h"

#include <array>
#include <optional>

namespace glint {

// Exact unpolarised dielectric reflectance (pbrt-v4 FrDielectric; Born & Wolf §1.5.2).
// eta = n_t / n_i. cos_i < 0 means the ray arrives from the other side (eta is inverted).
// eta == 1 gives 0 (no interface); total internal reflection gives 1.
double fresnel_dielectric(double cos_i, double eta);

// Conductor reflectance for a complex index eta + i·k relative to the outside medium
// (pbrt-v4 FrComplex). k = 0 reproduces fresnel_dielectric.
double fresnel_conductor(double cos_i, double eta, double k);

// Schlick's approximation (Schlick 1994) R0 + (1 − R0)(1 − cosθ)^5, using cosθ_t when going
// into the less dense medium so that total internal reflection is kept (numerics.md §3).
double fresnel_schlick(double cos_i, double eta);

enum class FresnelModel { constant, dielectric, conductor, schlick };

struct Fresnel {
    FresnelModel model = FresnelModel::constant;
    Color constant{1.0f}; // the reflectance of the constant model
    // conductor: the complex index eta + i·k per band, in double: a float eta of 2/3 misses
    // the reflectance near the critical angle by 2e-5 (docs/extremes.md, "Conductor indices")
    std::array<double, Color::k_bands> eta{1.0, 1.0, 1.0};
    std::array<double, Color::k_bands> k{0.0, 0.0, 0.0};
};

// One band of fresnel_reflectance, in double.
double fresnel_band(const Fresnel& f, int band, double cos_i, double relative_ior,
                    double outside_ior);

// Per-band reflectance. `relative_ior` = n_t / n_i at this interface (used by the dielectric
// and Schlick models); `outside_ior` = n_i (the conductor's eta and k are absolute).
Color fresnel_reflectance(const Fresnel& f, double cos_i, double relative_ior, double outside_ior);

// Refracted direction of unit `d` through a surface with unit normal `n` facing the incoming
// ray (n·d < 0), eta = n_t / n_i; nullopt under total internal reflection. Snell's law in
// Heckbert's form.
std::optional<Vec3d> refract(const Vec3d& d, const Vec3d& n, double eta);

inline Vec3d reflect(const Vec3d& d, const Vec3d& n) {
    return d - n * (2.0 * d.dot(n));
}

// Beer–Lambert: transmittance per unit distance raised to the distance, T^Δ, per band, with the
// defined edge values T^0 = 1, 1^∞ = 1, T^∞ = 0 for T < 1 and 0^Δ = 0 for Δ > 0 (numerics.md §7
// case 19).
Color transmittance_over(const Color& per_unit, double distance);

} // namespace glint
