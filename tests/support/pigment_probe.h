#pragma once
// A `povray` material's pigment, written as a YAML flow map, validated and made by the real
// plugin as a scene makes it, and its value at a point: one copy for the pattern tests.
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <string>
#include <variant>

namespace glint::test {

// The pigment of material "m" made from `pigment`, e.g. "{type: agate}".
inline TexturePtr make_pigment(const std::string& pigment, const PluginRegistry& registry) {
    const SceneDesc s = validate_scene(
        *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, pigment: " + pigment + "}}\n",
                         "p.yaml"),
        registry);
    const auto& desc = std::get<TextureDescPtr>(s.materials.at(1).params.value("pigment"));
    return TexturePtr(registry.find(PluginKind::texture, desc->type)
                          ->make_texture(desc->params, CreateContext{}));
}

// Its colour at `at`.
inline Color pigment_at(const std::string& pigment, const Vec3d& at,
                        const PluginRegistry& registry) {
    TextureContext c;
    c.position = at;
    return make_pigment(pigment, registry)->eval(c);
}

// Its red (grey) value at `at`, with the plugins of this build.
inline double grey_at(const std::string& pigment, const Vec3d& at) {
    const PluginRegistry registry({GLINT_PLUGIN_DIR});
    return pigment_at(pigment, at, registry)[0];
}

} // namespace glint::test
