#include "glint/plugin/instantiate.h"

namespace glint {

namespace {

const PluginInfo& lookup(const PluginRegistry& registry, PluginKind kind, const PluginDesc& desc) {
    const PluginInfo* info = registry.find(kind, desc.type);
    // Validation resolved every type against this registry; a miss is a programming error.
    if (!info)
        throw Error(ErrorKind::render, desc.loc,
                    std::string(to_string(kind)) + " type \"" + desc.type + "\": not registered");
    return *info;
}

} // namespace

ShadingObjects instantiate_plugins(const SceneDesc& scene, const PluginRegistry& registry,
                                   const CreateContext& context) {
    ShadingObjects out;
    for (const PluginDesc& m : scene.materials)
        out.materials.push_back(
            lookup(registry, PluginKind::material, m).make_material(m.params, context));
    for (const PluginDesc& l : scene.lights)
        out.lights.push_back(lookup(registry, PluginKind::light, l).make_light(l.params, context));
    out.integrator = lookup(registry, PluginKind::integrator, scene.integrator)
                         .make_integrator(scene.integrator.params, context);
    return out;
}

} // namespace glint
