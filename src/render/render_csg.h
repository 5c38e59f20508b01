#pragma once
// Commit stage for csg shapes: the validated tree of ShapeDescs becomes one CsgTree of solids in
// render space (no rtc calls here; src/accel/csg_geometry.cpp hands it to Embree).
#include "glint/accel/accel_scene.h"
#include "glint/scene/scene_desc.h"

#include <optional>
#include <vector>

namespace glint {

// The solid of a leaf shape under `object_to_render` (its own transform already applied), or
// nothing when the shape kind is not a solid.
std::optional<SolidShape> solid_of(const ShapeDesc& shape, const Mat4d& object_to_render);

// The glyph solids of a text shape (one per visible glyph) under `object_to_render`.
std::vector<SolidShape> text_glyph_solids(const ShapeDesc& shape, const Mat4d& object_to_render);

// Adds the csg shape `shape` (kind csg), placed by `object_to_render`, to `set` as one record.
void add_csg(GeometrySet& set, const ShapeDesc& shape, const Mat4d& object_to_render);

} // namespace glint
