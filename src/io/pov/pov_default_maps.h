#pragma once
// The colour maps POV-Ray gives a pattern written without one (reference manual §3.4.7: "Some
// patterns have a built in default color_map"), as measured (pov_default_maps.cpp).
#include "pov_value.h"

#include <string>
#include <vector>

namespace glint::pov {

// The built-in map of the SDL pattern `keyword`, or nullptr for the patterns whose value maps
// to black → white (gradient, onion, spotted, bumps, …: glint's default map).
const std::vector<MapEntry>* default_color_map(const std::string& keyword);

} // namespace glint::pov
