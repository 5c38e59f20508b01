#pragma once
// The error bound that a ray leaving a triangle hit must clear, along the triangle's normal,
// computed from that triangle alone (issue 17 numerics; numerics.md §2).
#include "glint/core/math.h"

namespace glint::accel {

struct TriangleHitFrame {
    Vec3d v0, v1, v2;       // the triangle's float vertices, in its mesh's (object) space
    Vec3d p;                // the barycentric hit point, object space
    const Mat4d* to_render; // instance transform, object → render (nullptr: none)
    const Mat4d* to_object; // its inverse
};

// Distance along the render-space normal by which the float origin of a leaving ray must be
// moved off the surface so that Embree's float tests do not find it behind the triangle.
double triangle_offset_bound(const TriangleHitFrame& f);

} // namespace glint::accel
