#pragma once
// Named quality presets: sets of knob values (docs/speed-accuracy.md measures each knob). A
// preset only fills what the scene and `--set` leave unwritten, so a scene that pins a value
// (bench.yaml pins max_depth to POV-Ray's trace level) keeps it under every preset.
#include "glint/core/error.h"
#include "glint/scene/ir.h"

#include <string>
#include <vector>

namespace glint {

struct PresetSetting {
    std::string path;  // scene key path, as --set writes it: "quality.filter"
    std::string value; // YAML text
};

struct QualityPreset {
    std::string name;
    std::string summary;
    std::vector<PresetSetting> settings;
};

const std::vector<QualityPreset>& quality_presets();

// Fills the preset's settings into `document` wherever the key is absent (creating `quality`,
// `image` and `integrator` maps as needed; integrator keys only for the default `whitted`).
// Throws Error(scene) at `where` for an unknown preset name.
void apply_preset(ir::Node& document, const std::string& name, const SourceLoc& where);

// Applies the preset named by `--preset` (if not empty) or else by the document's
// quality.preset, if either names one; errors point at whichever named it.
void apply_named_preset(ir::Node& document, const std::string& command_line);

} // namespace glint
