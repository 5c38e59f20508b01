#pragma once
// Closed forms of the `pbr` material's energy terms, written out from their sources again (not
// taken from plugins/material/pbr.cpp), for tests that predict its pixels.
#include <algorithm>
#include <cmath>

namespace glint::test {

// The directional albedo of the GGX–Smith–Schlick lobe, E = F0·A + F90·B with A and B from
// Karis's fit ("Physically Based Shading on Mobile", Unreal Engine blog, 2014), raised to
// Schlick's F(μ) where the fit is below it, clamped to [0, 1].
inline double karis_albedo(double f0, double f90, double mu, double roughness) {
    const double c0 = 1.0 - roughness, c1 = 0.0425 - 0.0275 * roughness;
    const double c2 = 1.04 - 0.572 * roughness, c3 = 0.022 * roughness - 0.04;
    const double a004 = std::min(c0 * c0, std::pow(2.0, -9.28 * mu)) * c0 + c1;
    const double fit = f0 * (c2 - 1.04 * a004) + f90 * (c3 + 1.04 * a004);
    const double schlick = f0 + (f90 - f0) * std::pow(1.0 - mu, 5.0);
    return std::clamp(std::max(fit, schlick), 0.0, 1.0);
}

// Ē = 2∫₀¹ E(μ)μ dμ by Simpson's rule on 4000 intervals (the kink of the max() limits it to
// about 1e-7).
inline double mean_albedo(double f0, double f90, double roughness) {
    const int n = 4000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double mu = double(i) / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * karis_albedo(f0, f90, mu, roughness) * mu;
    }
    return 2.0 * sum / (3.0 * n);
}

// The coupled diffuse term of a dielectric (Kelemen & Szirmay-Kalos 2001) lit and seen at
// N·L = mu_l, N·V = mu_v, as a factor on base·I·(N·L): (1 − E(μ_l))(1 − E(μ_v))/(1 − Ē).
inline double coupled_diffuse(double f0, double f90, double mu_l, double mu_v, double roughness) {
    return (1.0 - karis_albedo(f0, f90, mu_l, roughness)) *
           (1.0 - karis_albedo(f0, f90, mu_v, roughness)) / (1.0 - mean_albedo(f0, f90, roughness));
}

} // namespace glint::test
