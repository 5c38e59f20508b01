#pragma once
// The `spheres` shape (docs/scene-format.md "spheres"): many spheres as one shape, written
// inline (centers and radii lists) or as a binary side-car (glint/scene/sphere_array.h). Reads
// and checks one shape's own keys into shape's centres and radii (glint/scene/sphere_array.h);
// the common keys (type, material, transform, visibility) are the caller's.
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

#include <string>
#include <vector>

namespace glint {

// Problems go to the reader's diagnostics, each sphere's with its place (file:line:col of the
// number, or the side-car's name and the sphere's index); a side-car that does not exist throws
// Error(missing_file). The side-car's canonical path is added to `input_files`.
void read_sphere_array(ObjectReader& reader, double max_coordinate, ShapeDesc& shape,
                       std::vector<std::string>& input_files);

} // namespace glint
