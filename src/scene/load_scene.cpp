#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

namespace glint {

SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides,
                     const PluginRegistry& registry, double frame, bool* animated) {
    ir::NodePtr document = load_scene_file(path);
    for (const std::string& assignment : overrides) {
        if (document->kind != ir::NodeKind::map)
            throw Error(ErrorKind::scene, document->loc,
                        "scene: not a map (expected scene sections)");
        apply_override(*document, assignment);
    }
    const bool has_keys = evaluate_animation(document, frame);
    if (animated) *animated = has_keys;
    return validate_scene(*document, registry);
}

} // namespace glint
