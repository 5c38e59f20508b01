#pragma once
// Decoding a scene's working space to linear light before any output (docs/scene-format.md
// "image"): POV-Ray's `assumed_gamma G` writes v^G, and a scene without `#version 3.7` and
// `assumed_gamma` writes sRGB-decoded values to its linear files (povray-3.7.md §5).
#include "glint/image/film.h"
#include "glint/scene/scene_desc.h"

namespace glint {

// In place; a no-op for a linear working space. Signs are kept: −v decodes to −decode(v).
void decode_working_space(Film& film, const ImageDesc& image);

} // namespace glint
