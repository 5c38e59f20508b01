#pragma once
// The planar helpers of polygon triangulation (polygon.cpp, polygon_holes.cpp): points in the
// polygon's projection plane, orientation, segment crossing and triangle containment.
#include "glint/core/math.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace glint::polygon2d {

struct Point2 {
    double x, y;
    bool operator==(const Point2&) const = default;
};

inline double cross(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Proper or touching intersection of segments ab and cd, excluding shared endpoints.
inline bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b);
    const double d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
           d4 != 0;
}

// Closed triangle containment (a, b, c counter-clockwise); used to reject ears that contain
// another vertex.
inline bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
    return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// The projection onto the plane of the two axes other than the unit normal's dominant one,
// oriented so that an outline wound counter-clockwise about the normal stays counter-clockwise.
struct Projection {
    int ax = 0, ay = 1;
    bool flip = false;
    explicit Projection(const Vec3d& unit) {
        int drop = 0;
        if (std::fabs(unit.y) > std::fabs(unit[drop])) drop = 1;
        if (std::fabs(unit.z) > std::fabs(unit[drop])) drop = 2;
        ax = (drop + 1) % 3;
        ay = (drop + 2) % 3;
        flip = unit[drop] < 0;
    }
    Point2 operator()(const Vec3d& v) const { return {v[ax], flip ? -v[ay] : v[ay]}; }
};

// Ear clipping (Eberly 2002, §2) of the ring of indices into p, counter-clockwise: three
// indices per triangle appended to `indices`; false (and `indices` cleared) when no ear is left.
// A vertex at the same place as an ear's corner does not block it (a bridge's two copies).
bool clip_ears(const std::vector<Point2>& p, std::vector<std::uint32_t> ring,
               std::vector<std::uint32_t>& indices);

} // namespace glint::polygon2d
