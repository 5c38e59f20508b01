#include "glint/geometry/transform.h"

#include <Imath/ImathMatrixAlgo.h>

#include <algorithm>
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

namespace {

// The largest singular value of a 3x3 matrix: the square root of the largest eigenvalue of AᵀA
// (Jacobi's method on the symmetric AᵀA, accurate for the largest eigenvalue).
double largest_singular_value(const Imath::M33d& a) {
    Imath::M33d ata = a.transposed() * a;
    Imath::V3d eigenvalues;
    Imath::M33d vectors;
    Imath::jacobiEigenSolver(ata, eigenvalues, vectors);
    const double top = std::max({eigenvalues.x, eigenvalues.y, eigenvalues.z});
    return std::sqrt(std::max(top, 0.0));
}

} // namespace

void scale_range(const Mat4d& m, double& smallest, double& largest) {
    Imath::M33d a;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = m[i][j];
    largest = largest_singular_value(a);
    const double det = a.determinant();
    if (det == 0.0 || !std::isfinite(det)) {
        smallest = 0.0;
        return;
    }
    // The inverse as adjugate / determinant, in double (no singularity threshold).
    Imath::M33d inverse;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            inverse[j][i] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
        }
    const double inverse_largest = largest_singular_value(inverse);
    smallest = inverse_largest > 0.0 ? 1.0 / inverse_largest : 0.0;
}

double scale_out_of_range(const Mat4d& m) {
    double smallest = 0.0, largest = 0.0;
    scale_range(m, smallest, largest);
    if (smallest == 0.0) return 0.0;
    if (smallest < k_min_transform_scale) return smallest;
    if (largest > k_max_transform_scale) return largest;
    return 0.0;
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
