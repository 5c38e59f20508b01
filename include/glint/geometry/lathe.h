#pragma once
// The lathe (POV-Ray 3.7 manual §3.4.5.1.8): a curve of 2-D points (r, y) joined by a spline,
// turned about the y axis. Each spline segment is held as two cubic polynomials r(t), y(t),
// t ∈ [0, 1]; the solid code (solid_lathe.cpp) intersects them.
//
// The splines, as POV-Ray 3.7 draws them (measured with its trace() on a lathe of each kind: the
// curves below match to 1e-8, its root solver's tolerance; docs/povray-compat.md):
//   linear:    n − 1 segments P[i] → P[i+1];
//   quadratic: n − 2 segments P[i] → P[i+1], i ≥ 1, the parabola through P[i−1], P[i], P[i+1]
//              at t = −1, 0, 1 (so the first point only sets the slope);
//   cubic:     n − 3 segments P[i] → P[i+1], 1 ≤ i ≤ n − 3, Catmull–Rom (Hermite with tangents
//              (P[i+1] − P[i−1]) / 2 and (P[i+2] − P[i]) / 2; Catmull & Rom, "A class of local
//              interpolating splines", 1974);
//   bezier:    n / 4 cubic Bézier segments, four points each.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace glint {

enum class LatheSpline : std::uint8_t { linear, quadratic, cubic, bezier };

// "linear", "quadratic", "cubic", "bezier" (the YAML value; POV-Ray adds "_spline").
const char* lathe_spline_name(LatheSpline spline);

struct LatheSegment {
    double r[4], y[4];                          // r(t) = Σ r[k] t^k, y(t) likewise
    double r_max = 0.0, y_lo = 0.0, y_hi = 0.0; // the segment's extent (|r| at most r_max)
    bool joins_next = false;                    // its end is the next segment's start
    std::array<double, 2> from{}, to{};         // its first and last point, as written
};

struct LatheProfile {
    LatheSpline spline = LatheSpline::linear;
    std::vector<std::array<double, 2>> points; // (r, y) as written
    std::vector<LatheSegment> segments;
    // POV-Ray's inside test (measured with its inside()): a point is inside when its distance
    // from the axis is at least the smallest r of the points (control points included) and a
    // ray from it away from the axis crosses the curve an odd number of times.
    double r_min = 0.0;
    double r_max = 0.0, y_lo = 0.0, y_hi = 0.0; // the curve's extent
    // The turned curve encloses a volume: its segments join, and it ends where it starts or
    // starts and ends on the axis.
    bool closed = false;
};

// Why `count` points cannot make a spline of this kind (POV-Ray's rules: linear at least 2,
// quadratic 3, cubic 4, bezier a multiple of 4), or empty when they can.
std::string lathe_point_count_problem(LatheSpline spline, std::size_t count);

// The segments of the points (whose count lathe_point_count_problem accepts).
LatheProfile make_lathe_profile(LatheSpline spline, std::vector<std::array<double, 2>> points);

// r(t) or y(t) of one segment and its derivative.
inline double lathe_eval(const double* c, double t) {
    return ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
}
inline double lathe_slope(const double* c, double t) {
    return (3.0 * c[3] * t + 2.0 * c[2]) * t + c[1];
}

} // namespace glint
