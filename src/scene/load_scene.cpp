#include "glint/scene/loader.h"
#include "glint/scene/presets.h"
#include "glint/scene/scene_desc.h"

namespace glint {

SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides,
                     const PluginRegistry& registry, double frame, bool* animated,
                     const std::string& preset) {
    ir::NodePtr document = load_scene_file(path);
    for (const std::string& assignment : overrides) {
        if (document->kind != ir::NodeKind::map)
            throw Error(ErrorKind::scene, document->loc,
                        "scene: not a map (expected scene sections)");
        apply_override(*document, assignment);
    }
    if (document->kind == ir::NodeKind::map) {
        const std::string name = preset_of(*document, preset);
        if (!name.empty()) {
            const ir::MapEntry* q = document->find("quality");
            const ir::MapEntry* p =
                q && q->value->kind == ir::NodeKind::map ? q->value->find("preset") : nullptr;
            const SourceLoc where =
                preset.empty() && p ? p->value->loc : SourceLoc{"--preset " + preset, 0, 0};
            apply_preset(*document, name, where);
        }
    }
    const bool has_keys = evaluate_animation(document, frame);
    if (animated) *animated = has_keys;
    return validate_scene(*document, registry);
}

} // namespace glint
