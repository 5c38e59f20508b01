#include "glint/render/pixel_filter.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

constexpr int k_table_size = 1025;

// Truncated Gaussian with σ = radius / 3 (pbrt's default: radius 1.5, σ 0.5), its CDF on
// [−r, r] from erf.
double gaussian_cdf(double x, double radius) {
    const double s = radius / 3.0 * std::sqrt(2.0);
    const double lo = std::erf(-radius / s), hi = std::erf(radius / s);
    return (std::erf(x / s) - lo) / (hi - lo);
}

} // namespace

PixelFilterSampler::PixelFilterSampler(PixelFilter filter, double radius)
    : m_filter(filter), m_radius(radius) {
    if (filter != PixelFilter::gaussian) return;
    // Invert the CDF once by bisection at evenly spaced probabilities.
    m_inverse_cdf.resize(k_table_size);
    for (int k = 0; k < k_table_size; ++k) {
        const double target = static_cast<double>(k) / (k_table_size - 1);
        double lo = -radius, hi = radius;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (gaussian_cdf(mid, radius) < target ? lo : hi) = mid;
        }
        m_inverse_cdf[static_cast<std::size_t>(k)] = 0.5 * (lo + hi);
    }
}

double PixelFilterSampler::offset(double u) const {
    switch (m_filter) {
    case PixelFilter::box:
        return (2.0 * u - 1.0) * m_radius;
    case PixelFilter::tent:
        // Inverse CDF of the triangle 1 − |x|/r on [−r, r] (pbrt-v4 SampleTent).
        return u < 0.5 ? m_radius * (std::sqrt(2.0 * u) - 1.0)
                       : m_radius * (1.0 - std::sqrt(2.0 * (1.0 - u)));
    case PixelFilter::gaussian: {
        const double f = u * (k_table_size - 1);
        const auto i = std::min(static_cast<std::size_t>(f), std::size_t(k_table_size - 2));
        const double w = f - static_cast<double>(i);
        return m_inverse_cdf[i] * (1.0 - w) + m_inverse_cdf[i + 1] * w;
    }
    }
    return 0.0;
}

} // namespace glint
