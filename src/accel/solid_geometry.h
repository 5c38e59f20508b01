#pragma once
// The analytic solids of a geometry set (box, cylinder, cone, disc, torus) as one Embree user
// geometry: float bounds padded outward, double-precision intersect and occluded callbacks on
// the solid contract (glint/geometry/solid.h).
#include "glint/accel/accel_scene.h"

#include <embree3/rtcore.h>

namespace glint::accel {

// Attaches one user geometry holding all `solids` under `geom_id`; the records must outlive the
// Embree scene.
void attach_solids(RTCDevice device, RTCScene scene, const std::vector<SolidRecord>& solids,
                   unsigned geom_id);

// The tnear a ray leaving a solid's surface starts its search at: the origin is the
// float-rounded hit point, uncertain by a few ulps of its largest coordinate, so a crossing
// closer than that cannot be told from the surface itself (as for spheres, numerics.md §7 case 8).
double solid_surface_tnear(double tnear, const Vec3d& o, const Vec3d& d);

} // namespace glint::accel
