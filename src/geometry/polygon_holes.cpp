// An outline with holes, triangulated by bridging each hole into the outline and clipping ears
// (Eberly, "Triangulation by Ear Clipping", 2002, §5 "Polygons with Holes").
#include "glint/geometry/polygon.h"
#include "polygon_2d.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

namespace glint {

using namespace polygon2d;

namespace {

double signed_area(const std::vector<Point2>& p, std::size_t first, std::size_t count) {
    double a = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const Point2& u = p[first + i];
        const Point2& v = p[first + (i + 1) % count];
        a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * a;
}

// Whether q lies strictly inside the loop p[first .. first + count) by the crossing rule, and not
// on it (on an edge counts as outside, so a hole touching the outline is refused).
bool strictly_inside(const std::vector<Point2>& p, std::size_t first, std::size_t count,
                     const Point2& q) {
    bool inside = false;
    for (std::size_t i = 0; i < count; ++i) {
        const Point2& a = p[first + i];
        const Point2& b = p[first + (i + 1) % count];
        const double c = cross(a, b, q);
        if (c == 0.0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
            std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y))
            return false; // on the edge
        if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y))
            inside = !inside;
    }
    return inside;
}

// Whether an edge of loop A meets an edge of loop B (crossing or touching).
bool loops_meet(const std::vector<Point2>& p, std::size_t a0, std::size_t an, std::size_t b0,
                std::size_t bn) {
    for (std::size_t i = 0; i < an; ++i) {
        const Point2& a = p[a0 + i];
        const Point2& b = p[a0 + (i + 1) % an];
        for (std::size_t j = 0; j < bn; ++j) {
            const Point2& c = p[b0 + j];
            const Point2& d = p[b0 + (j + 1) % bn];
            if (segments_intersect(a, b, c, d)) return true;
            // Touching: an endpoint on the other segment.
            for (const auto& [x, s0, s1] : {std::tuple{a, c, d}, std::tuple{b, c, d},
                                            std::tuple{c, a, b}, std::tuple{d, a, b}})
                if (cross(s0, s1, x) == 0.0 && std::min(s0.x, s1.x) <= x.x &&
                    x.x <= std::max(s0.x, s1.x) && std::min(s0.y, s1.y) <= x.y &&
                    x.y <= std::max(s0.y, s1.y))
                    return true;
        }
    }
    return false;
}

// The distance from q to the segment ab.
double segment_distance(const Point2& q, const Point2& a, const Point2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t =
        l2 > 0.0 ? std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(q.x - a.x - t * dx, q.y - a.y - t * dy);
}

// Whether q is within `tol` of the loop's boundary.
bool near_loop(const std::vector<Point2>& p, std::size_t first, std::size_t count, const Point2& q,
               double tol) {
    for (std::size_t i = 0; i < count; ++i)
        if (segment_distance(q, p[first + i], p[first + (i + 1) % count]) <= tol) return true;
    return false;
}

// Joins the hole ring `hole` (clockwise) into `ring` (counter-clockwise) at a mutually visible
// pair of vertices (Eberly §5): the hole's rightmost vertex M, and the vertex of `ring` its +x
// ray sees, or the reflex vertex inside the triangle that would hide it, closest in angle.
bool bridge(const std::vector<Point2>& p, std::vector<std::uint32_t>& ring,
            const std::vector<std::uint32_t>& hole) {
    std::size_t m_at = 0;
    for (std::size_t i = 1; i < hole.size(); ++i)
        if (p[hole[i]].x > p[hole[m_at]].x) m_at = i;
    const Point2 m = p[hole[m_at]];
    // The nearest edge the ray M + t·(1, 0), t > 0, crosses.
    double best_x = INFINITY;
    std::size_t visible = ring.size();
    for (std::size_t k = 0; k < ring.size(); ++k) {
        const Point2& a = p[ring[k]];
        const Point2& b = p[ring[(k + 1) % ring.size()]];
        if (std::min(a.y, b.y) > m.y || std::max(a.y, b.y) < m.y) continue; // not at M's height
        if (a.y == b.y) continue; // along the ray: its endpoints are met by the edges around
        const double x = a.x + (m.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (!(x > m.x) || x >= best_x) continue;
        best_x = x;
        // The endpoint hit, or the endpoint with the larger x.
        if (x == a.x && a.y == m.y)
            visible = k;
        else if (x == b.x && b.y == m.y)
            visible = (k + 1) % ring.size();
        else
            visible = a.x > b.x ? k : (k + 1) % ring.size();
    }
    if (visible == ring.size()) return false;
    const Point2 hit{best_x, m.y};
    const Point2 pv = p[ring[visible]];
    if (!(pv == hit)) {
        // A reflex vertex of the ring inside the triangle (M, hit, P) would hide P: take the one
        // whose direction from M is closest to +x (and the nearest on a tie).
        double best_slope = INFINITY, best_distance = INFINITY;
        const Point2 a = m, b = hit.y < pv.y ? hit : pv, c = hit.y < pv.y ? pv : hit;
        for (std::size_t k = 0; k < ring.size(); ++k) {
            const Point2& q = p[ring[k]];
            if (q == pv) continue;
            const Point2& prev = p[ring[(k + ring.size() - 1) % ring.size()]];
            const Point2& next = p[ring[(k + 1) % ring.size()]];
            if (cross(prev, q, next) >= 0.0) continue; // not reflex
            if (!in_triangle(q, a, b, c)) continue;
            const double slope = std::fabs(q.y - m.y) / (q.x - m.x);
            const double distance = std::hypot(q.x - m.x, q.y - m.y);
            if (slope < best_slope || (slope == best_slope && distance < best_distance)) {
                best_slope = slope;
                best_distance = distance;
                visible = k;
            }
        }
    }
    // ring[..visible], M, the hole round to M again, ring[visible] again, ring[visible + 1..].
    std::vector<std::uint32_t> joined(ring.begin(),
                                      ring.begin() + static_cast<std::ptrdiff_t>(visible) + 1);
    for (std::size_t i = 0; i <= hole.size(); ++i) joined.push_back(hole[(m_at + i) % hole.size()]);
    joined.insert(joined.end(), ring.begin() + static_cast<std::ptrdiff_t>(visible), ring.end());
    ring = std::move(joined);
    return true;
}

} // namespace

Triangulation triangulate_polygon(const std::vector<Vec3d>& outline,
                                  const std::vector<std::vector<Vec3d>>& holes) {
    Triangulation result = triangulate_polygon(outline);
    if (!result.problem.empty() || holes.empty()) return result;
    result.indices.clear();
    const Vec3d unit = newell_normal(outline).normalized();
    double extent = 0.0;
    for (const Vec3d& v : outline) extent = std::max(extent, (v - outline[0]).length());
    for (std::size_t h = 0; h < holes.size(); ++h) {
        const Triangulation t = triangulate_polygon(holes[h]);
        if (!t.problem.empty()) {
            result.problem = "hole " + std::to_string(h) + " " + t.problem;
            return result;
        }
        for (std::size_t i = 0; i < holes[h].size(); ++i) {
            const double d = std::fabs(unit.dot(holes[h][i] - outline[0]));
            if (d > 1e-6 * extent) {
                std::ostringstream s;
                s << "hole " << h << " is not in the outline's plane (vertex " << i << " is " << d
                  << " from it)";
                result.problem = s.str();
                return result;
            }
        }
    }
    // Every loop in the outline's projection plane; the outline counter-clockwise, each hole
    // clockwise.
    const Projection project(unit);
    std::vector<Point2> p;
    std::vector<std::size_t> first{0};
    for (const Vec3d& v : outline) p.push_back(project(v));
    for (const auto& hole : holes) {
        first.push_back(p.size());
        for (const Vec3d& v : hole) p.push_back(project(v));
    }
    first.push_back(p.size());
    const auto count = [&](std::size_t loop) { return first[loop + 1] - first[loop]; };
    for (std::size_t h = 1; h <= holes.size(); ++h) {
        const std::string name = "hole " + std::to_string(h - 1);
        for (std::size_t i = first[h]; i < first[h + 1]; ++i)
            if (!strictly_inside(p, 0, count(0), p[i])) {
                result.problem = name + " is not strictly inside the outline (vertex " +
                                 std::to_string(i - first[h]) + " is not)";
                return result;
            }
        if (loops_meet(p, 0, count(0), first[h], count(h))) {
            result.problem = name + " touches or crosses the outline";
            return result;
        }
        for (std::size_t g = 1; g < h; ++g)
            if (loops_meet(p, first[g], count(g), first[h], count(h)) ||
                strictly_inside(p, first[g], count(g), p[first[h]]) ||
                strictly_inside(p, first[h], count(h), p[first[g]])) {
                result.problem = name + " touches, crosses or nests with hole " +
                                 std::to_string(g - 1) + " (expected holes apart from each other)";
                return result;
            }
    }
    std::vector<std::uint32_t> ring(count(0));
    std::iota(ring.begin(), ring.end(), 0u);
    // Holes reaching farthest in +x first, so each bridge stays clear of the holes still to come.
    std::vector<std::size_t> order(holes.size());
    std::iota(order.begin(), order.end(), std::size_t(1));
    const auto max_x = [&](std::size_t h) {
        double x = -INFINITY;
        for (std::size_t i = first[h]; i < first[h + 1]; ++i) x = std::max(x, p[i].x);
        return x;
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return max_x(a) > max_x(b); });
    for (std::size_t h : order) {
        std::vector<std::uint32_t> hole(count(h));
        std::iota(hole.begin(), hole.end(), static_cast<std::uint32_t>(first[h]));
        if (signed_area(p, first[h], count(h)) > 0.0) std::reverse(hole.begin(), hole.end());
        if (!bridge(p, ring, hole)) {
            result.problem = "hole " + std::to_string(h - 1) + " cannot be joined to the outline";
            return result;
        }
    }
    if (!clip_ears(p, std::move(ring), result.indices))
        result.problem = "cannot be triangulated with its holes (no ear found)";
    return result;
}

std::vector<PolygonRegion> even_odd_regions(const std::vector<std::vector<Vec3d>>& loops,
                                            std::string& problem) {
    std::vector<PolygonRegion> regions;
    if (loops.empty()) return regions;
    // The plane of the largest loop (by Newell's area) projects them all.
    std::size_t largest = 0;
    for (std::size_t i = 1; i < loops.size(); ++i)
        if (newell_normal(loops[i]).length() > newell_normal(loops[largest]).length()) largest = i;
    const Vec3d n = newell_normal(loops[largest]);
    if (!(n.length() > 0.0)) {
        problem = "has zero area";
        return regions;
    }
    const Projection project(n.normalized());
    std::vector<Point2> p;
    std::vector<std::size_t> first;
    for (const auto& loop : loops) {
        first.push_back(p.size());
        for (const Vec3d& v : loop) p.push_back(project(v));
    }
    first.push_back(p.size());
    const auto count = [&](std::size_t i) { return first[i + 1] - first[i]; };
    const std::size_t k = loops.size();
    // Touching is judged to 1e-9 of the polygon's size: the manual's example puts vertices on
    // an edge as decimals, (0.7, 0.3) on x + y = 1, which binary doubles miss by 6e-17.
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (const Point2& q : p) {
        lo_x = std::min(lo_x, q.x);
        hi_x = std::max(hi_x, q.x);
        lo_y = std::min(lo_y, q.y);
        hi_y = std::max(hi_y, q.y);
    }
    const double tol = 1e-9 * std::hypot(hi_x - lo_x, hi_y - lo_y);
    // contains[i][j]: loop j lies inside loop i (a vertex of it does, clear of i's boundary;
    // with no edges crossing, all of it then does).
    std::vector<std::vector<bool>> contains(k, std::vector<bool>(k, false));
    std::vector<int> depth(k, 0);
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j < k; ++j) {
            if (i == j) continue;
            for (std::size_t v = first[j]; v < first[j + 1] && !contains[i][j]; ++v)
                contains[i][j] = !near_loop(p, first[i], count(i), p[v], tol) &&
                                 strictly_inside(p, first[i], count(i), p[v]);
            depth[j] += contains[i][j];
        }
    // Loops side by side may touch (the manual's own example puts a vertex of three small
    // triangles on the big one's edge); nested ones must not, since a hole is bridged into its
    // outline, and none may cross.
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = i + 1; j < k; ++j) {
            if (!loops_meet(p, first[i], count(i), first[j], count(j))) continue;
            bool crossing = false;
            for (std::size_t a = 0; a < count(i) && !crossing; ++a)
                for (std::size_t b = 0; b < count(j) && !crossing; ++b) {
                    // A crossing with an endpoint within tol of the other edge is a touch.
                    const Point2 &a0 = p[first[i] + a], &a1 = p[first[i] + (a + 1) % count(i)];
                    const Point2 &b0 = p[first[j] + b], &b1 = p[first[j] + (b + 1) % count(j)];
                    crossing =
                        segments_intersect(a0, a1, b0, b1) && segment_distance(a0, b0, b1) > tol &&
                        segment_distance(a1, b0, b1) > tol && segment_distance(b0, a0, a1) > tol &&
                        segment_distance(b1, a0, a1) > tol;
                }
            if (crossing || contains[i][j] || contains[j][i]) {
                problem = "has sub-polygons " + std::to_string(i) + " and " + std::to_string(j) +
                          (crossing ? " that cross" : " that touch, one inside the other") +
                          " (glint needs them apart, or one inside the other without touching)";
                return regions;
            }
        }
    std::vector<std::size_t> region_of(k, k);
    for (std::size_t i = 0; i < k; ++i)
        if (depth[i] % 2 == 0) {
            region_of[i] = regions.size();
            regions.push_back(PolygonRegion{loops[i], {}});
        }
    for (std::size_t j = 0; j < k; ++j) {
        if (depth[j] % 2 == 0) continue;
        // The loop right around it: the container one level up.
        for (std::size_t i = 0; i < k; ++i)
            if (contains[i][j] && depth[i] == depth[j] - 1) {
                regions[region_of[i]].holes.push_back(loops[j]);
                break;
            }
    }
    return regions;
}

} // namespace glint
