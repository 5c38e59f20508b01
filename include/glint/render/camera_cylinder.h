#pragma once
// POV-Ray's cylindrical camera projection (reference manual §3.4.2.2.8 "Cylindrical
// projection"). The manual only names the four types; the mapping below was measured by
// rendering POV-Ray 3.7 at 160×120 with a sky whose colour encodes the ray direction and a
// sphere around the camera whose colour encodes the hit point (docs/povray-compat.md
// "Cylindrical camera"). For a pixel at normalised offsets x0, y0 ∈ [−1/2, 1/2] (left to right,
// bottom to top), with D̂, R̂, Û the unit direction, right and up vectors and A the angle:
//   type 1 (vertical axis, fixed viewpoint):   ray cos(x0·A)·D̂ + sin(x0·A)·R̂ + y0·|up|·Û
//   type 2 (horizontal axis, fixed viewpoint): ray cos(y0·A)·D̂ + sin(y0·A)·Û + x0·|right|·R̂
//   type 3 (vertical axis, moving viewpoint):  ray cos(x0·A)·D̂ + sin(x0·A)·R̂ from eye + y0·|up|·Û
//   type 4 (horizontal axis, moving):          ray cos(y0·A)·D̂ + sin(y0·A)·Û from eye +
//   x0·|right|·R̂
// The direction's length is not used, and without `angle` POV-Ray spans 90°.
#include "glint/core/math.h"

namespace glint {

struct CylinderProjection {
    int type = 1;             // 1–4, as above
    double angle = 0.0;       // radians spanned around the axis
    Vec3d forward, right, up; // unit vectors
    double right_length = 1.0, up_length = 1.0;
};

// A camera ray before normalisation, and its derivatives by x0 and y0.
struct CylinderRay {
    Vec3d offset;    // from the eye to the ray's origin
    Vec3d direction; // not unit length
    Vec3d doffset_dx, doffset_dy, ddirection_dx, ddirection_dy;
};

CylinderRay cylinder_ray(const CylinderProjection& p, double x0, double y0);

} // namespace glint
