#include "pov_degenerate.h"

#include "glint/geometry/transform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::pov {

namespace {

int equal_coordinates(const Vec3d& a, const Vec3d& b) {
    int n = 0;
    for (int i = 0; i < 3; ++i) n += a[i] == b[i];
    return n;
}

} // namespace

std::optional<std::array<Vec3d, 4>> flat_box_rectangle(const Vec3d& a, const Vec3d& b) {
    if (equal_coordinates(a, b) != 1) return std::nullopt;
    int flat = 0;
    while (a[flat] != b[flat]) ++flat;
    const int u = (flat + 1) % 3, v = (flat + 2) % 3;
    std::array<Vec3d, 4> r;
    for (Vec3d& p : r) p[flat] = a[flat];
    r[0][u] = a[u], r[0][v] = a[v];
    r[1][u] = b[u], r[1][v] = a[v];
    r[2][u] = b[u], r[2][v] = b[v];
    r[3][u] = a[u], r[3][v] = b[v];
    return r;
}

std::string invisible_reason(const Object& o) {
    if (o.kind == Object::Kind::group || o.kind == Object::Kind::csg) {
        // A union shows nothing when no part shows; an intersection lies inside each part and a
        // difference inside its first, so they show nothing when that part shows nothing.
        const bool all = o.kind == Object::Kind::group || o.csg == Object::Csg::merge;
        const std::size_t n = o.kind == Object::Kind::csg && o.csg == Object::Csg::difference
                                  ? std::min<std::size_t>(1, o.children.size())
                                  : o.children.size();
        std::string why;
        for (std::size_t i = 0; i < n; ++i) {
            std::string w = invisible_reason(*o.children[i]);
            if (all && w.empty()) return "";
            if (!all && !w.empty())
                return "its part at " + o.children[i]->loc.to_string() + ": " + w;
            if (why.empty()) why = "every part: " + w;
        }
        return all ? why : "";
    }
    if (o.kind == Object::Kind::box && equal_coordinates(o.a, o.b) >= 2)
        return "box flat in two axes (no area)";
    // Two scale factors (singular values) below the minimum: a segment or a point. The middle
    // one is |det| / (smallest · largest). One tiny factor leaves a visible rectangle in
    // POV-Ray (measured) and stays an error in glint.
    double smallest = 0.0, largest = 0.0;
    scale_range(o.transform, smallest, largest);
    const Mat4d& m = o.transform;
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    // A singular part (smallest 0) does not occur: the reader takes a scale component 0 as 1.
    if (smallest > 0.0 && largest > 0.0 &&
        std::abs(det) / (smallest * largest) < k_min_transform_scale) {
        char text[96];
        std::snprintf(text, sizeof text, "two scale factors below %.0e in its transform (%.3g)",
                      k_min_transform_scale, smallest);
        return text;
    }
    return "";
}

} // namespace glint::pov
