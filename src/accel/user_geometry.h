#pragma once
// Analytic shapes as Embree user geometry: bounds, intersect and occluded callbacks.
#include "glint/accel/accel_scene.h"

#include <embree3/rtcore.h>

namespace glint::accel {

// Creates and attaches one user geometry holding all spheres (resp. planes) of a set, under
// `geom_id`. The records must outlive the Embree scene.
void attach_spheres(RTCDevice device, RTCScene scene, const std::vector<SphereRecord>& spheres,
                    unsigned geom_id, bool single_precision);
void attach_planes(RTCDevice device, RTCScene scene, const std::vector<PlaneRecord>& planes,
                   unsigned geom_id, bool single_precision);

} // namespace glint::accel
