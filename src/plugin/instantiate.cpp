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

// Replaces every texture description among `params` by the texture it describes (depth first,
// so textures of textures work), leaving plain values alone.
ParamValues with_textures(const ParamValues& params, const PluginRegistry& registry,
                          const CreateContext& context, const SourceLoc& loc) {
    ParamValues out = params;
    auto build = [&](const TextureDescPtr& desc) {
        const SourceLoc& at = desc->loc.file.empty() ? loc : desc->loc;
        const PluginDesc tex{desc->type, "", desc->params, at};
        const ParamValues inner = with_textures(tex.params, registry, context, at);
        try {
            return TexturePtr(
                lookup(registry, PluginKind::texture, tex).make_texture(inner, context));
        } catch (const Error& e) {
            // Factories know what failed (a missing image, ...) but not where the scene asked.
            if (!e.diagnostics().empty() && e.diagnostics().front().loc.file.empty())
                throw Error(e.kind(), at, e.diagnostics().front().message);
            throw;
        }
    };
    for (auto& [name, value] : out.values()) {
        if (auto desc = std::get_if<TextureDescPtr>(&value)) {
            value = build(*desc);
        } else if (auto map = std::get_if<ColorMap>(&value)) {
            // A colour map's entries may be textures (POV-Ray's pigment_map).
            for (ColorMapEntry& e : *map)
                if (e.desc) e.texture = build(e.desc);
        }
    }
    return out;
}

} // namespace

ShadingObjects instantiate_plugins(const SceneDesc& scene, const PluginRegistry& registry,
                                   const CreateContext& context) {
    ShadingObjects out;
    // A material with no type is the default material that no shape uses: left empty.
    for (const PluginDesc& m : scene.materials)
        out.materials.push_back(
            m.type.empty()
                ? nullptr
                : lookup(registry, PluginKind::material, m)
                      .make_material(with_textures(m.params, registry, context, m.loc), context));
    for (const PluginDesc& l : scene.lights) {
        out.lights.push_back(lookup(registry, PluginKind::light, l).make_light(l.params, context));
        out.lights.back()->set_shadowless(l.params.boolean("shadowless"));
    }
    out.integrator = lookup(registry, PluginKind::integrator, scene.integrator)
                         .make_integrator(scene.integrator.params, context);
    if (scene.sky) {
        // The sky is a texture description like a texturable parameter's: build it that way.
        auto desc = std::make_shared<TextureDesc>();
        desc->type = scene.sky->type;
        desc->params = scene.sky->params;
        desc->loc = scene.sky->loc;
        ParamValues holder;
        holder.set("sky", TextureDescPtr(std::move(desc)));
        out.sky = with_textures(holder, registry, context, scene.sky->loc).texture("sky");
    }
    return out;
}

} // namespace glint
