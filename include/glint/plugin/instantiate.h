#pragma once
// Stage 3, instantiate: the validated plugin descriptions of a scene become objects, through the
// registry's factories. Validation already checked every type and parameter.
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"

#include <memory>
#include <vector>

namespace glint {

struct ShadingObjects {
    std::vector<std::unique_ptr<Material>> materials; // indexed like SceneDesc::materials
    std::vector<std::unique_ptr<Light>> lights;
    std::unique_ptr<Integrator> integrator;
    TexturePtr sky; // the scene's sky texture, or null
};

class SceneColours;

// Colours are converted into the rendering space on the way (docs/colour.md) by `colours`, or
// by conversions of `context.ocio_config` made here when it is null.
ShadingObjects instantiate_plugins(const SceneDesc& scene, const PluginRegistry& registry,
                                   const CreateContext& context, SceneColours* colours = nullptr);

// Converts every colour of `scene` (plugins, their textures, background, fog) into the rendering
// space in place, and clears the colour-space names: for `glint export-pov`, which writes the
// values glint renders with.
void convert_scene_colours(SceneDesc& scene, const PluginRegistry& registry, SceneColours& colours);

} // namespace glint
