#pragma once
// The Embree side of mesh CSG leaves (glint/geometry/mesh_solid.h): one Embree scene of each mesh
// leaf's triangles, whose rays collect every triangle they meet.
#include "glint/accel/accel_scene.h"

#include <embree3/rtcore.h>

namespace glint::accel {

// Gives every mesh leaf of the set's CSG trees its TriangleLineQuery, built on `device`; a stop
// is looked at between leaves. A refused allocation leaves a query empty and is the device's
// error, which the caller checks (AccelScene does).
void attach_mesh_line_queries(RTCDevice device, std::vector<CsgRecord>& csgs,
                              const StopToken* stop);
// The same on a device of their own (tests: CSG trees outside an AccelScene).
void attach_mesh_line_queries(std::vector<CsgRecord>& csgs);

} // namespace glint::accel
