#pragma once
// Root isolation for the depressed quartic f(s) = s⁴ + p s² + q s + c of the torus
// (solid_torus.cpp): f is monotonic between consecutive roots of f′ = 4s³ + 2p s + q, whose own
// roots lie between those of f″ = 12 s² + 2p (closed form), so the turning points of f split an
// interval into pieces holding at most one root of f each — Collins & Akritas's isolation by the
// derivative sequence, here for degree 4. Each root is then found by a safeguarded Newton
// iteration (bisection whenever Newton leaves the bracket). Unlike Ferrari's or Descartes's
// closed forms, nothing can lose a root to cancellation in a resolvent cubic: a root is
// reported only where the function itself changes sign.
#include <cmath>
#include <limits>

namespace glint::solid_detail {

// The turning points of s⁴ + p s² + q s + c inside [lo, hi] (roots of its derivative),
// ascending; returns how many (at most 3).
int depressed_quartic_turns(double p, double q, double lo, double hi, double turns[3]);

// All real roots of s⁴ + p s² + q s + c inside [lo, hi], ascending; returns how many. A double
// root without a sign change (a tangent line) is not reported: a crossing of zero width.
int depressed_quartic_roots(double p, double q, double c, double lo, double hi, double roots[4]);

// The root of f in [lo, hi], where f(lo) = f_lo and f(hi) have opposite signs and f is
// monotonic; `f(x, value, derivative)`.
template <class F> double bracketed_root(const F& f, double lo, double hi, double f_lo) {
    double x = 0.5 * (lo + hi);
    for (int i = 0; i < 200; ++i) {
        double fx, dfx;
        f(x, fx, dfx);
        if (fx == 0.0) return x;
        if ((fx < 0.0) == (f_lo < 0.0))
            lo = x;
        else
            hi = x;
        double next = x - fx / dfx;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi); // Newton left the bracket
        if (std::fabs(next - x) <= 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(x) ||
            next == lo || next == hi)
            return next;
        x = next;
    }
    return x;
}

// The roots of g in [lo, hi] given the points where g may turn (ascending): one per piece
// whose ends differ in sign.
template <class F>
int roots_between(const F& g, const double* turns, int n_turns, double lo, double hi, double* out) {
    double edges[8]; // up to 6 turns (a degree-7 g at most) and the two ends
    int n = 0;
    edges[n++] = lo;
    for (int i = 0; i < n_turns; ++i)
        if (turns[i] > lo && turns[i] < hi) edges[n++] = turns[i];
    edges[n++] = hi;
    int count = 0;
    double g0, dg;
    g(edges[0], g0, dg);
    for (int i = 0; i + 1 < n; ++i) {
        double g1;
        g(edges[i + 1], g1, dg);
        if (g0 == 0.0) {
            if (count == 0 || out[count - 1] != edges[i]) out[count++] = edges[i];
        } else if ((g0 < 0.0) != (g1 < 0.0) && g1 != 0.0) {
            out[count++] = bracketed_root(g, edges[i], edges[i + 1], g0);
        }
        g0 = g1;
    }
    if (g0 == 0.0 && (count == 0 || out[count - 1] != edges[n - 1])) out[count++] = edges[n - 1];
    return count;
}

} // namespace glint::solid_detail
