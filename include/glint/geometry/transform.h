#pragma once
// Affine transforms built from scene operations. Matrices use Imath's row-vector convention
// (p' = p·M); composing "a then b" is a·b.
#include "glint/core/math.h"

namespace glint {

Mat4d translation(const Vec3d& t);
Mat4d scaling(const Vec3d& s);
// Right-handed rotation by `degrees` about `axis` (Rodrigues' formula); rotating +x by 90° about
// +y gives -z, as in POV-Ray's `rotate <0, 90, 0>`.
Mat4d rotation(const Vec3d& axis, double degrees);

// README "Limits" and docs/scene-format.md "Transform operations": the scale factors (singular
// values of the 3x3 part) every transform must keep. Embree inverts instance matrices in float
// (via the determinant, which overflowed past a uniform scale of about 7e12 and made the object
// vanish) and asserts that instance-space rays stay below FLT_LARGE, 1.844e18 (an ellipsoid scale
// of 1e-20 aborted). Within [1e-9, 1e9] the determinant, cofactors and inverse stay far inside
// float's normal range, and a unit ray direction within 1e9.
inline constexpr double k_min_transform_scale = 1e-9;
inline constexpr double k_max_transform_scale = 1e9;

// The smallest and largest scale factor of the linear part of `m` (its singular values), in
// double; the smallest is 1 / the largest of the inverse, so a near-singular part is not lost in
// rounding. A singular part gives smallest = 0.
void scale_range(const Mat4d& m, double& smallest, double& largest);

// The scale factor of `m` outside [k_min_transform_scale, k_max_transform_scale], or 0 when
// there is none (a singular part also gives 0: its operations report it).
double scale_out_of_range(const Mat4d& m);

// True when M = s·R + t for a rotation R and a uniform scale s > 0, i.e. spheres stay spheres;
// `scale` receives s.
bool is_similarity(const Mat4d& m, double& scale);

} // namespace glint
