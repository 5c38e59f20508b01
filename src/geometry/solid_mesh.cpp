// A closed triangle mesh as a CSG leaf (glint/geometry/mesh_solid.h): the query names the
// triangles a line may meet, and which it crosses is decided here in double precision, with
// edge tests that agree between neighbouring triangles.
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

// The line o + s·d about the mesh's centre c, in Plücker form (direction d, moment (o − c) × d),
// with the two directions of its symbolic perturbation (below).
struct PluckerLine {
    Vec3d d, moment, shift1, shift2;
};

PluckerLine plucker_line(const Vec3d& o, const Vec3d& d, const Vec3d& c) {
    const Vec3d a = std::fabs(d.x) <= std::fabs(d.y) && std::fabs(d.x) <= std::fabs(d.z)
                        ? Vec3d(1, 0, 0)
                    : std::fabs(d.y) <= std::fabs(d.z) ? Vec3d(0, 1, 0)
                                                       : Vec3d(0, 0, 1);
    const Vec3d b = d.cross(a);
    return {d, (o - c).cross(d), a.cross(d), b.cross(d)};
}

// The side of the line on which the directed edge a → b passes: the sign of the permuted inner
// product of their Plücker coordinates, d·(p × q) + (q − p)·moment (Shoemake, "Plücker
// Coordinate Tutorial", Ray Tracing News 11(1), 1998; Amanatides & Choi, "Ray Tracing
// Triangular Meshes", 1995). Both triangles of an edge compute it the same way, from the edge's
// lower welded corner to its higher, and negate it for the other direction, so they always see
// opposite sides (the consistency that makes Woop, Benthin & Wald's test watertight, JCGT 2(1),
// 2013). Where the product is exactly zero (the line meets the edge, e.g. through a vertex of
// the cube at integer coordinates) the line is taken as moved by ε·a + ε²·b, a and b fixed
// directions across it (Edelsbrunner & Mücke's simulation of simplicity, ACM TOG 9(1), 1990),
// which adds ε·(q − p)·(a × d) + ε²·(q − p)·(b × d): a line through such a vertex or along a
// silhouette edge then crosses as a line beside it does. A line within rounding of a vertex
// but not exactly through it may still see its spokes' signs in an order no line gives
// (docs/extremes.md, "Known limits").
bool edge_side(const MeshSolid& m, const Vec3d& c, const PluckerLine& line, std::uint32_t a,
               std::uint32_t b) {
    std::uint32_t lo = m.welded[a], hi = m.welded[b];
    const bool reversed = lo > hi;
    if (reversed) std::swap(lo, hi);
    const Vec3d p = m.vertices[lo] - c, q = m.vertices[hi] - c;
    const Vec3d e = q - p;
    double side = line.d.dot(p.cross(q)) + e.dot(line.moment);
    if (side == 0.0) side = e.dot(line.shift1);
    if (side == 0.0) side = e.dot(line.shift2);
    return (side >= 0.0) != reversed;
}

// The crossings of o + s·d with s in [s_lo, s_hi] (object space), sorted: the triangles the
// line passes through (edge_side on all three edges alike), each at the distance to its plane.
std::vector<LineHit> line_hits(const MeshSolid& m, const TriangleLineQuery* query, const Vec3d& o,
                               const Vec3d& d, double s_lo, double s_hi) {
    std::vector<LineHit> hits;
    double b0, b1;
    if (!query || !line_in_box(m.lower, m.upper, o, d, b0, b1) || b1 < s_lo || b0 > s_hi)
        return hits;
    // Embree's float ray spans the whole box, starting at its side, where float rounding is
    // relative to the mesh's size, not the origin's distance; [s_lo, s_hi] is applied to the
    // double distances below (a ray from s_lo itself could lose a crossing just past it to the
    // rounding of its float origin).
    const Vec3d start = o + d * b0;
    std::vector<std::uint32_t> met, triangles;
    query->triangles_met(start, d, b1 - b0, met);
    // Embree decides in float, about 1e-7 of the mesh's size: near an edge it may name the
    // neighbour of the triangle the line crosses. Every triangle sharing a corner with one it
    // names is tested again, exactly as above.
    for (const std::uint32_t tri : met)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t corner = m.welded[m.indices[3 * tri + k]];
            triangles.insert(triangles.end(), m.around.begin() + m.around_first[corner],
                             m.around.begin() + m.around_first[corner + 1]);
        }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    const Vec3d c = (m.lower + m.upper) * 0.5;
    const PluckerLine line = plucker_line(o, d, c);
    for (const std::uint32_t tri : triangles) {
        const std::uint32_t* corner = &m.indices[3 * tri];
        const bool s01 = edge_side(m, c, line, corner[0], corner[1]);
        if (edge_side(m, c, line, corner[1], corner[2]) != s01 ||
            edge_side(m, c, line, corner[2], corner[0]) != s01)
            continue;
        const Vec3d& v0 = m.vertices[corner[0]];
        const Vec3d n = (m.vertices[corner[1]] - v0).cross(m.vertices[corner[2]] - v0);
        const double dn = d.dot(n);
        if (dn == 0.0 || !std::isfinite(dn)) continue; // the line lies in the plane
        // The line meets the triangle's plane n·(x − v0) = 0 at s = n·(v0 − o) / n·d (pbrt-v4
        // §6.5.3 solves the same system), from o itself: the rounding of `start` would add to s.
        const double s = (v0 - o).dot(n) / dn;
        if (s < s_lo || s > s_hi) continue;
        hits.push_back({s, n, dn < 0.0 ? -1 : 1});
    }
    std::sort(hits.begin(), hits.end(),
              [](const LineHit& a, const LineHit& b) { return a.s < b.s; });
    return hits;
}

} // namespace

std::vector<std::uint32_t> weld_by_position(const std::vector<Vec3d>& p) {
    std::vector<std::uint32_t> order(p.size()), welded(p.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    // Lexicographic, ties by index: the first of a run of equal positions is its lowest index.
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (p[a].x != p[b].x) return p[a].x < p[b].x;
        if (p[a].y != p[b].y) return p[a].y < p[b].y;
        if (p[a].z != p[b].z) return p[a].z < p[b].z;
        return a < b;
    });
    for (std::size_t i = 0; i < order.size(); ++i)
        welded[order[i]] =
            i > 0 && p[order[i]] == p[order[i - 1]] ? welded[order[i - 1]] : order[i];
    return welded;
}

std::optional<OpenEdge> find_open_edge(const std::vector<Vec3d>& vertices,
                                       const std::vector<std::uint32_t>& indices) {
    const std::vector<std::uint32_t> same = weld_by_position(vertices);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(indices.size());
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = same[indices[t + k]], b = same[indices[t + (k + 1) % 3]];
            if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if ((j - i) % 2 == 1) return OpenEdge{edges[i].first, edges[i].second, j - i};
        i = j;
    }
    return std::nullopt;
}

std::shared_ptr<MeshSolid> make_mesh_solid(std::vector<Vec3d> vertices,
                                           std::vector<std::uint32_t> indices,
                                           const Vec3d& inside_vector) {
    auto m = std::make_shared<MeshSolid>();
    m->vertices = std::move(vertices);
    m->indices = std::move(indices);
    // Unit, so that Embree's float ray is neither zero nor infinite (1e-50 or 1e300 are
    // valid directions).
    m->inside_vector = inside_vector / inside_vector.length();
    m->lower = Vec3d(k_inf);
    m->upper = Vec3d(-k_inf);
    for (const Vec3d& v : m->vertices)
        for (int k = 0; k < 3; ++k) {
            m->lower[k] = std::min(m->lower[k], v[k]);
            m->upper[k] = std::max(m->upper[k], v[k]);
        }
    if (m->vertices.empty()) m->lower = m->upper = Vec3d(0.0);
    // The triangles around each welded corner, compressed: around[around_first[c],
    // around_first[c + 1]).
    const std::size_t count = m->vertices.size();
    m->welded = weld_by_position(m->vertices);
    m->around_first.assign(count + 1, 0);
    for (const std::uint32_t v : m->indices) ++m->around_first[m->welded[v] + 1];
    for (std::size_t c = 0; c < count; ++c) m->around_first[c + 1] += m->around_first[c];
    m->around.resize(m->indices.size());
    std::vector<std::uint32_t> fill(m->around_first.begin(), m->around_first.end() - 1);
    for (std::size_t k = 0; k < m->indices.size(); ++k)
        m->around[fill[m->welded[m->indices[k]]]++] = static_cast<std::uint32_t>(k / 3);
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
    // POV-Ray's rule, the parity along inside_vector, asked along it and two more directions
    // (turned from it by about 37° in two planes), the majority deciding: for a closed mesh
    // all three agree, except where one line passes within rounding of a vertex, which it may
    // count 0 or 2 times (docs/extremes.md, "Known limits"); a point exactly below a mesh's
    // apex along inside_vector is such a point.
    const Vec3d v = m.inside_vector;
    const Vec3d a = std::fabs(v.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    const Vec3d u = (a - v * v.dot(a)).normalized(), w = v.cross(u);
    int votes = 0;
    for (const Vec3d& dir : {v, v * 0.8 + u * 0.6, v * 0.8 + w * 0.6}) {
        // A crossing at the point itself (s = 0) is on the surface, not strictly inside.
        std::size_t count = 0;
        for (const LineHit& h : line_hits(m, shape.mesh_query.get(), q, dir, 0.0, k_inf))
            count += h.s > 0.0 ? 1 : 0;
        votes += count % 2 == 1 ? 1 : 0;
    }
    return votes >= 2;
}

} // namespace glint
