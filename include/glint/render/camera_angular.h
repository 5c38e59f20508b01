#pragma once
// POV-Ray's angular camera projections (reference manual §3.4.2.2.4–§3.4.2.2.9: fisheye,
// ultra_wide_angle, omnimax, panoramic, spherical). The manual gives no formula; these were
// measured by rendering POV-Ray 3.7 with a sky whose colour is (d + 1)/2 for the ray direction d
// (docs/povray-compat.md "Angular cameras"). For a pixel at normalised offsets x0, y0 ∈
// [−1/2, 1/2] (left to right, bottom to top), with D̂, R̂, Û the unit direction, right and up
// vectors, |D|, |R|, |U| their lengths and A the angle:
//   fisheye:          x = x0·|R|, y = y0·|U|, r = √(x² + y²); no ray where r > 1/2;
//                     θ = r·A from D̂ towards x·R̂ + y·Û (A default 90°)
//   ultra_wide_angle: a = x0·A, b = y0·A·|U|/|R|; ray sin a·R̂ + sin b·Û + cos a·cos b·D̂
//                     (the manual's quartic x² + y² + z² = x²y² + 1; A default 90°)
//   panoramic:        a = x0·180°, b = y0·180°; ray cos b·(sin a·R + cos a·D) + sin b·U with
//                     the vectors as written (an ellipsoid; `angle` is not used)
//   spherical:        a = x0·H, b = y0·V; ray cos b·(sin a·R̂ + cos a·D̂) + sin b·Û
//                     (H default 360°, V default H/2)
// Where a projection has no ray (outside the fisheye's circle) POV-Ray's pixel is black, not
// the background: glint's sample there is black with alpha 0 (Camera::sees).
#include "glint/core/math.h"
#include "glint/scene/scene_desc.h"

#include <optional>

namespace glint {

struct AngularProjection {
    CameraType type = CameraType::fisheye;
    double angle = 0.0, vertical_angle = 0.0; // radians (vertical_angle: spherical only)
    Vec3d forward, right, up;                 // unit vectors
    double direction_length = 1.0, right_length = 1.0, up_length = 1.0;
};

// The ray direction (not unit length) at offsets x0, y0, or none outside the projection.
std::optional<Vec3d> angular_direction(const AngularProjection& p, double x0, double y0);

} // namespace glint
