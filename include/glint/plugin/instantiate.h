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

ShadingObjects instantiate_plugins(const SceneDesc& scene, const PluginRegistry& registry,
                                   const CreateContext& context);

} // namespace glint
