#pragma once
// The polygon and subdivision keys of a mesh: `faces` (polygons of any size, an alternative to
// `triangles`), `subdivision: {scheme, level | adaptive: {pixel_tolerance}}`, `boundary`,
// `creases` and `corners` (docs/scene-format.md, "Subdivision surfaces").
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

namespace glint {

// The mesh keys this file reads, so they are known keys even when they go unread.
void declare_mesh_subdivision_keys(ObjectReader& reader);

// Reads `faces` (when present) into face sizes and indices; false if absent or wrong.
bool read_mesh_faces(ObjectReader& reader, std::size_t vertex_count,
                     std::vector<std::uint32_t>& face_sizes,
                     std::vector<std::uint32_t>& face_indices);

// With `subdivision`, fills shape.subdivision from the cage faces and the subdivision keys and
// checks the cage with OpenSubdiv; without, triangulates the faces into shape.indices (planar
// simple polygons, as `polygon`). Reports every problem in the reader's diagnostics.
// `faces_key` names the key the faces came from (`faces` or `triangles`) for messages.
void finish_mesh_topology(ObjectReader& reader, ShapeDesc& shape, const char* faces_key,
                          std::vector<std::uint32_t> face_sizes,
                          std::vector<std::uint32_t> face_indices);

// Reports the problems of the `subdivision` value alone, for a mesh whose faces are broken.
void check_subdivision_keys(ObjectReader& reader);

// After all shapes are read: chooses the level of adaptive subdivisions from the camera and
// image (the largest projected cage edge of every placement), and checks every subdivided
// mesh's triangle budget.
void resolve_subdivision_levels(SceneDesc& scene, Diagnostics& diagnostics);

} // namespace glint
