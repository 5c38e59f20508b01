#pragma once
// The analytic solid shapes of a scene file (docs/scene-format.md "Solids"): box, cylinder, cone,
// disc, torus. Reads and checks one shape's own keys into shape.solid (object space); the
// common keys (type, material, transform) are the caller's.
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

#include <string>

namespace glint {

// The type names read_solid_shape knows, for the caller's "expected one of" list.
bool is_solid_type(const std::string& type);

// Problems go to the reader's diagnostics. `max_coordinate` bounds every point and length.
void read_solid_shape(ObjectReader& reader, const std::string& type, double max_coordinate,
                      ShapeDesc& shape);

} // namespace glint
