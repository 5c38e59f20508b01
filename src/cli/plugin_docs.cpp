#include "plugin_docs.h"
#include "json.h"

#include "glint/core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace glint::cli {

namespace {

std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string value_text(const ParamValue& v) {
    if (auto d = std::get_if<double>(&v)) return number_text(*d);
    if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
    if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (auto c = std::get_if<Color>(&v)) {
        if ((*c)[0] == (*c)[1] && (*c)[1] == (*c)[2]) return number_text((*c)[0]);
        return "[" + number_text((*c)[0]) + ", " + number_text((*c)[1]) + ", " +
               number_text((*c)[2]) + "]";
    }
    if (auto p = std::get_if<Vec3d>(&v))
        return "[" + number_text(p->x) + ", " + number_text(p->y) + ", " + number_text(p->z) + "]";
    if (std::holds_alternative<Mat4d>(v) || std::holds_alternative<WarpList>(v))
        return "[]"; // only the identity is a default
    if (auto m = std::get_if<ColorMap>(&v)) {
        std::string out;
        for (const ColorMapEntry& e : *m)
            out += (out.empty() ? "" : ", ") +
                   ("[" + number_text(e.value) + ", " + value_text(ParamValue(e.color)) + "]");
        return "[" + out + "]";
    }
    return "\"" + std::get<std::string>(v) + "\"";
}

std::string range_text(const ParamSpec& spec) {
    switch (spec.type) {
    case ParamType::number:
    case ParamType::integer:
    case ParamType::color:
        return "[" + number_text(spec.min) + ", " + number_text(spec.max) + "]";
    case ParamType::vec3:
        return std::string(spec.nonzero ? "non-zero, " : "") + "components within ±" +
               number_text(spec.max);
    case ParamType::string: {
        std::string list;
        for (const std::string& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        return list.empty() ? "any" : list;
    }
    case ParamType::boolean:
        return "true, false";
    case ParamType::transform:
        return "operations";
    case ParamType::color_map:
        return "1 to 256 [value, colour or texture], values in [0, 1], non-decreasing";
    case ParamType::warps:
        return "up to 64 warps";
    }
    return "";
}

std::vector<const PluginInfo*> sorted(const PluginRegistry& registry) {
    std::vector<const PluginInfo*> all = registry.all();
    std::sort(all.begin(), all.end(), [](const PluginInfo* a, const PluginInfo* b) {
        return std::make_pair(static_cast<int>(a->kind), a->type) <
               std::make_pair(static_cast<int>(b->kind), b->type);
    });
    return all;
}

std::string json_number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

std::string json_range(double lo, double hi) {
    std::string out;
    if (std::isfinite(lo)) out += ", \"minimum\": " + json_number(lo);
    if (std::isfinite(hi)) out += ", \"maximum\": " + json_number(hi);
    return out;
}

std::string json_value(const ParamValue& v) {
    if (auto d = std::get_if<double>(&v)) return json_number(*d);
    if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
    if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (auto c = std::get_if<Color>(&v)) {
        if ((*c)[0] == (*c)[1] && (*c)[1] == (*c)[2]) return json_number((*c)[0]);
        return "[" + json_number((*c)[0]) + ", " + json_number((*c)[1]) + ", " +
               json_number((*c)[2]) + "]";
    }
    if (auto p = std::get_if<Vec3d>(&v))
        return "[" + json_number(p->x) + ", " + json_number(p->y) + ", " + json_number(p->z) + "]";
    if (std::holds_alternative<Mat4d>(v) || std::holds_alternative<WarpList>(v)) return "[]";
    if (auto m = std::get_if<ColorMap>(&v)) {
        std::string out;
        for (const ColorMapEntry& e : *m)
            out += (out.empty() ? "" : ", ") +
                   ("[" + json_number(e.value) + ", " + json_value(ParamValue(e.color)) + "]");
        return "[" + out + "]";
    }
    return json_string(std::get<std::string>(v));
}

std::string json_param(const ParamSpec& p) {
    std::string type;
    switch (p.type) {
    case ParamType::number:
        type = "\"type\": \"number\"" + json_range(p.min, p.max);
        break;
    case ParamType::integer:
        type = "\"type\": \"integer\"" + json_range(p.min, p.max);
        break;
    case ParamType::boolean:
        type = "\"type\": \"boolean\"";
        break;
    case ParamType::string: {
        type = "\"type\": \"string\"";
        if (!p.choices.empty()) {
            type += ", \"enum\": [";
            for (std::size_t i = 0; i < p.choices.size(); ++i)
                type += (i ? ", " : "") + json_string(p.choices[i]);
            type += "]";
        }
        break;
    }
    case ParamType::color: {
        const std::string item = "{\"type\": \"number\"" + json_range(p.min, p.max) + "}";
        type = "\"oneOf\": [" + item +
               ", {\"type\": \"array\", \"minItems\": 3, \"maxItems\": 3, "
               "\"items\": " +
               item + "}" + (p.texturable ? ", {\"$ref\": \"#/$defs/texture\"}" : "") + "]";
        if (p.texture_only) type = "\"$ref\": \"#/$defs/texture\"";
        break;
    }
    case ParamType::vec3:
        type = "\"type\": \"array\", \"minItems\": 3, \"maxItems\": 3, \"items\": {\"type\": "
               "\"number\"" +
               json_range(-p.max, p.max) + "}";
        break;
    case ParamType::transform:
        type = "\"$ref\": \"#/$defs/transform\"";
        break;
    case ParamType::warps:
        type = "\"$ref\": \"#/$defs/warps\"";
        break;
    case ParamType::color_map: {
        const std::string item = "{\"type\": \"number\"" + json_range(p.min, p.max) + "}";
        type = "\"type\": \"array\", \"minItems\": 1, \"maxItems\": 256, \"items\": {\"type\": "
               "\"array\", \"prefixItems\": [{\"type\": \"number\", \"minimum\": 0, \"maximum\": "
               "1}, {\"oneOf\": [" +
               item +
               ", {\"type\": \"array\", \"minItems\": 3, \"maxItems\": 3, \"items\": " + item +
               "}, {\"$ref\": \"#/$defs/texture\"}]}], \"minItems\": 2, \"maxItems\": 2}";
        break;
    }
    }
    return json_string(p.name) + ": {\"title\": " + json_string(p.name) +
           ", \"description\": " + json_string(p.doc) +
           ", \"default\": " + json_value(p.default_value) + ", " + type + "}";
}

} // namespace

std::string plugin_json_schema(const PluginRegistry& registry,
                               const std::string& default_integrator) {
    const std::vector<const PluginInfo*> all = sorted(registry);
    std::ostringstream out;
    out << "{\n";
    bool first = true;
    for (PluginKind kind :
         {PluginKind::material, PluginKind::light, PluginKind::texture, PluginKind::integrator}) {
        const std::string k = to_string(kind);
        std::vector<const PluginInfo*> of_kind;
        for (const PluginInfo* info : all)
            if (info->kind == kind) of_kind.push_back(info);
        for (const PluginInfo* info : of_kind) {
            out << (first ? "" : ",\n") << "  " << json_string(info->type + "_" + k)
                << ": {\"title\": " << json_string(info->type + " " + k)
                << ", \"description\": " << json_string(info->doc)
                << ", \"type\": \"object\", \"additionalProperties\": false, \"properties\": {"
                << "\"type\": {\"const\": " << json_string(info->type) << "}";
            // Materials and lights may name their colours' colour space (docs/colour.md).
            if (kind == PluginKind::material || kind == PluginKind::light)
                out << ", \"colorspace\": {\"type\": \"string\", \"description\": "
                    << json_string("OCIO colour space (or alias, or role) this " + k +
                                   "'s colours are written in; default: the scene's "
                                   "colors.colorspace")
                    << "}";
            for (const ParamSpec& p : info->params) out << ", " << json_param(p);
            out << "}";
            std::string required;
            for (const ParamSpec& p : info->params)
                if (p.required) required += (required.empty() ? "" : ", ") + json_string(p.name);
            if (!required.empty()) out << ", \"required\": [" << required << "]";
            out << "}";
            first = false;
        }
        std::string names, branches;
        for (const PluginInfo* info : of_kind) {
            names += (names.empty() ? "" : ", ") + json_string(info->type);
            const bool is_default =
                kind == PluginKind::integrator && info->type == default_integrator;
            const std::string match =
                is_default ? "{\"anyOf\": [{\"not\": {\"required\": [\"type\"]}}, {\"properties\": "
                             "{\"type\": {\"const\": " +
                                 json_string(info->type) + "}}}]}"
                           // "required": a missing type must not select this branch vacuously.
                           : "{\"required\": [\"type\"], \"properties\": {\"type\": {\"const\": " +
                                 json_string(info->type) + "}}}";
            branches += std::string(branches.empty() ? "" : ", ") + "{\"if\": " + match +
                        ", \"then\": {\"$ref\": \"#/$defs/" + info->type + "_" + k + "\"}}";
        }
        out << ",\n  " << json_string(k) << ": {\"title\": " << json_string(k)
            << ", \"description\": "
            << json_string("A " + k + "; `type` selects the plugin (see docs/plugins.md).")
            << ", \"type\": \"object\""
            << (kind == PluginKind::integrator ? "" : ", \"required\": [\"type\"]")
            << ", \"properties\": {\"type\": {\"enum\": [" << names << "]}}, \"allOf\": ["
            << branches << "]}";
    }
    out << "\n}\n";
    return out.str();
}

std::string plugin_listing(const PluginRegistry& registry, const std::string& name) {
    std::ostringstream out;
    bool found = false;
    for (const PluginInfo* info : sorted(registry)) {
        if (!name.empty() && info->type != name) continue;
        found = true;
        out << to_string(info->kind) << " " << info->type << " ("
            << (info->file.empty() ? "built in" : info->file) << ")\n  " << info->doc << "\n";
        for (const ParamSpec& p : info->params)
            out << "    " << p.name << ": " << (p.texture_only ? "texture" : to_string(p.type))
                << (p.texturable && !p.texture_only ? " or texture" : "") << " = "
                << (p.texture_only ? std::string("none")
                    : p.required   ? std::string("required")
                                   : value_text(p.default_value))
                << "  (" << range_text(p) << ")  " << p.doc << "\n";
    }
    if (!found)
        throw Error(ErrorKind::scene, "plugin \"" + name +
                                          "\": not found in built-ins or in the "
                                          "plugin folders");
    for (const auto& [file, why] : registry.broken_files()) out << "not loaded: " << why << "\n";
    return out.str();
}

std::string plugin_markdown(const PluginRegistry& registry) {
    std::ostringstream out;
    out << "# glint plugins\n\n"
        << "Generated from the plugins' parameter schemas by `glint plugins --markdown`; a test "
           "fails when this file is stale. Every parameter is optional and takes the default "
           "shown, except those whose default reads `required`; an unknown parameter is an "
           "error.\n\n"
        << "A material owns its shading model: at each hit the integrator asks it once for its "
           "local response (through a light-query service that traces shadow rays) and the rays "
           "it scatters. The design, and why, is in [material-contract.md](material-contract.md)."
           "\n\n"
        << "## Trust\n\n"
        << "A plugin is code that runs with the rights of whoever renders, so glint loads it only "
           "from places no other user can change.\n\n"
        << "- **Folders**: each folder of `$GLINT_PLUGIN_PATH` (colon-separated, searched first), "
           "then `glint/plugins` beside glint's library `libglint_core.so` (`lib/glint/plugins` "
           "of the build tree or the install prefix). A scene names a type, "
           "never a file: the type must be a plain identifier, and only `<type>.so` in these "
           "folders is looked at.\n"
        << "- **Who may write them**: you (the effective user) and root. A plugin folder, every "
           "folder above it, and each plugin file must be owned by you or root and writable by "
           "neither its group nor every user; a folder above may be writable by others only "
           "when it is sticky (like `/tmp`: others cannot rename what they do not own). "
           "Otherwise the folder or file is refused with exit 2, for example `plugin folder "
           "\"/x\": writable by every user (mode 0777); glint loads plugins only from files and "
           "folders that no user but you and root can write (docs/plugins.md, \"Trust\")`. "
           "`glint plugins` lists refused folders as `not loaded:`.\n"
        << "- **What is run**: before `dlopen` (which runs a library's constructors) glint reads "
           "the file's ELF section table and requires a `.note.glint` note, `abi=N kind=K "
           "type=T`, that the `GLINT_PLUGIN` macro writes (`include/glint/plugin/plugin_abi.h`; "
           "the build defines `GLINT_PLUGIN_KIND_NAME` and `GLINT_PLUGIN_TYPE_NAME` from "
           "`plugins/<kind>/<type>.cpp`). A shared library without it is never opened: `not a "
           "glint plugin (no .note.glint section; it was not loaded)`. The note, not a manifest "
           "generated at build time, because it travels with the file: a plugin copied into a "
           "`$GLINT_PLUGIN_PATH` folder needs nothing beside it, and a stale manifest cannot "
           "disagree with the library it describes. An ABI version or type in the note that "
           "does not match is refused before loading too.\n"
        << "- **When**: a plugin is loaded the first time a scene uses its type. An unknown "
           "(misspelt) type loads nothing: the list of known types in its error message is "
           "read from the notes. `glint plugins` loads every file that carries a note, to show "
           "its parameters.\n\n"
        << "This guards against other users, not against you: a file you or root put in a "
           "plugin folder with a valid note is trusted.\n";
    int kind = -1;
    for (const PluginInfo* info : sorted(registry)) {
        if (static_cast<int>(info->kind) != kind) {
            kind = static_cast<int>(info->kind);
            out << "\n## " << to_string(info->kind) << "s\n";
        }
        out << "\n### `" << info->type << "`" << (info->file.empty() ? " (built in)" : "") << "\n\n"
            << info->doc << "\n\n";
        if (info->params.empty()) {
            out << "No parameters.\n";
            continue;
        }
        out << "| parameter | type | default | range | meaning |\n|---|---|---|---|---|\n";
        for (const ParamSpec& p : info->params)
            out << "| `" << p.name << "` | " << (p.texture_only ? "texture" : to_string(p.type))
                << (p.texturable && !p.texture_only ? " or texture" : "") << " | `"
                << (p.texture_only ? std::string("none")
                    : p.required   ? std::string("required")
                                   : value_text(p.default_value))
                << "` | " << range_text(p) << " | " << p.doc << " |\n";
        if (!info->presets.empty()) {
            out << "\nPresets (`preset`), applied to the parameters a scene does not write:\n\n";
            for (const auto& [name, values] : info->presets) {
                std::string list;
                for (const auto& [key, value] : values)
                    list +=
                        (list.empty() ? "" : ", ") + ("`" + key + ": " + value_text(value) + "`");
                out << "- `" << name << "`: " << (list.empty() ? "the schema defaults" : list)
                    << "\n";
            }
        }
    }
    return out.str();
}

} // namespace glint::cli
