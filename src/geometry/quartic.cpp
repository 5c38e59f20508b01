#include "quartic.h"

namespace glint::solid_detail {

int depressed_quartic_turns(double p, double q, double lo, double hi, double turns[3]) {
    auto df = [&](double s, double& v, double& dv) {
        v = (4.0 * s * s + 2.0 * p) * s + q;
        dv = 12.0 * s * s + 2.0 * p;
    };
    double turns2[2];
    int n2 = 0;
    if (p < 0.0) {
        const double r = std::sqrt(-p / 6.0);
        turns2[n2++] = -r;
        turns2[n2++] = r;
    }
    return roots_between(df, turns2, n2, lo, hi, turns);
}

int depressed_quartic_roots(double p, double q, double c, double lo, double hi, double roots[4]) {
    auto f = [&](double s, double& v, double& dv) {
        const double s2 = s * s;
        v = (s2 + p) * s2 + q * s + c;
        dv = (4.0 * s2 + 2.0 * p) * s + q;
    };
    double turns[3];
    const int n = depressed_quartic_turns(p, q, lo, hi, turns);
    return roots_between(f, turns, n, lo, hi, roots);
}

} // namespace glint::solid_detail
