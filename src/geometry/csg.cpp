// CSG by ray classification (Roth 1982 §3; the rules are in include/glint/geometry/csg.h).
#include "glint/geometry/csg.h"
#include "glint/geometry/mesh_solid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace glint {

namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

// True when the whole line o + t·d, t ∈ ℝ, misses the box (Kay & Kajiya's slabs, SIGGRAPH
// 1986). The box is padded by a relative 1e-9 of its size so a crossing exactly on a face is
// never culled by the rounding of the slab distances.
bool line_misses(const Vec3d& lo, const Vec3d& hi, const Vec3d& o, const Vec3d& d) {
    double t0 = -k_inf, t1 = k_inf;
    for (int i = 0; i < 3; ++i) {
        const double pad = 1e-9 * (std::fabs(lo[i]) + std::fabs(hi[i])) + 1e-300;
        const double a = lo[i] - pad, b = hi[i] + pad;
        if (d[i] == 0.0) {
            if (o[i] < a || o[i] > b) return true;
            continue;
        }
        double ta = (a - o[i]) / d[i], tb = (b - o[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 > t1 * (1.0 + 1e-12) + 1e-300;
}

// A vector whose first N elements live inline: a CSG ray's leaves and candidate crossings
// without a heap allocation for trees of up to N leaves (issue 15: operator new and delete were
// 12 % of the render instructions of scenes/qa/csg_glass.yaml). Elements are constructed in
// place and never moved once resize() has made them (a Leaf points into itself).
template <class T, std::size_t N> class InlineVector {
  public:
    InlineVector() = default;
    InlineVector(const InlineVector&) = delete;
    InlineVector& operator=(const InlineVector&) = delete;
    void resize(std::size_t n) { // once, on an empty vector
        if (n > N) m_heap.resize(n);
        m_data = n > N ? m_heap.data() : m_inline.data();
        m_size = n;
    }
    void push_back(const T& v) {
        if (m_size < N && m_heap.empty()) {
            m_inline[m_size++] = v;
            return;
        }
        if (m_heap.empty()) m_heap.assign(m_inline.begin(), m_inline.begin() + m_size);
        m_heap.push_back(v);
        m_data = m_heap.data();
        ++m_size;
    }
    T& operator[](std::size_t i) { return m_data[i]; }
    const T& operator[](std::size_t i) const { return m_data[i]; }
    T* begin() { return m_data; }
    T* end() { return m_data + m_size; }
    std::size_t size() const { return m_size; }

  private:
    std::array<T, N> m_inline;
    std::vector<T> m_heap;
    T* m_data = m_inline.data();
    std::size_t m_size = 0;
};

} // namespace

// The leaves' crossings of one ray, and what the ray starts in.
struct CsgTree::Scratch {
    struct Leaf {
        // User-provided: resize() must not zero the crossing arrays (solid.h). A leaf is never
        // moved after resize(), so `at` may point into it.
        Leaf() : at(crossings.at) {}
        CrossingList crossings;
        // A mesh leaf's crossings, which may be more than a CrossingList holds (mesh_solid.h).
        std::vector<SolidCrossing> many;
        SolidCrossing* at; // the leaf's crossings: crossings.at, or many.data() for a mesh
        int count = 0;
        bool inside_before = false; // membership before the first crossing
    };
    InlineVector<Leaf, 4> leaves;
    std::vector<std::uint8_t> bound_met; // per node with a bound: the ray meets it
    Vec3d o, d;
};

std::uint32_t CsgTree::add_leaf(const SolidShape& shape, std::uint32_t material) {
    CsgLeaf leaf;
    leaf.shape = shape;
    leaf.material = material;
    leaf.node = static_cast<std::uint32_t>(m_nodes.size());
    CsgNode node;
    node.op = CsgOp::leaf;
    node.leaf = static_cast<std::uint32_t>(m_leaves.size());
    m_leaves.push_back(leaf);
    m_nodes.push_back(node);
    return m_leaves.back().node;
}

std::uint32_t CsgTree::add_node(CsgOp op, const std::vector<std::uint32_t>& children) {
    CsgNode node;
    node.op = op;
    node.first = static_cast<std::uint32_t>(m_children.size());
    node.count = static_cast<std::uint32_t>(children.size());
    m_children.insert(m_children.end(), children.begin(), children.end());
    m_nodes.push_back(node);
    return static_cast<std::uint32_t>(m_nodes.size() - 1);
}

void CsgTree::finish() {
    for (std::uint32_t n = 0; n < m_nodes.size(); ++n) {
        const CsgNode& node = m_nodes[n];
        for (std::uint32_t k = 0; k < node.count; ++k)
            m_nodes[m_children[node.first + k]].parent = static_cast<std::int32_t>(n);
        if (node.clip >= 0) m_nodes[node.clip].parent = static_cast<std::int32_t>(n);
        if (node.bound >= 0) m_nodes[node.bound].parent = static_cast<std::int32_t>(n);
    }
    for (CsgLeaf& leaf : m_leaves) {
        const SolidShape& s = leaf.shape;
        // An open tube or a disc bounds no volume the ray could be classified by (csg.h).
        // Quadrics and polys: the inside test f < 0 is exact and needs no crossing before the
        // ray to start from (a line may run inside an infinite cylinder and never cross it).
        const bool implicit = s.kind == SolidKind::quadric || s.kind == SolidKind::poly;
        leaf.closed = s.kind != SolidKind::disc && !implicit &&
                      !(s.open && (s.kind == SolidKind::cylinder || s.kind == SolidKind::cone));
        // A disc's inside is a half-space (solid.h), so a disc bounds no more than a plane; a
        // quadric bounds its inside only as an ellipsoid.
        leaf.bounded = s.kind != SolidKind::plane && s.kind != SolidKind::disc &&
                       (!implicit || solid_is_closed(s));
        if (leaf.bounded) solid_bounds(s, leaf.lower, leaf.upper);
        leaf.clip_only = false;
        for (std::int32_t n = static_cast<std::int32_t>(leaf.node); m_nodes[n].parent >= 0;
             n = m_nodes[n].parent)
            if (m_nodes[m_nodes[n].parent].clip == n || m_nodes[m_nodes[n].parent].bound == n)
                leaf.clip_only = true;
    }
}

// Membership of a node just before (after = false) or just after t, from the interval lists.
bool CsgTree::member(std::uint32_t n, const Scratch& s, double t, bool after) const {
    const CsgNode& node = m_nodes[n];
    if (node.op == CsgOp::leaf) {
        const CsgLeaf& leaf = m_leaves[node.leaf];
        if (!leaf.closed) return solid_inside(leaf.shape, s.o + s.d * t);
        const Scratch::Leaf& l = s.leaves[node.leaf];
        // The last crossing at or before t decides: inside after it when it enters.
        const SolidCrossing* at = l.at;
        int last = -1;
        for (int i = 0; i < l.count; ++i) {
            const double tc = at[i].t;
            if (after ? tc <= t : tc < t) last = i;
        }
        return last < 0 ? l.inside_before : at[last].normal.dot(s.d) < 0.0;
    }
    return combine(n, k_no_leaf, false, s, t, after);
}

// The node's membership with child `child` (k_no_leaf: none) replaced by `child_state`.
bool CsgTree::combine(std::uint32_t n, std::uint32_t child, bool child_state, const Scratch& s,
                      double t, bool after) const {
    const CsgNode& node = m_nodes[n];
    auto state = [&](std::uint32_t k) {
        const std::uint32_t c = m_children[node.first + k];
        return c == child ? child_state : member(c, s, t, after);
    };
    bool in = false;
    switch (node.op) {
    case CsgOp::leaf:
        in = child_state;
        break;
    case CsgOp::group:
        // A union passes its children's surfaces through (POV-Ray renders inner surfaces); as a
        // membership it is the union of its children.
        if (child != k_no_leaf) {
            in = child_state;
            break;
        }
        [[fallthrough]];
    case CsgOp::merge:
        for (std::uint32_t k = 0; k < node.count && !in; ++k) in = state(k);
        break;
    case CsgOp::intersection:
        in = true;
        for (std::uint32_t k = 0; k < node.count && in; ++k) in = state(k);
        break;
    case CsgOp::difference:
        in = node.count > 0 && state(0);
        for (std::uint32_t k = 1; k < node.count && in; ++k) in = !state(k);
        break;
    }
    if (node.inverse) in = !in;
    if (in && node.clip >= 0) in = member(static_cast<std::uint32_t>(node.clip), s, t, after);
    if (in && node.bound >= 0) in = s.bound_met[n] != 0;
    return in;
}

// True when the ray is inside the bound somewhere on (tnear, ∞): just after tnear or just after
// one of the bound's own crossings beyond it (its membership only changes at those).
bool CsgTree::bound_met(std::uint32_t bound, const Scratch& s, double tnear) const {
    if (member(bound, s, tnear, true)) return true;
    for (std::uint32_t i = 0; i < m_leaves.size(); ++i) {
        std::int32_t n = static_cast<std::int32_t>(m_leaves[i].node);
        while (n >= 0 && n != static_cast<std::int32_t>(bound)) n = m_nodes[n].parent;
        if (n < 0) continue; // not below the bound
        const Scratch::Leaf& l = s.leaves[i];
        for (int k = 0; k < l.count; ++k)
            if (l.at[k].t > tnear && member(bound, s, l.at[k].t, true)) return true;
    }
    return false;
}

std::optional<CsgHit> CsgTree::intersect(const Vec3d& o, const Vec3d& d, double tnear, double tfar,
                                         std::uint32_t origin_leaf, double origin_error) const {
    Scratch s;
    s.o = o;
    s.d = d;
    s.leaves.resize(m_leaves.size());
    struct Candidate {
        double t;
        std::uint32_t leaf;
        int index;
    };
    InlineVector<Candidate, 32> candidates;
    const double speed = d.length();
    for (std::uint32_t i = 0; i < m_leaves.size(); ++i) {
        const CsgLeaf& leaf = m_leaves[i];
        Scratch::Leaf& l = s.leaves[i];
        if (leaf.bounded && line_misses(leaf.lower, leaf.upper, o, d)) continue; // out all along
        if (leaf.shape.kind == SolidKind::mesh) {
            mesh_solid_crossings(leaf.shape, o, d, l.many);
            l.at = l.many.data();
            l.count = static_cast<int>(l.many.size());
        } else {
            solid_crossings_into(leaf.shape, o, d, l.crossings);
            l.count = l.crossings.count;
        }
        SolidCrossing* at = l.at;
        const int count = l.count;
        if (i == origin_leaf && count > 0) {
            // The crossing the ray starts on (numerics.md §2, self-intersection): nearest t = 0.
            int nearest = 0;
            for (int k = 1; k < count; ++k)
                if (std::fabs(at[k].t) < std::fabs(at[nearest].t)) nearest = k;
            if (std::fabs(at[nearest].t) * speed <= origin_error) at[nearest].t = 0.0;
        }
        if (!leaf.bounded)
            l.inside_before = count > 0 ? at[0].normal.dot(d) > 0.0 : solid_inside(leaf.shape, o);
        if (leaf.clip_only) continue;
        for (int k = 0; k < count; ++k) {
            const double t = at[k].t;
            if (t > tnear && t <= tfar) candidates.push_back({t, i, k});
        }
    }
    for (std::uint32_t n = 0; n < m_nodes.size(); ++n) {
        if (m_nodes[n].bound < 0) continue;
        s.bound_met.resize(m_nodes.size(), 0);
        s.bound_met[n] = bound_met(static_cast<std::uint32_t>(m_nodes[n].bound), s, tnear);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.t < b.t; });
    for (const Candidate& c : candidates) {
        const SolidCrossing& x = s.leaves[c.leaf].at[c.index];
        const bool into = x.normal.dot(d) < 0.0;
        bool before = !into, after = into;
        std::uint32_t cur = m_leaves[c.leaf].node;
        bool visible = true;
        while (m_nodes[cur].parent >= 0) {
            const std::uint32_t parent = static_cast<std::uint32_t>(m_nodes[cur].parent);
            before = combine(parent, cur, before, s, c.t, false);
            after = combine(parent, cur, after, s, c.t, true);
            if (before == after) {
                visible = false;
                break;
            }
            cur = parent;
        }
        if (!visible) continue;
        CsgHit hit;
        hit.t = c.t;
        hit.leaf = c.leaf;
        hit.material = m_leaves[c.leaf].material;
        // Out of the combined solid: against the ray where the ray enters it.
        hit.normal = (x.normal.dot(d) < 0.0) == after ? x.normal : -x.normal;
        return hit;
    }
    return std::nullopt;
}

bool CsgTree::node_inside(std::uint32_t n, const Vec3d& p) const {
    const CsgNode& node = m_nodes[n];
    bool in = false;
    auto child = [&](std::uint32_t k) { return node_inside(m_children[node.first + k], p); };
    switch (node.op) {
    case CsgOp::leaf:
        in = solid_inside(m_leaves[node.leaf].shape, p);
        break;
    case CsgOp::group:
    case CsgOp::merge:
        for (std::uint32_t k = 0; k < node.count && !in; ++k) in = child(k);
        break;
    case CsgOp::intersection:
        in = true;
        for (std::uint32_t k = 0; k < node.count && in; ++k) in = child(k);
        break;
    case CsgOp::difference:
        in = node.count > 0 && child(0);
        for (std::uint32_t k = 1; k < node.count && in; ++k) in = !child(k);
        break;
    }
    if (node.inverse) in = !in;
    if (in && node.clip >= 0) in = node_inside(static_cast<std::uint32_t>(node.clip), p);
    if (in && node.bound >= 0) in = node_inside(static_cast<std::uint32_t>(node.bound), p);
    return in;
}

bool CsgTree::inside(const Vec3d& p) const {
    return !m_nodes.empty() && node_inside(root(), p);
}

void CsgTree::node_bounds(std::uint32_t n, Vec3d& lo, Vec3d& hi) const {
    const CsgNode& node = m_nodes[n];
    const Vec3d all_lo(-k_inf), all_hi(k_inf);
    if (node.inverse) { // before the leaf case: the complement of a leaf is unbounded too
        lo = all_lo;
        hi = all_hi;
    } else if (node.op == CsgOp::leaf) {
        const CsgLeaf& leaf = m_leaves[node.leaf];
        lo = leaf.bounded ? leaf.lower : all_lo;
        hi = leaf.bounded ? leaf.upper : all_hi;
    } else {
        const bool meet = node.op == CsgOp::intersection;
        const std::uint32_t count =
            node.op == CsgOp::difference ? std::min(node.count, 1u) : node.count;
        lo = meet ? all_lo : all_hi;
        hi = meet ? all_hi : all_lo;
        for (std::uint32_t k = 0; k < count; ++k) {
            Vec3d clo, chi;
            node_bounds(m_children[node.first + k], clo, chi);
            for (int i = 0; i < 3; ++i) {
                lo[i] = meet ? std::max(lo[i], clo[i]) : std::min(lo[i], clo[i]);
                hi[i] = meet ? std::min(hi[i], chi[i]) : std::max(hi[i], chi[i]);
            }
        }
    }
    // The clip restricts an inverse too (it applies after it). A bound gives its box, as
    // POV-Ray gives a bounded object its bound's box: a surface outside it is seen only by the
    // rays that reach the box before a nearer hit (csg.h).
    for (const std::int32_t c : {node.clip, node.bound}) {
        if (c < 0) continue;
        Vec3d clo, chi;
        node_bounds(static_cast<std::uint32_t>(c), clo, chi);
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::max(lo[i], clo[i]);
            hi[i] = std::min(hi[i], chi[i]);
        }
    }
    if (node.op != CsgOp::leaf) {
        // The planes of an intersection bound it though each one alone is unbounded (issue 15:
        // shapes2.inc's polyhedra had the box of all space, so every ray classified them).
        std::vector<HalfSpace> half_spaces;
        half_spaces_holding(n, half_spaces);
        tighten_box_by_half_spaces(half_spaces, lo, hi);
    }
}

bool CsgTree::as_half_space(std::uint32_t n, bool complement, HalfSpace& out) const {
    const CsgNode& node = m_nodes[n];
    if (node.clip >= 0 || node.bound >= 0) return false;
    const bool flip = complement != node.inverse;
    if (node.op != CsgOp::leaf) {
        // A csg of one child is that child (how the scene readers express an inverse plane).
        return node.count == 1 && as_half_space(m_children[node.first], flip, out);
    }
    const SolidShape& s = m_leaves[node.leaf].shape;
    // solid.h: a plane is a·p ≤ r0; a disc's inside is (p − a)·b < 0, i.e. b·p < a·b.
    Vec3d a;
    double r0;
    if (s.kind == SolidKind::plane) {
        a = s.a;
        r0 = s.r0;
    } else if (s.kind == SolidKind::disc) {
        a = s.b;
        r0 = s.a.dot(s.b);
    } else {
        return false;
    }
    // a·(p·M) ≤ r0 with M = to_object (row vectors): (M's linear part applied to a)·p ≤ r0 − a·t.
    const Mat4d& m = s.to_object;
    out.n = transform_normal(m, a);
    out.c = r0 - a.dot(Vec3d(m[3][0], m[3][1], m[3][2]));
    if (flip) { // the closure of the complement: the other closed half-space
        out.n = -out.n;
        out.c = -out.c;
    }
    return true;
}

void CsgTree::half_spaces_holding(std::uint32_t n, std::vector<HalfSpace>& out) const {
    const CsgNode& node = m_nodes[n];
    HalfSpace h;
    if (as_half_space(n, false, h)) {
        out.push_back(h);
        return;
    }
    if (node.clip >= 0) half_spaces_holding(static_cast<std::uint32_t>(node.clip), out);
    if (node.bound >= 0) half_spaces_holding(static_cast<std::uint32_t>(node.bound), out);
    if (node.inverse || node.op == CsgOp::leaf) return;
    if (node.op == CsgOp::intersection) {
        for (std::uint32_t k = 0; k < node.count; ++k)
            half_spaces_holding(m_children[node.first + k], out);
    } else if (node.op == CsgOp::difference && node.count > 0) {
        half_spaces_holding(m_children[node.first], out);
        for (std::uint32_t k = 1; k < node.count; ++k)
            if (as_half_space(m_children[node.first + k], true, h)) out.push_back(h);
    }
    // A union or merge lies in no half-space its children do not all share: nothing said.
}

void CsgTree::bounds(Vec3d& lower, Vec3d& upper) const {
    if (m_nodes.empty()) {
        lower = upper = Vec3d(0.0);
        return;
    }
    node_bounds(root(), lower, upper);
}

} // namespace glint
