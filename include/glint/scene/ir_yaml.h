#pragma once
// Writes a scene IR back as YAML that the loader reads to the same tree (used by
// `glint import-pov`): maps in block style, short lists of numbers in flow style.
#include "glint/scene/ir.h"

#include <string>

namespace glint {

std::string ir_to_yaml(const ir::Node& document);

} // namespace glint
