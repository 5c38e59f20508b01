#pragma once
// Real roots of a univariate polynomial on an interval, by isolation down the derivative
// sequence (Collins & Akritas, "Polynomial real root isolation using Descartes' rule of signs",
// SYMSAC 1976, the derivative variant): the roots of g′ split [lo, hi] into pieces on which g is
// monotonic, so each piece holds at most one root, found by safeguarded Newton (quartic.h).
// Used by the poly solids (degree ≤ 4) and the lathe (degree ≤ 6, solid_lathe.cpp).
namespace glint::solid_detail {

inline constexpr int k_max_univariate_degree = 6;

// All sign-changing roots of Σ c[k] s^k (degree n ≤ k_max_univariate_degree) in [lo, hi],
// ascending; returns how many (at most n). A root without a sign change (a tangent) is not
// reported unless it falls exactly on a piece's end.
int univariate_roots(const double* c, int n, double lo, double hi, double* roots);

} // namespace glint::solid_detail
