// A closed triangle mesh as a CSG leaf (glint/geometry/mesh_solid.h): the query names the
// triangles a line meets, the crossings are computed here in double precision and merged where
// the line passes through an edge or a vertex several triangles share.
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/solid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

struct LineHit {
    double s;
    Vec3d normal; // object space, the triangle's winding normal, not unit
    int facing;   // the sign of normal·d
};

// The range [s0, s1] of o + s·d inside the box (Kay & Kajiya's slabs), padded by a millionth of
// the box's size so a crossing on a face is never cut; false when the line misses it.
bool line_in_box(const Vec3d& lo, const Vec3d& hi, const Vec3d& o, const Vec3d& d, double& s0,
                 double& s1) {
    const double pad = 1e-6 * (hi - lo).length() + 1e-300;
    s0 = -k_inf;
    s1 = k_inf;
    for (int i = 0; i < 3; ++i) {
        const double a = lo[i] - pad, b = hi[i] + pad;
        if (d[i] == 0.0) {
            if (o[i] < a || o[i] > b) return false;
            continue;
        }
        double ta = (a - o[i]) / d[i], tb = (b - o[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        s0 = std::max(s0, ta);
        s1 = std::min(s1, tb);
    }
    return s0 <= s1;
}

// The crossings of o + s·d with s in [s_lo, s_hi] (object space), sorted, merged: the
// triangles met at one point (to a billionth of the box's size along the line) are one
// crossing when they face the same way on balance (the line passes through a shared edge or
// vertex), none when they cancel (it touches a silhouette edge from outside).
std::vector<LineHit> line_hits(const MeshSolid& m, const TriangleLineQuery* query, const Vec3d& o,
                               const Vec3d& d, double s_lo, double s_hi) {
    std::vector<LineHit> hits;
    double b0, b1;
    if (!query || !line_in_box(m.lower, m.upper, o, d, b0, b1)) return hits;
    b0 = std::max(b0, s_lo);
    b1 = std::min(b1, s_hi);
    if (b0 > b1) return hits;
    // Embree's float ray starts at the box, where float rounding is relative to the mesh's
    // size, not the origin's distance.
    const Vec3d start = o + d * b0;
    std::vector<std::uint32_t> triangles;
    query->triangles_met(start, d, b1 - b0, triangles);
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    for (const std::uint32_t tri : triangles) {
        const Vec3d& v0 = m.vertices[m.indices[3 * tri]];
        const Vec3d& v1 = m.vertices[m.indices[3 * tri + 1]];
        const Vec3d& v2 = m.vertices[m.indices[3 * tri + 2]];
        // The line meets the triangle's plane at s = (v0 − start)·n / d·n (Möller & Trumbore
        // 1997 solve the same system by Cramer's rule); Embree has decided that it meets the
        // triangle, so the barycentrics are not tested again: at a shared edge both triangles
        // give the same s to rounding, and the merge below makes them one.
        const Vec3d n = (v1 - v0).cross(v2 - v0);
        const double dn = d.dot(n);
        if (dn == 0.0 || !std::isfinite(dn)) continue; // the line lies in the plane: no crossing
        const double s = b0 + (v0 - start).dot(n) / dn;
        if (s < s_lo || s > s_hi) continue;
        hits.push_back({s, n, dn < 0.0 ? -1 : 1});
    }
    std::sort(hits.begin(), hits.end(),
              [](const LineHit& a, const LineHit& b) { return a.s < b.s; });
    const double together = 1e-9 * (m.upper - m.lower).length() / d.length();
    std::vector<LineHit> merged;
    for (std::size_t i = 0; i < hits.size();) {
        std::size_t j = i + 1;
        int balance = hits[i].facing;
        while (j < hits.size() && hits[j].s - hits[j - 1].s <= together)
            balance += hits[j++].facing;
        if (balance != 0) {
            LineHit h = hits[i];
            for (std::size_t k = i; k < j; ++k) // a triangle facing the way the group does
                if (hits[k].facing == (balance > 0 ? 1 : -1)) h = hits[k];
            merged.push_back(h);
        }
        i = j;
    }
    return merged;
}

} // namespace

std::shared_ptr<MeshSolid> make_mesh_solid(std::vector<Vec3d> vertices,
                                           std::vector<std::uint32_t> indices,
                                           const Vec3d& inside_vector) {
    auto m = std::make_shared<MeshSolid>();
    m->vertices = std::move(vertices);
    m->indices = std::move(indices);
    m->inside_vector = inside_vector;
    m->lower = Vec3d(k_inf);
    m->upper = Vec3d(-k_inf);
    for (const Vec3d& v : m->vertices)
        for (int k = 0; k < 3; ++k) {
            m->lower[k] = std::min(m->lower[k], v[k]);
            m->upper[k] = std::max(m->upper[k], v[k]);
        }
    if (m->vertices.empty()) m->lower = m->upper = Vec3d(0.0);
    return m;
}

void mesh_solid_crossings(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                          std::vector<SolidCrossing>& out) {
    out.clear();
    const Vec3d lo = transform_point(shape.to_object, o);
    const Vec3d ld = transform_vector(shape.to_object, d);
    const std::vector<LineHit> hits =
        line_hits(*shape.mesh, shape.mesh_query.get(), lo, ld, -k_inf, k_inf);
    for (std::size_t k = 0; k < hits.size(); ++k) {
        // Parity: the line comes from outside, so even crossings enter (normal against d).
        const bool enters = k % 2 == 0;
        const Vec3d n_object = (hits[k].facing < 0) == enters ? hits[k].normal : -hits[k].normal;
        const Vec3d n = transform_normal(shape.to_object, n_object);
        const double len = n.length();
        out.push_back({hits[k].s, len > 0.0 ? n / len : Vec3d(0.0, 1.0, 0.0)});
    }
}

bool mesh_solid_inside(const SolidShape& shape, const Vec3d& p) {
    const Vec3d q = transform_point(shape.to_object, p);
    const MeshSolid& m = *shape.mesh;
    // A crossing at the point itself (s = 0) is on the surface, which is not strictly inside.
    const std::vector<LineHit> hits =
        line_hits(m, shape.mesh_query.get(), q, m.inside_vector, 0.0, k_inf);
    std::size_t count = 0;
    for (const LineHit& h : hits) count += h.s > 0.0 ? 1 : 0;
    return count % 2 == 1;
}

} // namespace glint
