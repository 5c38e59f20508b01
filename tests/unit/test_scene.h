#pragma once
// Test helpers: build scenes from YAML text through the real load -> validate -> commit stages.
#include "glint/plugin/registry.h"
#include "glint/render/render_scene.h"
#include "glint/render/renderer.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <memory>
#include <string>

namespace glint::test {

// Built-ins plus the plugins built next to the tests.
inline const PluginRegistry& builtin_registry() {
    static const PluginRegistry* registry = [] {
        auto* r = new PluginRegistry({GLINT_PLUGIN_DIR});
        register_builtins(*r);
        return r;
    }();
    return *registry;
}

inline SceneDesc scene_desc(const std::string& yaml) {
    ir::NodePtr doc = parse_yaml_text(yaml, "test.yaml");
    return validate_scene(*doc, builtin_registry());
}

inline std::unique_ptr<RenderScene> render_scene(const std::string& yaml) {
    return build_render_scene(scene_desc(yaml), builtin_registry(), AccelOptions{});
}

inline Ray make_ray(const Vec3f& o, const Vec3f& d) {
    Ray r;
    r.origin = o;
    r.direction = d;
    return r;
}

} // namespace glint::test
