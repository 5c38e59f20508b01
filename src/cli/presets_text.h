#pragma once
// `glint presets`: the quality presets and the knob values each one fills in.
#include <string>

namespace glint::cli {

std::string presets_text();

} // namespace glint::cli
