#include "glint/geometry/polygon.h"

#include "polygon_2d.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace glint {

using namespace polygon2d;

namespace polygon2d {

bool clip_ears(const std::vector<Point2>& p, std::vector<std::uint32_t> ring,
               std::vector<std::uint32_t>& indices) {
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        bool clipped = false;
        for (std::size_t i = 0; i < m && !clipped; ++i) {
            const std::uint32_t ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
            if (cross(p[ia], p[ib], p[ic]) <= 0) continue; // reflex or degenerate corner
            bool contains = false;
            for (std::uint32_t other : ring) {
                // A bridge's two copies of a vertex (polygon_holes.cpp) lie on the ear's corner.
                if (p[other] == p[ia] || p[other] == p[ib] || p[other] == p[ic]) continue;
                if (in_triangle(p[other], p[ia], p[ib], p[ic])) {
                    contains = true;
                    break;
                }
            }
            if (contains) continue;
            indices.insert(indices.end(), {ia, ib, ic});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) {
            indices.clear();
            return false;
        }
    }
    indices.insert(indices.end(), {ring[0], ring[1], ring[2]});
    return true;
}

} // namespace polygon2d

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
    const Projection project(unit);
    std::vector<Point2> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = project(vertices[i]);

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

    std::vector<std::uint32_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = static_cast<std::uint32_t>(i);
    if (!clip_ears(p, std::move(ring), result.indices))
        result.problem = "cannot be triangulated (no ear found; is the outline simple?)";
    return result;
}

} // namespace glint
