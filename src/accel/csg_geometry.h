#pragma once
// CSG objects as Embree user geometry: one primitive per object, bounded by the tree's box, whose
// callbacks classify the ray against the whole tree in double precision (csg.h).
#include "glint/accel/accel_scene.h"

#include <embree3/rtcore.h>

namespace glint::accel {

// The distance from a secondary ray's origin within which the CSG leaf it leaves from is taken
// to be crossed at the origin itself (CsgTree::intersect's origin_error): 256 float ulps of the
// origin's largest coordinate, beyond the offset the origin was moved by (32 ulps at most,
// Hit::position_error) plus the rounding of the solid's own crossing. With it, rays leaving a
// lens from within 1e-7 of its rim at 0.4° grazing angles all leave it again (tests/extremes
// CsgExtremes.RaysGrazingTheLensRimEnterAndLeaveOnce; with 1e-6 absolute, 36 of 10,216 re-entered).
double csg_origin_error(const Vec3d& origin);

// Creates and attaches one user geometry holding all CSG objects of a set, under `geom_id`.
// The records must outlive the Embree scene. The hit's u holds the leaf index.
void attach_csgs(RTCDevice device, RTCScene scene, const std::vector<CsgRecord>& csgs,
                 unsigned geom_id);

} // namespace glint::accel
