#include "validate_plugin.h"

#include <algorithm>

namespace glint {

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
                    auto td = std::make_shared<TextureDesc>();
                    td->type = tex->type;
                    td->params = std::move(tex->params);
                    td->loc = tex->loc;
                    desc.params.set(spec.name, TextureDescPtr(std::move(td)));
                }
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
        case ParamType::string: {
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
    reader.finish();
    return desc;
}

} // namespace glint
