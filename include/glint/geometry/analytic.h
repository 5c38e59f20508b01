#pragma once
// Ray intersection with analytic shapes, in double precision (the Embree callbacks in
// src/accel/ call these). A result of +infinity means "no hit in [tnear, tfar]".
#include "glint/core/math.h"

namespace glint {

// Ray o + t·d (d need not be unit length) against the sphere |p - c| = r. Uses the two
// precision fixes of Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller 2019): the
// discriminant from the perpendicular distance, r² − |f − (f·d/d·d) d|², which is bounded by the
// sphere's own size, and the stable root q = −(b′ + sign(b′)√Δ′), t = {c/q, q/a}
// (Press et al., Numerical Recipes §5.6); plus c = (|f| − r)(|f| + r) so that c keeps its
// precision when the origin is near the surface (numerics.md §1).
//
// `from_surface`: the ray starts on this sphere (a secondary ray). Then the self-hit is
// rejected analytically (numerics.md §0 item 3): outward rays miss, inward rays hit the far side
// of the chord at t = −2 f·d / d·d.
//
// `graze_tolerance` g: a line whose squared half-chord r² − l² (l its distance from the centre)
// is at most g misses, as POV-Ray 3.7's spheres miss with g = 1e-10 (measured,
// docs/povray-compat.md "Grazing rays miss spheres"); 0 (glint's own) keeps the tangent line.
double intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tnear,
                        double tfar, bool from_surface, double graze_tolerance = 0.0);

// Ray against the plane n·(p − q) = 0. A ray leaving the plane itself never hits it again.
double intersect_plane(const Vec3d& o, const Vec3d& d, const Vec3d& q, const Vec3d& n, double tnear,
                       double tfar, bool from_surface);

// The same tests in float (the `quality.precision: float` knob): cheaper, less exact; the
// double versions above are the reference its error is measured against.
float intersect_sphere_float(const Vec3f& o, const Vec3f& d, const Vec3f& c, float r, float tnear,
                             float tfar, bool from_surface);
float intersect_plane_float(const Vec3f& o, const Vec3f& d, const Vec3f& q, const Vec3f& n,
                            float tnear, float tfar, bool from_surface);

} // namespace glint
