#pragma once
// Geometry vector and matrix types. Imath (shipped with OpenEXR) provides them; glint only adds
// the few helpers it needs. Colour is a separate type (color.h) so shading never sees raw vectors.
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <cmath>
#include <limits>

namespace glint {

using Vec3f = Imath::V3f;
using Vec3d = Imath::V3d;
// Row-vector convention, as Imath: p' = p * M, translation in the last row.
using Mat4d = Imath::M44d;

constexpr double k_pi = 3.14159265358979323846;

inline double radians(double degrees) {
    return degrees * (k_pi / 180.0);
}

inline Vec3d to_double(const Vec3f& v) {
    return {v.x, v.y, v.z};
}
inline Vec3f to_float(const Vec3d& v) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

inline double max_abs_component(const Vec3d& v) {
    return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
}

inline bool is_finite(const Vec3d& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool is_finite(const Vec3f& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Transforms a point (w = 1) and a direction (w = 0) with a row-vector matrix.
inline Vec3d transform_point(const Mat4d& m, const Vec3d& p) {
    Vec3d out;
    m.multVecMatrix(p, out);
    return out;
}
inline Vec3d transform_vector(const Mat4d& m, const Vec3d& v) {
    Vec3d out;
    m.multDirMatrix(v, out);
    return out;
}
// Normals transform by the inverse transpose (pbrt-v4 §3.10.3); with row vectors that is
// n' = M^-1 applied from the other side.
inline Vec3d transform_normal(const Mat4d& inverse, const Vec3d& n) {
    return {inverse[0][0] * n.x + inverse[0][1] * n.y + inverse[0][2] * n.z,
            inverse[1][0] * n.x + inverse[1][1] * n.y + inverse[1][2] * n.z,
            inverse[2][0] * n.x + inverse[2][1] * n.y + inverse[2][2] * n.z};
}

} // namespace glint
