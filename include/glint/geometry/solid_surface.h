#pragma once
// Hit points of solids (glint/geometry/solid.h) put exactly on their surface.
#include "glint/geometry/solid.h"

namespace glint {

// A render-space point found on the solid's surface (o + t·d) moved exactly onto the flat face
// it lies on — box faces, disc, cylinder and cone caps — in object space: a pattern with a cell
// boundary in that face (a checker on a box face at an integer coordinate) then sees the face's
// own coordinate, not one rounded to either side of it. Curved surfaces are left as they are.
Vec3d solid_surface_point(const SolidShape& shape, const Vec3d& p);

} // namespace glint
