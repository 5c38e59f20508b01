#pragma once
// Analytic solids beyond the sphere fast path: box, cylinder, cone, disc, torus (and sphere and
// plane in the same form, as CSG leaves). Each is defined in its own object space and placed by an
// arbitrary affine transform; rays are carried into object space and intersected there in double
// precision, as POV-Ray does, so non-uniform scales and shears need no special case.
//
// The contract shared by the Embree user geometry (src/accel/) and CSG (Roth, "Ray Casting for
// Modeling Solids", CGIP 18, 1982): a solid reports every crossing of the whole line o + t·d,
// t ∈ ℝ, sorted by t, each with the outward normal; CSG combines these interval lists.
#include "glint/core/math.h"

#include <cstdint>
#include <memory>

namespace glint {

struct GlyphOutline;
struct LatheProfile;
struct MeshSolid;
class TriangleLineQuery;
struct Polynomial3;

enum class SolidKind : std::uint8_t {
    sphere,
    plane,
    box,
    cylinder,
    cone,
    disc,
    torus,
    glyph,
    quadric,
    poly,
    superellipsoid,
    lathe,
    mesh
};

struct SolidShape {
    SolidKind kind = SolidKind::sphere;
    // Object-space parameters; their meaning per kind:
    //   sphere:   a = centre, r0 = radius, r1 = graze tolerance (analytic.h intersect_sphere)
    //   plane:    a = unit normal, r0 = offset; the solid is the half-space a·p ≤ r0
    //   box:      a = lower corner, b = upper corner (a < b componentwise)
    //   cylinder: a = base centre, b = cap centre, r0 = radius, open = no end caps
    //   cone:     a = base centre, r0 = base radius, b = cap centre, r1 = cap radius, open
    //   disc:     a = centre, b = unit normal, r0 = outer radius, r1 = hole radius (0: none);
    //             its inside is the half-space below it, (p − a)·b < 0, as POV-Ray's
    //   torus:    centre at the origin, axis y, r0 = major radius, r1 = minor radius
    //   glyph:    one extruded glyph of a text (glint/geometry/glyph.h), shared by every copy
    //   quadric:  `poly` of order 2; poly: `poly` of order 3 or 4 (glint/geometry/polynomial.h),
    //             the solid f < 0, shared by every copy
    //   superellipsoid: POV-Ray's, in the box [−1, 1]³, r0 = east-west exponent e,
    //             r1 = north-south exponent n (solid_superellipsoid.cpp)
    //   lathe:    its profile turned about y (glint/geometry/lathe.h), shared by every copy
    //   mesh:     a closed triangle mesh, a CSG leaf only (glint/geometry/mesh_solid.h), shared
    Vec3d a{0.0}, b{0.0};
    double r0 = 1.0, r1 = 0.0;
    bool open = false;
    std::shared_ptr<const GlyphOutline> glyph;
    std::shared_ptr<const Polynomial3> poly;
    std::shared_ptr<const LatheProfile> lathe;
    std::shared_ptr<const MeshSolid> mesh;
    std::shared_ptr<const TriangleLineQuery> mesh_query; // the mesh's BVH, set at commit
    // Object → render space (row vectors) and its inverse; identity for untransformed shapes.
    Mat4d to_render, to_object;
};

struct SolidCrossing {
    double t;
    Vec3d normal; // render space, unit, pointing out of the solid
};

// Every crossing of the line, sorted by t; a torus has up to four, an extruded glyph two per wall
// pair its shadow crosses (a 'W' across: 8 walls) plus its two caps. The entries past `count` are
// left uninitialised (the user-provided constructor keeps value-initialisation from zeroing them:
// a CSG ray makes one list per leaf).
inline constexpr int k_max_crossings = 32;
struct CrossingList {
    CrossingList() : count(0) {}
    int count;
    SolidCrossing at[k_max_crossings];
};

// All crossings of the line o + t·d (render space, d not necessarily unit) with the boundary.
// A mesh may have more than k_max_crossings: CSG takes its list from mesh_solid_crossings, and
// here it is cut to the first k_max_crossings.
CrossingList solid_crossings(const SolidShape& shape, const Vec3d& o, const Vec3d& d);
// The same into `out`, which CSG keeps per leaf: returning the 1 KB list and assigning it cost
// a copy per leaf and ray.
void solid_crossings_into(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                          CrossingList& out);

// The first crossing with t in (tnear, tfar] of a ray, or count 0 (the Embree user geometry's
// question). `from_surface`: the ray leaves this solid's surface (numerics.md §0 item 3), so the
// crossing nearest t = 0, which is that surface itself, is not a hit whatever its sign.
struct FirstCrossing {
    bool found = false;
    SolidCrossing at;
};
FirstCrossing solid_first_crossing(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                                   double tnear, double tfar, bool from_surface);

// True when the render-space point is strictly inside the solid.
bool solid_inside(const SolidShape& shape, const Vec3d& p);

// A render-space box containing the solid's surface (planes, polys and quadrics other than
// ellipsoids: the whole coordinate range).
void solid_bounds(const SolidShape& shape, Vec3d& lower, Vec3d& upper);

// True for the solids that enclose a volume: box, capped cylinder and cone, sphere, torus, a
// quadric that is an ellipsoid (a camera inside one starts in its medium). Planes, discs, open
// cylinders and cones, other quadrics and polys do not.
bool solid_is_closed(const SolidShape& shape);

// Surface coordinates of a render-space point on the solid (docs/scene-format.md "Solids"):
// box: the face's two other object-space coordinates over the box's extent; cylinder, cone:
// (angle about the axis / 2π, height along it / length); disc: (angle / 2π, distance from the
// centre / radius); torus: (angle about y / 2π, angle about the tube / 2π); sphere: as the
// sphere fast path. The angle is measured from a fixed axis perpendicular to the solid's axis.
void solid_uv(const SolidShape& shape, const Vec3d& p, double& u, double& v);

} // namespace glint
