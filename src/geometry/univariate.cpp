#include "univariate.h"

#include "quartic.h"

namespace glint::solid_detail {

int univariate_roots(const double* c, int n, double lo, double hi, double* roots) {
    while (n > 0 && c[n] == 0.0) --n;
    if (n == 0) return 0;
    if (n == 1) {
        const double r = -c[0] / c[1];
        if (!(r >= lo && r <= hi)) return 0;
        roots[0] = r;
        return 1;
    }
    double dc[k_max_univariate_degree] = {}, turns[k_max_univariate_degree + 2] = {};
    for (int k = 0; k < n; ++k) dc[k] = (k + 1) * c[k + 1];
    const int n_turns = univariate_roots(dc, n - 1, lo, hi, turns);
    auto g = [&](double sv, double& v, double& dv) {
        v = c[n];
        dv = 0.0;
        for (int k = n - 1; k >= 0; --k) {
            dv = dv * sv + v;
            v = v * sv + c[k];
        }
    };
    return roots_between(g, turns, n_turns, lo, hi, roots);
}

} // namespace glint::solid_detail
