// Evaluation and ray substitution of the implicit polynomials of glint/geometry/polynomial.h.
#include "glint/geometry/polynomial.h"

namespace glint {

double poly_value(const Polynomial3& f, const Vec3d& p, Vec3d* gradient) {
    const int n = f.order;
    // Powers 0 … n of each coordinate; the term x^i y^j z^k is a product of three of them, and
    // its partial derivatives lower one exponent (i x^(i−1) y^j z^k, …).
    double xp[k_max_poly_order + 1], yp[k_max_poly_order + 1], zp[k_max_poly_order + 1];
    xp[0] = yp[0] = zp[0] = 1.0;
    for (int e = 1; e <= n; ++e) {
        xp[e] = xp[e - 1] * p.x;
        yp[e] = yp[e - 1] * p.y;
        zp[e] = zp[e - 1] * p.z;
    }
    double value = 0.0;
    Vec3d g(0.0);
    int term = 0;
    for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j)
            for (int k = n - i - j; k >= 0; --k) {
                const double a = f.c[term++];
                if (a == 0.0) continue;
                value += a * xp[i] * yp[j] * zp[k];
                if (!gradient) continue;
                if (i > 0) g.x += a * i * xp[i - 1] * yp[j] * zp[k];
                if (j > 0) g.y += a * j * xp[i] * yp[j - 1] * zp[k];
                if (k > 0) g.z += a * k * xp[i] * yp[j] * zp[k - 1];
            }
    if (gradient) *gradient = g;
    return value;
}

void poly_on_line(const Polynomial3& f, const Vec3d& o, const Vec3d& d, double* out) {
    const int n = f.order;
    // Along the line each coordinate is o_a + s d_a, and by the binomial theorem
    // (o_a + s d_a)^e = Σ_m C(e, m) o_a^(e−m) d_a^m s^m: pw[a][e][m] holds that coefficient. A
    // term x^i y^j z^k is then the product of three such polynomials in s (a convolution of
    // their coefficient lists), and g(s) = f(o + s d) the sum of the terms times their
    // coefficients: an exact expansion, rounded only in its products and sums.
    constexpr int N = k_max_poly_order + 1;
    double pw[3][N][N] = {};
    for (int a = 0; a < 3; ++a) {
        pw[a][0][0] = 1.0;
        for (int e = 1; e <= n; ++e)
            for (int m = 0; m <= e; ++m) // (o + s d)^e = (o + s d)^(e−1) · (o + s d)
                pw[a][e][m] = (m < e ? pw[a][e - 1][m] * o[a] : 0.0) +
                              (m > 0 ? pw[a][e - 1][m - 1] * d[a] : 0.0);
    }
    for (int m = 0; m <= n; ++m) out[m] = 0.0;
    int term = 0;
    for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j)
            for (int k = n - i - j; k >= 0; --k) {
                const double a = f.c[term++];
                if (a == 0.0) continue;
                double xy[N] = {};
                for (int u = 0; u <= i; ++u)
                    for (int v = 0; v <= j; ++v) xy[u + v] += pw[0][i][u] * pw[1][j][v];
                for (int u = 0; u <= i + j; ++u)
                    for (int w = 0; w <= k; ++w) out[u + w] += a * xy[u] * pw[2][k][w];
            }
}

} // namespace glint
