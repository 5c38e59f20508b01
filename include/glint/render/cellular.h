#pragma once
// Cellular (Worley) noise as POV-Ray's crackle pattern defines it (reference manual §3.4.7.2.3
// "Crackle Pattern"; Worley, "A Cellular Texture Basis Function", SIGGRAPH 1996): one feature
// point in every unit cube of pattern space, and at a point q the distances d1 ≤ d2 ≤ d3 to the
// three nearest feature points. The manual's modifiers:
//   metric m   d(a, b) = (|Δx|^m + |Δy|^m + |Δz|^m)^(1/m)      ("The standard Euclidean ... 2")
//   offset o   "displace the pattern ... along a fourth dimension": the feature points lie at
//              w = o, so d = (|Δx|^m + |Δy|^m + |Δz|^m + |o|^m)^(1/m)
//   form f     the value f·(d1, d2, d3) ("the linear combination of distances")
//   solid      "the same value ... for every point within a specific cell": a value of the
//              nearest point's cube alone
// The feature points come from a FeaturePoints, so that tests can give a hand-made set; the
// pattern uses HashedFeaturePoints, glint's own placement (POV-Ray's is its own hash, which the
// manual does not give: docs/povray-compat.md "Patterns").
#include "glint/core/math.h"

#include <array>
#include <cstdint>

namespace glint {

using CellIndex = std::array<std::int64_t, 3>;

class FeaturePoints {
  public:
    virtual ~FeaturePoints() = default;
    // The feature point of the unit cube `cell` (the cube [i, i+1) × [j, j+1) × [k, k+1)).
    virtual Vec3d point(const CellIndex& cell) const = 0;
    // A value in [0, 1] of the cube, for `solid`.
    virtual double cell_value(const CellIndex& cell) const = 0;
};

// One point per cube, uniform inside it, from a 64-bit integer hash of the cube's index
// (SplitMix64's finaliser, Steele, Lea & Flood, "Fast Splittable Pseudorandom Number
// Generators", OOPSLA 2014). Deterministic, no table, no state.
class HashedFeaturePoints final : public FeaturePoints {
  public:
    Vec3d point(const CellIndex& cell) const override;
    double cell_value(const CellIndex& cell) const override;
};

struct CellularForm {
    Vec3d form{-1, 1, 0}; // the manual's default, d2 − d1
    double metric = 2.0;
    double offset = 0.0;
    bool solid = false;
};

struct NearestPoints {
    std::array<double, 3> distance; // d1 ≤ d2 ≤ d3, in the metric, with the offset
    CellIndex nearest_cell;         // the cube of the nearest point
};

// The distance of a pattern-space difference `d` in the metric, with the offset as a fourth
// coordinate (see above). Metric 1 and 2 are computed directly.
double cellular_distance(const Vec3d& d, double metric, double offset);

// The `count` (1 to 3) nearest feature points of q, exact: the cubes are searched in growing shells
// (Chebyshev rings) until no cube of the next shell can hold a nearer point than the third
// found (every point of ring r is at least r − 1 away along one axis, and every metric m > 0
// is at least the largest axis difference).
// Distances past `count` are left infinite. metric must be at least 0.5 (the search grows as
// 3^(1/m)).
NearestPoints nearest_points(const Vec3d& q, const FeaturePoints& points, double metric,
                             double offset, int count);

// The crackle value at q before any clamping: form·(d1, d2, d3), or the nearest cube's
// cell_value when solid.
double cellular_value(const Vec3d& q, const FeaturePoints& points, const CellularForm& form);

} // namespace glint
