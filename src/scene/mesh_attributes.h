#pragma once
// Optional per-vertex shading attributes of a mesh: `normals: [[x, y, z], ...]` and
// `uvs: [[u, v], ...]`, exactly one entry per vertex.
#include "glint/core/math.h"
#include "object_reader.h"

#include <cstddef>
#include <vector>

namespace glint {

// Reads `normals` (non-zero, finite vectors, normalised) when present; empty when absent or
// wrong (every problem is reported in the reader's diagnostics).
std::vector<Vec3d> read_mesh_normals(ObjectReader& reader, std::size_t vertex_count);

// Reads `uvs` as two doubles per vertex (u, v), when present.
std::vector<double> read_mesh_uvs(ObjectReader& reader, std::size_t vertex_count);

} // namespace glint
