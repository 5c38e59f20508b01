// Bounding box of a convex polyhedron by vertex enumeration (glint/geometry/convex_bounds.h).
#include "glint/geometry/convex_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

namespace {

constexpr double k_eps = std::numeric_limits<double>::epsilon();
// Stand-in faces for the box's infinite sides: a vertex on one of them means the polyhedron
// reaches 1e30, i.e. it is unbounded there (every real offset is below k_max_offset).
constexpr double k_far = 1e30;
constexpr double k_max_offset = 1e25;
// Three unit normals whose determinant is below this define no vertex worth solving for: a
// parallel pair (opposite faces of a hexagon, rotated by 180° and so off by one ulp) gives
// det ≈ 1e-16 and a "vertex" 1e16 away that is pure rounding. A real vertex that only such a
// triple defines is the tip of a needle of aspect ratio beyond 1e9.
constexpr double k_min_det = 1e-9;

struct Face {
    Vec3d n; // unit
    double c;
    bool stand_in; // an infinite side of the box
};

double max_abs(const Vec3d& v) {
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

} // namespace

bool tighten_box_by_half_spaces(const std::vector<HalfSpace>& half_spaces, Vec3d& lower,
                                Vec3d& upper) {
    if (half_spaces.empty() || half_spaces.size() > k_max_bounding_half_spaces) return false;
    std::vector<Face> faces;
    for (const HalfSpace& h : half_spaces) {
        const double len = h.n.length();
        // n = 0 is all space or none; a huge offset would reach the stand-in faces.
        if (!(len > 0.0) || !std::isfinite(len) || !(std::fabs(h.c / len) <= k_max_offset))
            return false;
        faces.push_back({h.n / len, h.c / len, false});
    }
    for (int i = 0; i < 3; ++i) {
        if (!(lower[i] <= upper[i])) return false; // empty already (or NaN): nothing to tighten
        Vec3d e(0.0);
        e[i] = 1.0;
        for (const double side : {-1.0, 1.0}) {
            const double at = side < 0.0 ? lower[i] : upper[i];
            if (std::isinf(at))
                faces.push_back({e * side, k_far, true});
            else if (std::fabs(at) <= k_max_offset)
                faces.push_back({e * side, side * at, false});
            else
                return false;
        }
    }
    Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool found = false;
    const std::size_t m = faces.size();
    for (std::size_t a = 0; a < m; ++a) {
        for (std::size_t b = a + 1; b < m; ++b) {
            const Vec3d ab = faces[a].n.cross(faces[b].n);
            for (std::size_t c = b + 1; c < m; ++c) {
                const Face &fa = faces[a], &fb = faces[b], &fc = faces[c];
                const double det = fc.n.dot(ab);
                if (!(std::fabs(det) >= k_min_det)) continue;
                // Cramer's rule for n_a·v = c_a, n_b·v = c_b, n_c·v = c_c.
                const Vec3d v =
                    (fb.n.cross(fc.n) * fa.c + fc.n.cross(fa.n) * fb.c + ab * fc.c) / det;
                // Its rounding error (each coordinate): a few eps of the numerator's terms and of
                // the determinant's, over |det| (Higham, "Accuracy and Stability of Numerical
                // Algorithms", 2nd ed., §3.1 on inner products), with a 16-fold margin.
                const double scale = std::max({std::fabs(fa.c), std::fabs(fb.c), std::fabs(fc.c)});
                const double err = 64.0 * k_eps * (3.0 * scale + max_abs(v)) / std::fabs(det);
                bool inside = true;
                for (std::size_t j = 0; j < m && inside; ++j) {
                    if (j == a || j == b || j == c) continue;
                    const double slack =
                        2.0 * err + 8.0 * k_eps * (std::fabs(faces[j].c) + 2.0 * max_abs(v));
                    inside = faces[j].n.dot(v) - faces[j].c <= slack;
                }
                if (!inside) continue;
                if (fa.stand_in || fb.stand_in || fc.stand_in) return false; // unbounded
                found = true;
                for (int i = 0; i < 3; ++i) {
                    lo[i] = std::min(lo[i], v[i] - err);
                    hi[i] = std::max(hi[i], v[i] + err);
                }
            }
        }
    }
    if (!found) return false; // empty, or only needle tips: keep what the caller had
    bool changed = false;
    for (int i = 0; i < 3; ++i) {
        if (lo[i] > lower[i]) {
            lower[i] = lo[i];
            changed = true;
        }
        if (hi[i] < upper[i]) {
            upper[i] = hi[i];
            changed = true;
        }
    }
    return changed;
}

} // namespace glint
