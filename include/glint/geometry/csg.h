#pragma once
// Constructive solid geometry with POV-Ray 3.7's semantics (reference manual §3.4.6 "Constructive
// Solid Geometry"), evaluated along a ray by ray classification (Roth, "Ray Casting for Modeling
// Solids", CGIP 18, 1982, §3): every leaf solid reports all its crossings of the line, which
// make its in/out interval list along the ray; the tree combines the lists at each crossing to
// decide whether that crossing is a boundary of the combined solid.
//
// A crossing of leaf L at t is reported when it changes the membership of every node on the
// path from L to the root, with L's membership taken as the crossing's own switch (out→in or
// in→out) and every other child's as its interval list just before and just after t:
//   merge, intersection, difference: Roth's rule — a boundary of the combined set;
//   union (POV-Ray's plain group): every child boundary is kept, inner surfaces included, as
//     POV-Ray renders them; above a union the inner surfaces then count like any other surface
//     (an intersection of a union keeps the union's inner faces inside its other children,
//     as POV-Ray does);
//   inverse: the complement (the same boundaries, normals turned);
//   clipped_by: the node's membership and the clipping solid's both (POV-Ray: parts of the
//     object outside the clip are removed and the clip adds no surface).
//   bounded_by (POV-Ray 3.7 manual §3.5.5 "Bounded_By"): a ray that meets the bound anywhere
//     ahead of it (tnear, ∞), or starts inside it, sees the node whole, even where its surface
//     lies outside the bound; any other ray sees nothing of it. As a point query and for the
//     box, the bound acts as a clip. docs/povray-compat.md has the measured scenes.
// Coincident crossings (two children sharing a face) are applied together: a difference whose
// subtracted child ends exactly on the first child's face leaves a hole, not a film.
//
// Closed leaves (sphere, plane, box, torus, capped cylinder and cone) take their membership from
// their interval list, so a crossing and its neighbour's classification come from the same ray
// and edges neither leak nor double. Open leaves (open cylinder or cone, disc) bound no volume
// along the ray; they take their membership from the solid's inside test at the point, which is
// what POV-Ray uses for every object (docs/scene-format.md "csg", measured there).
#include "glint/geometry/convex_bounds.h"
#include "glint/geometry/solid.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace glint {

enum class CsgOp : std::uint8_t { leaf, group, merge, intersection, difference };

inline constexpr std::uint32_t k_no_leaf = 0xFFFFFFFFu;

struct CsgNode {
    CsgOp op = CsgOp::leaf;
    bool inverse = false;
    std::uint32_t first = 0, count = 0; // children: CsgTree::children[first, first + count)
    std::int32_t clip = -1;             // node whose solid clips this one, or -1
    std::int32_t bound = -1;            // node whose solid bounds this one (see above), or -1
    std::int32_t parent = -1;
    std::uint32_t leaf = k_no_leaf; // op == leaf: index into CsgTree::leaves
};

struct CsgLeaf {
    SolidShape shape;
    std::uint32_t material = 0;
    std::uint32_t node = 0;
    bool closed = true;     // membership from the crossings (see above) or the inside test
    bool clip_only = false; // inside a clipped_by or bounded_by: its surfaces are never shown
    bool bounded = true;    // lower/upper hold it (not planes and discs: half-spaces)
    Vec3d lower{0.0}, upper{0.0};
};

struct CsgHit {
    double t = 0.0;
    Vec3d normal{0.0}; // unit, out of the combined solid
    std::uint32_t leaf = k_no_leaf;
    std::uint32_t material = 0;
};

// Built bottom-up: leaves and inner nodes are added with the indices of their children; the last
// node added is the root. finish() links parents and must be called before use.
class CsgTree {
  public:
    std::uint32_t add_leaf(const SolidShape& shape, std::uint32_t material);
    std::uint32_t add_node(CsgOp op, const std::vector<std::uint32_t>& children);
    void set_inverse(std::uint32_t node, bool inverse) { m_nodes[node].inverse = inverse; }
    void set_clip(std::uint32_t node, std::uint32_t clip) {
        m_nodes[node].clip = static_cast<std::int32_t>(clip);
    }
    void set_bound(std::uint32_t node, std::uint32_t bound) {
        m_nodes[node].bound = static_cast<std::int32_t>(bound);
    }
    void finish();
    // The commit stage's BVH for a mesh leaf (glint/geometry/mesh_solid.h).
    void set_mesh_query(std::uint32_t leaf, std::shared_ptr<const TriangleLineQuery> query) {
        m_leaves[leaf].shape.mesh_query = std::move(query);
    }

    const std::vector<CsgNode>& nodes() const { return m_nodes; }
    const std::vector<CsgLeaf>& leaves() const { return m_leaves; }
    std::uint32_t root() const { return static_cast<std::uint32_t>(m_nodes.size() - 1); }

    // The first boundary of the combined solid on o + t·d with tnear < t ≤ tfar. `origin_leaf`
    // is the leaf a secondary ray leaves from (k_no_leaf for none): its crossing nearest t = 0,
    // if within `origin_error` of the origin (a distance), is taken to lie exactly at t = 0, so it
    // still classifies the ray but is never hit again.
    std::optional<CsgHit> intersect(const Vec3d& o, const Vec3d& d, double tnear, double tfar,
                                    std::uint32_t origin_leaf = k_no_leaf,
                                    double origin_error = 0.0) const;
    // True when the point is inside the combined solid (the leaves' inside tests).
    bool inside(const Vec3d& p) const;
    // A box holding the solid: intersection of the children's boxes for an intersection, the
    // first child's for a difference, their union otherwise; an inverse is unbounded. Unbounded
    // axes get ±infinity. The box of an intersection, difference or clip is then cut down to
    // the polyhedron of the half-spaces that hold the node (half_spaces_holding): the planes of
    // an intersection of planes bound it although each plane alone is unbounded.
    void bounds(Vec3d& lower, Vec3d& upper) const;
    // Render-space half-spaces that contain node `n`'s solid: its plane and disc leaves (solid.h:
    // both are half-spaces) under nested intersections, the complements of the planes a
    // difference subtracts, and those of its clip. Only half-spaces whose interior the ray
    // classification also treats as the solid are listed, so the box never cuts a surface.
    void half_spaces_holding(std::uint32_t n, std::vector<HalfSpace>& out) const;

  private:
    struct Scratch;
    bool member(std::uint32_t node, const Scratch& s, double t, bool after) const;
    bool combine(std::uint32_t node, std::uint32_t child, bool child_state, const Scratch& s,
                 double t, bool after) const;
    void node_bounds(std::uint32_t node, Vec3d& lower, Vec3d& upper) const;
    bool as_half_space(std::uint32_t node, bool complement, HalfSpace& out) const;
    bool node_inside(std::uint32_t node, const Vec3d& p) const;
    bool bound_met(std::uint32_t bound, const Scratch& s, double tnear) const;

    std::vector<CsgNode> m_nodes;
    std::vector<std::uint32_t> m_children;
    std::vector<CsgLeaf> m_leaves;
};

} // namespace glint
