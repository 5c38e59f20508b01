#include "validate_plugin.h"

#include "transform_reader.h"
#include "warp_reader.h"

#include <algorithm>

namespace glint {

namespace {

// A color_map parameter: a list of 1 to 256 entries [value, colour], the values within [0, 1]
// and in non-decreasing order (POV-Ray's color_map, reference §3.4.6.1.2; docs/scene-format.md).
// The colour may also be a texture (POV-Ray's pigment_map).
ColorMap read_color_map(const ir::Node& node, const std::string& subject, const ParamSpec& spec,
                        const PluginRegistry& registry, Diagnostics& diagnostics) {
    ColorMap map;
    if (node.kind != ir::NodeKind::sequence || node.items.empty() || node.items.size() > 256) {
        diagnostics.error(node.loc, subject +
                                        ": not a colour map (expected a list of 1 to 256 "
                                        "entries [value, colour], got " +
                                        node.describe() + ")");
        return map;
    }
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const ir::Node& e = *node.items[i];
        const std::string es = subject + "[" + std::to_string(i) + "]";
        if (e.kind != ir::NodeKind::sequence || e.items.size() != 2) {
            diagnostics.error(e.loc,
                              es + ": not a colour map entry (expected [value, colour], got " +
                                  e.describe() + ")");
            continue;
        }
        ColorMapEntry entry;
        const auto value = read_number(*e.items[0], es + " value", diagnostics);
        if (!value) continue;
        if (*value < 0.0 || *value > 1.0) {
            diagnostics.error(e.items[0]->loc, es + " value: out of range (expected 0 to 1, got " +
                                                   format_number(*value) + ")");
            continue;
        }
        if (!map.empty() && *value < map.back().value) {
            diagnostics.error(e.items[0]->loc,
                              es +
                                  " value: smaller than the entry before it (expected values in "
                                  "non-decreasing order, got " +
                                  format_number(*value) + " after " +
                                  format_number(map.back().value) + ")");
            continue;
        }
        entry.value = *value;
        const ir::Node& c = *e.items[1];
        if (c.kind == ir::NodeKind::map) {
            ObjectReader texture_reader(c, es + " colour", diagnostics);
            auto tex = validate_plugin(texture_reader, PluginKind::texture, registry);
            if (!tex) continue;
            auto td = std::make_shared<TextureDesc>();
            td->type = tex->type;
            td->params = std::move(tex->params);
            td->loc = tex->loc;
            entry.desc = std::move(td);
        } else {
            // Read as a one-key map so the colour rules and messages are those of any colour.
            ir::Node holder;
            holder.kind = ir::NodeKind::map;
            holder.loc = c.loc;
            holder.entries.push_back({"colour", c.loc, e.items[1]});
            ObjectReader colour_reader(holder, es, diagnostics);
            entry.color = colour_reader.color("colour", Color(0.0f), spec.min, spec.max);
        }
        map.push_back(std::move(entry));
    }
    return map;
}

} // namespace

std::optional<PluginDesc> validate_plugin(ObjectReader& reader, PluginKind kind,
                                          const PluginRegistry& registry,
                                          const std::string& fallback_type) {
    std::optional<std::string> type;
    if (!fallback_type.empty() && !reader.has("type")) {
        reader.get("type");
        type = fallback_type;
    } else {
        type = reader.required_string("type");
    }
    if (!type) return std::nullopt;
    const PluginInfo* info = nullptr;
    std::string available;
    try {
        info = registry.find(kind, *type);
        if (!info)
            for (const std::string& t : registry.types(kind))
                available += (available.empty() ? "" : ", ") + t;
    } catch (const Error& e) {
        // A broken plugin file: report it where the scene asked for it.
        reader.error("type", std::string(to_string(kind)) + " type \"" + *type +
                                 "\": " + e.diagnostics().front().message);
        return std::nullopt;
    }
    if (!info) {
        reader.error("type", std::string("unknown ") + to_string(kind) + " type \"" + *type +
                                 "\" (expected one of: " + available + ")");
        return std::nullopt;
    }
    PluginDesc desc;
    desc.type = *type;
    desc.loc = reader.node().loc;
    for (const ParamSpec& spec : info->params) {
        if (reader.has(spec.name)) desc.params.mark_given(spec.name);
        switch (spec.type) {
        case ParamType::number:
            desc.params.set(
                spec.name,
                reader.number(spec.name, std::get<double>(spec.default_value), spec.min, spec.max));
            break;
        case ParamType::integer:
            desc.params.set(
                spec.name, static_cast<long long>(reader.integer(
                               spec.name, static_cast<int>(std::get<long long>(spec.default_value)),
                               static_cast<int>(std::max(spec.min, -2147483647.0)),
                               static_cast<int>(std::min(spec.max, 2147483647.0)))));
            break;
        case ParamType::boolean:
            desc.params.set(spec.name,
                            reader.boolean(spec.name, std::get<bool>(spec.default_value)));
            break;
        case ParamType::color: {
            const ir::Node* node = reader.has(spec.name) ? reader.get(spec.name) : nullptr;
            if (node && node->kind == ir::NodeKind::map) {
                if (!spec.texturable) {
                    reader.error(spec.name, "not a color (expected a number or [r, g, b]; this "
                                            "parameter takes no texture)");
                    break;
                }
                ObjectReader texture_reader(*node, reader.subject(spec.name), reader.diagnostics());
                if (auto tex = validate_plugin(texture_reader, PluginKind::texture, registry)) {
                    // A normal takes the textures that perturb normals: the patterns, which
                    // declare its `amount` (glint/render/pattern.h). (The other texture-only
                    // parameter, the povray material's texture_pattern, is checked by it.)
                    const PluginInfo* t = registry.find(PluginKind::texture, tex->type);
                    const bool normal = spec.name == "normal";
                    if (normal && spec.texture_only &&
                        std::none_of(t->params.begin(), t->params.end(),
                                     [](const ParamSpec& q) { return q.name == "amount"; })) {
                        reader.error(spec.name, "texture type \"" + tex->type +
                                                    "\" perturbs no normal (expected a pattern "
                                                    "texture such as ripples, bumps or marble)");
                        break;
                    }
                    // Warps move the point a colour is looked up at; where POV-Ray samples a
                    // warped normal pattern is not measured (docs/povray-compat.md "Warps").
                    if (normal && spec.texture_only && tex->params.values().count("warps") &&
                        !tex->params.warps("warps").empty()) {
                        reader.error(spec.name, "texture type \"" + tex->type +
                                                    "\" with warps perturbs no normal (glint "
                                                    "warps colours only; expected no warps)");
                        break;
                    }
                    auto td = std::make_shared<TextureDesc>();
                    td->type = tex->type;
                    td->params = std::move(tex->params);
                    td->loc = tex->loc;
                    desc.params.set(spec.name, TextureDescPtr(std::move(td)));
                }
                break;
            }
            if (node && spec.texture_only) {
                reader.error(spec.name, "not a texture (expected a map with a type naming a "
                                        "pattern texture, got " +
                                            node->describe() + ")");
                break;
            }
            if (spec.data) {
                // Data colours keep their double value too (ParamValues::color_precise).
                const std::optional<Vec3d> c = reader.color_double(spec.name, spec.min, spec.max);
                desc.params.set(spec.name,
                                c ? Color(static_cast<float>(c->x), static_cast<float>(c->y),
                                          static_cast<float>(c->z))
                                  : std::get<Color>(spec.default_value));
                if (c) desc.params.set_precise(spec.name, *c);
                break;
            }
            desc.params.set(spec.name, reader.color(spec.name, std::get<Color>(spec.default_value),
                                                    spec.min, spec.max));
            break;
        }
        case ParamType::vec3: {
            Vec3d v = reader.vec3(spec.name, std::get<Vec3d>(spec.default_value));
            if (spec.nonzero && v.length() == 0.0)
                reader.error(spec.name, "zero vector (expected a direction)");
            else if (max_abs_component(v) > spec.max)
                reader.error(spec.name, "out of range (expected components within +-" +
                                            format_number(spec.max) + ")");
            desc.params.set(spec.name, v);
            break;
        }
        case ParamType::transform: {
            const ir::Node* node = reader.get(spec.name);
            desc.params.set(spec.name, node ? read_transform_ops(*node, reader.subject(spec.name),
                                                                 reader.diagnostics())
                                            : std::get<Mat4d>(spec.default_value));
            break;
        }
        case ParamType::warps: {
            const ir::Node* node = reader.get(spec.name);
            desc.params.set(
                spec.name, node ? read_warps(*node, reader.subject(spec.name), reader.diagnostics())
                                : std::get<WarpList>(spec.default_value));
            break;
        }
        case ParamType::color_map: {
            const ir::Node* node = reader.get(spec.name);
            desc.params.set(spec.name, node ? read_color_map(*node, reader.subject(spec.name), spec,
                                                             registry, reader.diagnostics())
                                            : std::get<ColorMap>(spec.default_value));
            break;
        }
        case ParamType::string: {
            if (spec.required && !reader.has(spec.name)) {
                (void)reader.required_string(spec.name); // reports `key "NAME" is missing`
                break;
            }
            std::string v = reader.string(spec.name, std::get<std::string>(spec.default_value));
            if (!spec.choices.empty() &&
                std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end()) {
                std::string list;
                for (const std::string& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
                reader.error(spec.name,
                             "unknown value \"" + v + "\" (expected one of: " + list + ")");
            }
            desc.params.set(spec.name, std::move(v));
            break;
        }
        }
    }
    if (!info->presets.empty()) {
        // The selected preset's values replace the defaults of what the scene did not write.
        const auto preset = info->presets.find(desc.params.string("preset"));
        if (preset != info->presets.end())
            for (const auto& [name, value] : preset->second)
                if (!desc.params.given(name)) desc.params.set(name, value);
    }
    // Materials and lights may name the colour space of their colours (docs/colour.md); a
    // texture's own `colorspace` is its file's (the image texture's parameter).
    if (kind == PluginKind::material || kind == PluginKind::light)
        desc.colorspace = reader.string("colorspace", "");
    reader.finish();
    return desc;
}

} // namespace glint
