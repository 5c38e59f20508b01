#include "glint/plugin/instantiate.h"

#include "glint/image/colour_config.h"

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

// Converts the plain colours among `params` (those of `info`'s schema, except data ones) from
// `space` into the rendering space (docs/colour.md), once, before the factory sees them.
ParamValues converted(const ParamValues& params, const PluginInfo& info, const std::string& space,
                      SceneColours& colours, const SourceLoc& loc) {
    ParamValues out = params;
    if (space.empty()) return out;
    for (const ParamSpec& spec : info.params) {
        if (spec.type != ParamType::color && spec.type != ParamType::color_map) continue;
        if (spec.data) continue;
        auto it = out.values().find(spec.name);
        if (it == out.values().end()) continue;
        if (auto c = std::get_if<Color>(&it->second)) *c = colours.to_rendering(*c, space, loc);
        if (auto map = std::get_if<ColorMap>(&it->second))
            for (ColorMapEntry& e : *map)
                if (!e.desc) e.color = colours.to_rendering(e.color, space, loc);
    }
    return out;
}

// Replaces every texture description among `params` by the texture it describes (depth first,
// so textures of textures work), leaving plain values alone. Textures' colours are in `space`,
// that of the plugin they belong to.
ParamValues with_textures(const ParamValues& params, const PluginRegistry& registry,
                          const CreateContext& context, const SourceLoc& loc,
                          const std::string& space, SceneColours& colours) {
    ParamValues out = params;
    auto build = [&](const TextureDescPtr& desc) {
        const SourceLoc& at = desc->loc.file.empty() ? loc : desc->loc;
        const PluginDesc tex{desc->type, "", desc->params, at, {}};
        const PluginInfo& info = lookup(registry, PluginKind::texture, tex);
        try {
            const ParamValues inner = with_textures(converted(tex.params, info, space, colours, at),
                                                    registry, context, at, space, colours);
            return TexturePtr(info.make_texture(inner, context));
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

// `params` with every colour, also those of its textures, in the rendering space; textures stay
// descriptions.
ParamValues converted_deep(const ParamValues& params, const PluginInfo& info,
                           const std::string& space, const PluginRegistry& registry,
                           SceneColours& colours, const SourceLoc& loc) {
    ParamValues out = converted(params, info, space, colours, loc);
    auto deep = [&](const TextureDescPtr& desc) {
        const SourceLoc& at = desc->loc.file.empty() ? loc : desc->loc;
        const PluginDesc tex{desc->type, "", desc->params, at, {}};
        auto copy = std::make_shared<TextureDesc>(*desc);
        copy->params = converted_deep(desc->params, lookup(registry, PluginKind::texture, tex),
                                      space, registry, colours, at);
        return TextureDescPtr(std::move(copy));
    };
    for (auto& [name, value] : out.values()) {
        if (auto desc = std::get_if<TextureDescPtr>(&value))
            value = deep(*desc);
        else if (auto map = std::get_if<ColorMap>(&value))
            for (ColorMapEntry& e : *map)
                if (e.desc) e.desc = deep(e.desc);
    }
    return out;
}

// A plugin's parameters as its factory receives them: colours in the rendering space, textures
// built.
ParamValues prepared(const PluginDesc& desc, const PluginInfo& info, const SceneDesc& scene,
                     const PluginRegistry& registry, const CreateContext& context,
                     SceneColours& colours) {
    const std::string& space = desc.colorspace.empty() ? scene.colorspace : desc.colorspace;
    return with_textures(converted(desc.params, info, space, colours, desc.loc), registry, context,
                         desc.loc, space, colours);
}

// What `make` builds for `desc`; a scene error its factory reports without a place (a rule
// between parameters, e.g. the povray material's texture_map without its texture_pattern) is
// placed at the plugin's own entry in the scene.
template <class Make> auto placed(const PluginDesc& desc, Make make) {
    try {
        return make();
    } catch (const Error& e) {
        const std::vector<Diagnostic>& d = e.diagnostics();
        if (e.kind() != ErrorKind::scene || d.size() != 1 || !d[0].loc.file.empty()) throw;
        throw Error(ErrorKind::scene, desc.loc, d[0].message);
    }
}

} // namespace

ShadingObjects instantiate_plugins(const SceneDesc& scene, const PluginRegistry& registry,
                                   const CreateContext& context, SceneColours* scene_colours) {
    SceneColours own(context.ocio_config);
    SceneColours& colours = scene_colours ? *scene_colours : own;
    ShadingObjects out;
    // A material with no type is the default material that no shape uses: left empty.
    for (const PluginDesc& m : scene.materials) {
        if (m.type.empty()) {
            out.materials.push_back(nullptr);
            continue;
        }
        const PluginInfo& info = lookup(registry, PluginKind::material, m);
        out.materials.push_back(placed(m, [&] {
            return info.make_material(prepared(m, info, scene, registry, context, colours),
                                      context);
        }));
    }
    for (const PluginDesc& l : scene.lights) {
        const PluginInfo& info = lookup(registry, PluginKind::light, l);
        out.lights.push_back(
            info.make_light(prepared(l, info, scene, registry, context, colours), context));
        out.lights.back()->set_shadowless(l.params.boolean("shadowless"));
    }
    const PluginInfo& integrator = lookup(registry, PluginKind::integrator, scene.integrator);
    out.integrator =
        integrator.make_integrator(converted(scene.integrator.params, integrator, scene.colorspace,
                                             colours, scene.integrator.loc),
                                   context);
    if (scene.sky) {
        // The sky is a texture description like a texturable parameter's: build it that way.
        auto desc = std::make_shared<TextureDesc>();
        desc->type = scene.sky->type;
        desc->params = scene.sky->params;
        desc->loc = scene.sky->loc;
        ParamValues holder;
        holder.set("sky", TextureDescPtr(std::move(desc)));
        out.sky =
            with_textures(holder, registry, context, scene.sky->loc, scene.colorspace, colours)
                .texture("sky");
    }
    return out;
}

void convert_scene_colours(SceneDesc& scene, const PluginRegistry& registry,
                           SceneColours& colours) {
    const auto convert = [&](PluginDesc& desc, PluginKind kind) {
        if (desc.type.empty()) return;
        const std::string space = desc.colorspace.empty() ? scene.colorspace : desc.colorspace;
        desc.params = converted_deep(desc.params, lookup(registry, kind, desc), space, registry,
                                     colours, desc.loc);
        desc.colorspace.clear();
    };
    for (PluginDesc& m : scene.materials) convert(m, PluginKind::material);
    for (PluginDesc& l : scene.lights) convert(l, PluginKind::light);
    convert(scene.integrator, PluginKind::integrator);
    if (scene.sky) convert(*scene.sky, PluginKind::texture);
    scene.background =
        colours.to_rendering(scene.background, scene.colorspace, scene.colorspace_loc);
    if (scene.fog)
        scene.fog->color =
            colours.to_rendering(scene.fog->color, scene.colorspace, scene.colorspace_loc);
    scene.colorspace.clear();
}

} // namespace glint
