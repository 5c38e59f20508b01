// Lathe profiles: spline points to the power basis of each segment (glint/geometry/lathe.h).
#include "glint/geometry/lathe.h"

#include "quadratic.h"

#include <algorithm>
#include <cmath>

namespace glint {

const char* lathe_spline_name(LatheSpline spline) {
    switch (spline) {
    case LatheSpline::linear:
        return "linear";
    case LatheSpline::quadratic:
        return "quadratic";
    case LatheSpline::cubic:
        return "cubic";
    case LatheSpline::bezier:
        return "bezier";
    }
    return "linear";
}

std::string lathe_point_count_problem(LatheSpline spline, std::size_t count) {
    const std::string got = ", got " + std::to_string(count);
    switch (spline) {
    case LatheSpline::linear:
        if (count < 2) return "a linear spline needs at least 2 points" + got;
        break;
    case LatheSpline::quadratic:
        if (count < 3) return "a quadratic spline needs at least 3 points" + got;
        break;
    case LatheSpline::cubic:
        if (count < 4) return "a cubic spline needs at least 4 points" + got;
        break;
    case LatheSpline::bezier:
        if (count < 4 || count % 4 != 0)
            return "a bezier spline needs 4 points per segment (a multiple of 4)" + got;
        break;
    }
    return {};
}

namespace {

using Point = std::array<double, 2>;

// Sets the coefficients of one coordinate k from the power-basis vectors a + b t + c t² + d t³.
void set(LatheSegment& s, const Point& a, const Point& b, const Point& c, const Point& d) {
    const Point* v[4] = {&a, &b, &c, &d};
    for (int j = 0; j < 4; ++j) {
        s.r[j] = (*v[j])[0];
        s.y[j] = (*v[j])[1];
    }
}

Point lin(double ka, const Point& a, double kb, const Point& b) {
    return {ka * a[0] + kb * b[0], ka * a[1] + kb * b[1]};
}
Point lin(double ka, const Point& a, double kb, const Point& b, double kc, const Point& c) {
    return {ka * a[0] + kb * b[0] + kc * c[0], ka * a[1] + kb * b[1] + kc * c[1]};
}
Point lin(double ka, const Point& a, double kb, const Point& b, double kc, const Point& c,
          double kd, const Point& d) {
    return {ka * a[0] + kb * b[0] + kc * c[0] + kd * d[0],
            ka * a[1] + kb * b[1] + kc * c[1] + kd * d[1]};
}

// The smallest and largest value of Σ c[k] t^k on [0, 1]: at an end or where the derivative
// c1 + 2 c2 t + 3 c3 t² vanishes.
void extent(const double* c, double& lo, double& hi) {
    double ts[4] = {0.0, 1.0, -1.0, -1.0};
    // a t² + 2b t + c with a = 3 c3, b = c2, c = c1: the stable pair of quadratic.h.
    const double qa = 3.0 * c[3], qb = c[2], qc = c[1];
    if (qa == 0.0) {
        if (qb != 0.0) ts[2] = -qc / (2.0 * qb);
    } else {
        solid_detail::stable_quadratic(qa, qb, qc, qb * qb - qa * qc, ts + 2);
    }
    lo = hi = lathe_eval(c, 0.0);
    for (double t : ts) {
        if (!(t >= 0.0 && t <= 1.0)) continue;
        const double v = lathe_eval(c, t);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
}

} // namespace

LatheProfile make_lathe_profile(LatheSpline spline, std::vector<Point> points) {
    LatheProfile p;
    p.spline = spline;
    p.points = std::move(points);
    const std::vector<Point>& P = p.points;
    const std::size_t n = P.size();
    // Each segment's first and last point, as written (not summed from the coefficients, whose
    // rounding would make equal points differ).
    std::vector<std::array<Point, 2>> ends;
    auto add = [&](const Point& a, const Point& b, const Point& c, const Point& d,
                   const Point& from, const Point& to) {
        LatheSegment s;
        set(s, a, b, c, d);
        s.from = from;
        s.to = to;
        p.segments.push_back(s);
        ends.push_back({from, to});
    };
    const Point zero{0.0, 0.0};
    switch (spline) {
    case LatheSpline::linear:
        for (std::size_t i = 0; i + 1 < n; ++i)
            add(P[i], lin(1, P[i + 1], -1, P[i]), zero, zero, P[i], P[i + 1]);
        break;
    case LatheSpline::quadratic:
        // c(t) = P[i] + t (P[i+1] − P[i−1]) / 2 + t² ((P[i+1] + P[i−1]) / 2 − P[i]).
        for (std::size_t i = 1; i + 1 < n; ++i)
            add(P[i], lin(0.5, P[i + 1], -0.5, P[i - 1]),
                lin(0.5, P[i + 1], 0.5, P[i - 1], -1, P[i]), zero, P[i], P[i + 1]);
        break;
    case LatheSpline::cubic:
        // Hermite with m0 = (P[i+1] − P[i−1]) / 2, m1 = (P[i+2] − P[i]) / 2: a = P[i], b = m0,
        // c = 3 (P[i+1] − P[i]) − 2 m0 − m1, d = 2 (P[i] − P[i+1]) + m0 + m1.
        for (std::size_t i = 1; i + 2 < n; ++i)
            add(P[i], lin(0.5, P[i + 1], -0.5, P[i - 1]),
                lin(1.0, P[i - 1], -2.5, P[i], 2.0, P[i + 1], -0.5, P[i + 2]),
                lin(-0.5, P[i - 1], 1.5, P[i], -1.5, P[i + 1], 0.5, P[i + 2]), P[i], P[i + 1]);
        break;
    case LatheSpline::bezier:
        // Bernstein to power basis: a = P0, b = 3 (P1 − P0), c = 3 (P0 − 2 P1 + P2),
        // d = −P0 + 3 P1 − 3 P2 + P3.
        for (std::size_t i = 0; i + 3 < n; i += 4)
            add(P[i], lin(3, P[i + 1], -3, P[i]), lin(3, P[i], -6, P[i + 1], 3, P[i + 2]),
                lin(-1, P[i], 3, P[i + 1], -3, P[i + 2], 1, P[i + 3]), P[i], P[i + 3]);
        break;
    }
    p.r_min = P.empty() ? 0.0 : P[0][0];
    for (const Point& q : P) p.r_min = std::min(p.r_min, q[0]);
    bool chained = true;
    for (std::size_t i = 0; i < p.segments.size(); ++i) {
        LatheSegment& s = p.segments[i];
        double r_lo, r_hi;
        extent(s.r, r_lo, r_hi);
        extent(s.y, s.y_lo, s.y_hi);
        s.r_max = std::max(std::fabs(r_lo), std::fabs(r_hi));
        if (i + 1 < p.segments.size()) {
            s.joins_next = ends[i][1] == ends[i + 1][0];
            chained = chained && s.joins_next;
        }
        p.r_max = i ? std::max(p.r_max, s.r_max) : s.r_max;
        p.y_lo = i ? std::min(p.y_lo, s.y_lo) : s.y_lo;
        p.y_hi = i ? std::max(p.y_hi, s.y_hi) : s.y_hi;
    }
    if (!p.segments.empty()) {
        const Point a = ends.front()[0], b = ends.back()[1];
        p.closed = chained && (a == b || (a[0] == 0.0 && b[0] == 0.0));
    }
    return p;
}

} // namespace glint
