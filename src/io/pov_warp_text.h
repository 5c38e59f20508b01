#pragma once
// A texture's warps (glint/render/warp.h) as POV-Ray's modifiers, in the order written:
// ` warp { repeat <2, 0, 0> } matrix <…> warp { spherical … }` (reference §3.4.7.5.5).
#include "glint/render/warp.h"

#include <string>

namespace glint {

std::string pov_warp_text(const WarpList& warps);

} // namespace glint
