// Cellular noise for the crackle pattern (glint/render/cellular.h says what each part means and
// where it comes from).
#include "glint/render/cellular.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

namespace {

// SplitMix64's output function (Steele, Lea & Flood 2014, Fig. 1).
std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// The n-th uniform value in [0, 1) of a cube: the top 53 bits of a hash of the index and n.
double cube_uniform(const CellIndex& c, std::uint64_t n) {
    constexpr std::uint64_t golden = 0x9e3779b97f4a7c15ULL; // 2^64 / φ, SplitMix64's increment
    std::uint64_t h = mix64(static_cast<std::uint64_t>(c[0]) + golden);
    h = mix64(h ^ static_cast<std::uint64_t>(c[1]));
    h = mix64(h ^ static_cast<std::uint64_t>(c[2]));
    h = mix64(h + golden * (n + 1));
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// (Σ|Δ_i|^m)^(1/m) over the given magnitudes, scaled by the largest so that a large metric
// neither overflows nor underflows (every term is then at most 1).
double minkowski(std::array<double, 4> a, int n, double m) {
    if (m == 2.0) {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += a[i] * a[i];
        return std::sqrt(s);
    }
    if (m == 1.0) {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += a[i];
        return s;
    }
    const double big = *std::max_element(a.begin(), a.begin() + n);
    if (big == 0.0) return 0.0;
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += std::pow(a[i] / big, m);
    return big * std::pow(s, 1.0 / m);
}

} // namespace

Vec3d HashedFeaturePoints::point(const CellIndex& c) const {
    return Vec3d(static_cast<double>(c[0]) + cube_uniform(c, 0),
                 static_cast<double>(c[1]) + cube_uniform(c, 1),
                 static_cast<double>(c[2]) + cube_uniform(c, 2));
}

// Measured: POV-Ray's solid values are not uniform in [0, 1) but have the range and spread of its
// noise (over 100 cells of `crackle solid`: 0.23 to 0.81, mean 0.50, σ 0.12, against bozo's 0.16
// to 0.93, σ 0.13); glint takes its own noise at the cell's point.
double HashedFeaturePoints::cell_value(const CellIndex& c) const {
    return noise01(point(c));
}

double cellular_distance(const Vec3d& d, double metric, double offset) {
    return minkowski({std::abs(d.x), std::abs(d.y), std::abs(d.z), std::abs(offset)}, 4, metric);
}

NearestPoints nearest_points(const Vec3d& q, const FeaturePoints& points, double metric,
                             double offset, int count) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    count = std::clamp(count, 1, 3);
    NearestPoints out{{inf, inf, inf}, {0, 0, 0}};
    std::array<double, 3> spatial{inf, inf, inf}; // the same ranking, without the offset
    const CellIndex home = {static_cast<std::int64_t>(std::floor(q.x)),
                            static_cast<std::int64_t>(std::floor(q.y)),
                            static_cast<std::int64_t>(std::floor(q.z))};
    const auto visit = [&](const CellIndex& c) {
        const Vec3d d = points.point(c) - q;
        const double s = minkowski({std::abs(d.x), std::abs(d.y), std::abs(d.z), 0.0}, 3, metric);
        if (s >= spatial[count - 1]) return;
        int i = count - 1;
        for (; i > 0 && spatial[i - 1] > s; --i) spatial[i] = spatial[i - 1];
        spatial[i] = s;
        if (i == 0) out.nearest_cell = c;
    };
    // Ring r: the cubes at Chebyshev distance r from the home cube. Every point there is more
    // than r − 1 away along one axis, so ring r can be skipped once spatial[count−1] ≤ r − 1.
    for (std::int64_t r = 0;; ++r) {
        if (r >= 1 && spatial[count - 1] <= static_cast<double>(r - 1)) break;
        for (std::int64_t i = -r; i <= r; ++i)
            for (std::int64_t j = -r; j <= r; ++j) {
                const bool edge = i == -r || i == r || j == -r || j == r;
                for (std::int64_t k = -r; k <= r; k += edge || r == 0 ? 1 : 2 * r)
                    visit({home[0] + i, home[1] + j, home[2] + k});
            }
    }
    for (int i = 0; i < count; ++i)
        out.distance[i] =
            offset == 0.0 ? spatial[i] : minkowski({spatial[i], std::abs(offset), 0, 0}, 2, metric);
    return out;
}

double cellular_value(const Vec3d& q, const FeaturePoints& points, const CellularForm& f) {
    if (f.solid) {
        return points.cell_value(nearest_points(q, points, f.metric, f.offset, 1).nearest_cell);
    }
    const int count = f.form.z != 0.0 ? 3 : f.form.y != 0.0 ? 2 : 1;
    const NearestPoints n = nearest_points(q, points, f.metric, f.offset, count);
    double v = f.form.x * n.distance[0];
    if (count >= 2) v += f.form.y * n.distance[1];
    if (count >= 3) v += f.form.z * n.distance[2];
    return v;
}

} // namespace glint
