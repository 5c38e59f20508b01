#pragma once
// Test helpers: build scenes from YAML text through the real load -> validate -> commit stages.
#include "glint/plugin/registry.h"
#include "glint/render/render_scene.h"
#include "glint/render/renderer.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace glint::test {

// Built-ins plus the plugins built next to the tests.
inline const PluginRegistry& builtin_registry() {
    static const PluginRegistry* registry = [] {
        auto* r = new PluginRegistry({GLINT_PLUGIN_DIR});
        return r;
    }();
    return *registry;
}

inline SceneDesc scene_desc(const std::string& yaml) {
    ir::NodePtr doc = parse_yaml_text(yaml, "test.yaml");
    return validate_scene(*doc, builtin_registry());
}

inline std::unique_ptr<RenderScene> render_scene(const std::string& yaml) {
    const SceneDesc desc = scene_desc(yaml);
    return build_render_scene(desc, builtin_registry(), accel_options_for(desc.quality));
}

inline RenderResult render_result(const std::string& yaml) {
    auto scene = render_scene(yaml);
    return render(*scene, RenderOptions{});
}

inline Film render_film(const std::string& yaml) {
    return render_result(yaml).film;
}

inline Ray make_ray(const Vec3f& o, const Vec3f& d) {
    Ray r;
    r.origin = o;
    r.direction = d;
    return r;
}

inline void expect_color(const Color& c, double r, double g, double b, double tolerance = 2e-6) {
    EXPECT_NEAR(c[0], r, tolerance);
    EXPECT_NEAR(c[1], g, tolerance);
    EXPECT_NEAR(c[2], b, tolerance);
}

} // namespace glint::test
