#pragma once
// Reads a texture's `warps` list (docs/scene-format.md "Warps"; glint/render/warp.h): each item
// a map with a `type` (transform, repeat, black_hole, turbulence, planar, spherical,
// cylindrical, toroidal, cubic) and that type's keys. Every problem is reported to
// `diagnostics` at its `file:line:col` and the item skipped.
#include "glint/core/error.h"
#include "glint/render/warp.h"
#include "glint/scene/ir.h"

#include <string>

namespace glint {

WarpList read_warps(const ir::Node& node, const std::string& subject, Diagnostics& diagnostics);

} // namespace glint
