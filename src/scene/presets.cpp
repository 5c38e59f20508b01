#include "glint/scene/presets.h"

#include "glint/scene/loader.h"

namespace glint {

const std::vector<QualityPreset>& quality_presets() {
    // Each value is justified by its measured cost and error in docs/speed-accuracy.md.
    static const std::vector<QualityPreset> presets = {
        {"draft",
         "previews: one sample at the pixel centre, 2 bounces, cut-off 0.02, Schlick, glass "
         "casts plain shadows (float shapes and a low-quality BVH are no faster to trace, so "
         "draft keeps double and medium)",
         {{"image.spp", "1"},
          {"quality.adaptive_threshold", "0"},
          {"quality.filter", "box"},
          {"quality.precision", "double"},
          {"quality.fresnel", "schlick"},
          {"quality.build", "medium"},
          {"quality.robust", "true"},
          {"integrator.max_depth", "2"},
          {"integrator.adc_bailout", "0.02"},
          {"integrator.transmissive_shadows", "false"}}},
        {"production",
         "final frames: adaptive supersampling where corners differ by more than 0.1, up to 2 "
         "levels (like POV-Ray +A0.1 +AM2 +R2), 5 bounces, exact Fresnel, double shapes",
         {{"image.spp", "1"},
          {"quality.adaptive_threshold", "0.1"},
          {"quality.adaptive_depth", "2"},
          {"quality.filter", "box"},
          {"quality.precision", "double"},
          {"quality.fresnel", "material"},
          {"quality.build", "medium"},
          {"quality.robust", "true"},
          {"integrator.max_depth", "5"},
          {"integrator.adc_bailout", "0.003921568627"},
          {"integrator.transmissive_shadows", "true"}}},
        {"reference",
         "ground truth for error measurements: 64 stratified samples, 12 bounces, cut-off 1e-4",
         {{"image.spp", "64"},
          {"quality.pattern", "stratified"},
          {"quality.adaptive_threshold", "0"},
          {"quality.filter", "box"},
          {"quality.precision", "double"},
          {"quality.fresnel", "material"},
          {"quality.build", "high"},
          {"quality.robust", "true"},
          {"integrator.max_depth", "12"},
          {"integrator.adc_bailout", "0.0001"},
          {"integrator.transmissive_shadows", "true"}}},
    };
    return presets;
}

namespace {

ir::Node* child_map(ir::Node& parent, const std::string& key, const SourceLoc& where) {
    if (ir::MapEntry* e = parent.find(key))
        return e->value->kind == ir::NodeKind::map ? e->value.get() : nullptr;
    auto node = std::make_shared<ir::Node>();
    node->kind = ir::NodeKind::map;
    node->loc = where;
    parent.entries.push_back(ir::MapEntry{key, where, node});
    return node.get();
}

bool integrator_is_whitted(const ir::Node& document) {
    const ir::MapEntry* e = document.find("integrator");
    if (!e || e->value->kind != ir::NodeKind::map) return !e;
    const ir::MapEntry* type = e->value->find("type");
    return !type || type->value->scalar == "whitted";
}

} // namespace

void apply_named_preset(ir::Node& document, const std::string& command_line) {
    if (document.kind != ir::NodeKind::map) return;
    if (!command_line.empty()) {
        apply_preset(document, command_line, SourceLoc{"--preset " + command_line, 0, 0});
        return;
    }
    const ir::MapEntry* q = document.find("quality");
    if (!q || q->value->kind != ir::NodeKind::map) return;
    const ir::MapEntry* p = q->value->find("preset");
    if (p && p->value->kind == ir::NodeKind::scalar)
        apply_preset(document, p->value->scalar, p->value->loc);
}

void apply_preset(ir::Node& document, const std::string& name, const SourceLoc& where) {
    const QualityPreset* preset = nullptr;
    std::string names;
    for (const QualityPreset& p : quality_presets()) {
        if (p.name == name) preset = &p;
        names += (names.empty() ? "" : ", ") + p.name;
    }
    if (!preset)
        throw Error(ErrorKind::scene, where,
                    "preset \"" + name + "\": unknown (expected one of: " + names + ")");
    const bool whitted = integrator_is_whitted(document);
    for (const PresetSetting& s : preset->settings) {
        const std::size_t dot = s.path.find('.');
        const std::string section = s.path.substr(0, dot), key = s.path.substr(dot + 1);
        if (section == "integrator" && !whitted) continue;
        ir::Node* map = child_map(document, section, where);
        if (!map || map->find(key)) continue; // written by the scene or --set: it wins
        ir::NodePtr value = parse_yaml_text(s.value, "preset " + name);
        value->loc = where;
        map->entries.push_back(ir::MapEntry{key, where, value});
    }
}

} // namespace glint
