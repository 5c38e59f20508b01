#pragma once
// Validation of the `quality` section: the speed/accuracy knobs (docs/speed-accuracy.md).
#include "glint/core/error.h"
#include "glint/scene/ir.h"
#include "glint/scene/scene_desc.h"

namespace glint {

// Reads the section; problems go to `diagnostics` and leave the defaults.
QualityDesc read_quality(const ir::Node& node, Diagnostics& diagnostics);

// quality.fresnel: exact or schlick replaces the dielectric Fresnel of every hall material.
void apply_fresnel_choice(SceneDesc& scene);

} // namespace glint
