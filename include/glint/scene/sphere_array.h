#pragma once
// Sphere arrays (docs/scene-format.md "spheres"): the binary side-car and the per-sphere checks
// shared by the inline YAML form and the side-car. A side-car is a headerless file of IEEE 754
// binary64 numbers in little-endian byte order, `stride` per sphere in the order the shape's
// `layout` names (x, y, z, r or x, y, z), spheres one after another.
#include "glint/scene/scene_desc.h"

#include <cstddef>
#include <string>
#include <vector>

namespace glint {

// A `spheres` shape travels through the IR stages as a ShapeDesc of kind `sphere` whose
// `vertices` hold the centres and `uvs` the radii, one per centre (object space): 32 bytes a
// sphere and one shape. A single sphere has no vertices. (scene_desc.h is included by almost
// every file, so the array did not get fields of its own there: on the shared 2-core machine
// that rebuild did not fit; give it a ShapeKind and a field at the next change of that header.)
inline bool is_sphere_array(const ShapeDesc& s) {
    return s.kind == ShapeKind::sphere && !s.vertices.empty();
}

inline constexpr std::size_t k_sidecar_value_bytes = 8; // binary64

// Writes `values` as a side-car (little-endian binary64). Returns "" or the problem.
std::string write_sphere_sidecar(const std::string& path, const std::vector<double>& values);

// Reads a whole side-car of `stride` values per sphere into `values`. Returns "" or the problem:
// "cannot be read", or a size that is no whole number of spheres.
std::string read_sphere_sidecar(const std::string& path, std::size_t stride,
                                std::vector<double>& values);

// "" when sphere (x, y, z, r) is one glint can render, else why not, e.g. "radius -1 is
// negative" or "y is NaN". Coordinates and radius are bounded by `max_coordinate`.
std::string sphere_problem(const double* xyzr, double max_coordinate);

} // namespace glint
