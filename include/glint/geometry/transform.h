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

// True when M = s·R + t for a rotation R and a uniform scale s > 0, i.e. spheres stay spheres;
// `scale` receives s.
bool is_similarity(const Mat4d& m, double& scale);

} // namespace glint
