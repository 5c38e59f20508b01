#include "glint/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace glint {

namespace {

struct Point2 {
    double x, y;
};

double cross(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Proper or touching intersection of segments ab and cd, excluding shared endpoints.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b);
    const double d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
           d4 != 0;
}

// Closed triangle containment; used to reject ears that contain another vertex.
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
    return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

} // namespace

Vec3d newell_normal(const std::vector<Vec3d>& v) {
    Vec3d n(0.0);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3d& a = v[i];
        const Vec3d& b = v[(i + 1) % v.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

Triangulation triangulate_polygon(const std::vector<Vec3d>& vertices) {
    Triangulation result;
    const std::size_t n = vertices.size();
    if (n < 3) {
        result.problem = "has " + std::to_string(n) + " vertices (expected at least 3)";
        return result;
    }
    // The supporting plane: vertex 0, the vertex farthest from it, and the vertex farthest from
    // the line through those two. Unlike the Newell normal this is defined for outlines whose
    // signed areas cancel (a bow-tie), so such outlines are reported as self-intersecting.
    const Vec3d& a = vertices[0];
    std::size_t far_vertex = 0, wide_vertex = 0;
    double extent = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        const double d = (vertices[i] - a).length();
        if (d > extent) {
            extent = d;
            far_vertex = i;
        }
    }
    Vec3d plane_normal(0.0);
    for (std::size_t i = 1; i < n; ++i) {
        const Vec3d c = (vertices[far_vertex] - a).cross(vertices[i] - a);
        if (c.length() > plane_normal.length()) {
            plane_normal = c;
            wide_vertex = i;
        }
    }
    if (!(plane_normal.length() > 1e-12 * extent * extent)) {
        result.problem = "has zero area (all its vertices are collinear or repeated)";
        return result;
    }
    // A vertex equal to the one before it (or the last equal to the first, as outlines exported
    // closed are written) makes a zero-length edge, on which ear clipping finds no ear; say so
    // rather than "no ear found".
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t prev = (i + n - 1) % n;
        if (vertices[i] == vertices[prev]) {
            const std::size_t first = std::min(i, prev), second = std::max(i, prev);
            result.problem = "has a repeated vertex: vertex " + std::to_string(second) +
                             " equals vertex " + std::to_string(first) +
                             " (expected consecutive vertices to differ; the outline closes by "
                             "itself, so the first vertex is not repeated at the end)";
            return result;
        }
    }
    const Vec3d unit_plane = plane_normal.normalized();
    for (std::size_t i = 0; i < n; ++i) {
        const double distance = std::fabs(unit_plane.dot(vertices[i] - a));
        if (distance > 1e-6 * extent) {
            std::ostringstream s;
            s << "is not planar (vertex " << i << " is " << distance
              << " from the plane of vertices 0, " << far_vertex << ", " << wide_vertex << ")";
            result.problem = s.str();
            return result;
        }
    }
    // Orientation follows the winding (Newell's normal); for a cancelling outline any works,
    // since the crossing test below rejects it.
    const Vec3d newell = newell_normal(vertices);
    const Vec3d unit = newell.dot(unit_plane) < 0.0 ? -unit_plane : unit_plane;

    // Project onto the plane of the two axes other than the normal's dominant one, keeping the
    // orientation counter-clockwise so that ears have positive cross products.
    int drop = 0;
    if (std::fabs(unit.y) > std::fabs(unit[drop])) drop = 1;
    if (std::fabs(unit.z) > std::fabs(unit[drop])) drop = 2;
    const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
    const bool flip = unit[drop] < 0;
    std::vector<Point2> p(n);
    for (std::size_t i = 0; i < n; ++i) {
        p[i] = {vertices[i][ax], vertices[i][ay]};
        if (flip) p[i].y = -p[i].y;
    }

    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) continue;
            if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
                result.problem = "is self-intersecting (edge " + std::to_string(i) +
                                 " crosses edge " + std::to_string(j) + ")";
                return result;
            }
        }
    }

    if (!(newell.length() > 1e-12 * extent * extent)) {
        result.problem = "has zero area";
        return result;
    }

    std::vector<std::uint32_t> remaining(n);
    for (std::size_t i = 0; i < n; ++i) remaining[i] = static_cast<std::uint32_t>(i);
    while (remaining.size() > 3) {
        const std::size_t m = remaining.size();
        bool clipped = false;
        for (std::size_t i = 0; i < m && !clipped; ++i) {
            const std::uint32_t ia = remaining[(i + m - 1) % m], ib = remaining[i],
                                ic = remaining[(i + 1) % m];
            if (cross(p[ia], p[ib], p[ic]) <= 0) continue; // reflex or degenerate corner
            bool contains = false;
            for (std::uint32_t other : remaining) {
                if (other == ia || other == ib || other == ic) continue;
                if (in_triangle(p[other], p[ia], p[ib], p[ic])) {
                    contains = true;
                    break;
                }
            }
            if (contains) continue;
            result.indices.insert(result.indices.end(), {ia, ib, ic});
            remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) {
            result.indices.clear();
            result.problem = "cannot be triangulated (no ear found; is the outline simple?)";
            return result;
        }
    }
    result.indices.insert(result.indices.end(), {remaining[0], remaining[1], remaining[2]});
    return result;
}

} // namespace glint
