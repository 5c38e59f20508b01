#include "glint/geometry/transform.h"

#include <cmath>

namespace glint {

Mat4d translation(const Vec3d& t) {
    Mat4d m; // identity
    m[3][0] = t.x;
    m[3][1] = t.y;
    m[3][2] = t.z;
    return m;
}

Mat4d scaling(const Vec3d& s) {
    Mat4d m;
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

Mat4d rotation(const Vec3d& axis, double degrees) {
    const Vec3d k = axis.normalized();
    const double a = radians(degrees);
    const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
    // Column-vector Rodrigues matrix R; stored transposed for row vectors.
    const double r[3][3] = {
        {t * k.x * k.x + c, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
        {t * k.x * k.y + s * k.z, t * k.y * k.y + c, t * k.y * k.z - s * k.x},
        {t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, t * k.z * k.z + c},
    };
    Mat4d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[j][i] = r[i][j];
    return m;
}

bool is_similarity(const Mat4d& m, double& scale) {
    const Vec3d rows[3] = {
        {m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}};
    const double s = rows[0].length();
    constexpr double tol = 1e-9;
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(rows[i].length() - s) > tol * s) return false;
        for (int j = i + 1; j < 3; ++j)
            if (std::fabs(rows[i].dot(rows[j])) > tol * s * s) return false;
    }
    scale = s;
    return s > 0.0;
}

} // namespace glint
