#pragma once
// `glint export-pov`: a validated scene as POV-Ray 3.7 SDL, for image-diff QA. Geometry,
// camera (explicit vectors, no handedness conversion: povray-3.7.md §1 option A), lights,
// instances and transforms are exported exactly; `povray` materials exactly; `hall` and the
// built-in `diffuse` to the closest POV-Ray finish, with a warning for every term POV-Ray
// cannot express.
#include "glint/scene/scene_desc.h"

#include <string>
#include <vector>

namespace glint {

struct PovExport {
    std::string sdl;
    std::vector<std::string> warnings; // "file:line:col: material "x": ..." per inexact term
};

PovExport export_pov(const SceneDesc& scene);

} // namespace glint
