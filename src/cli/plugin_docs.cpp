#include "plugin_docs.h"

#include "glint/core/error.h"

#include <algorithm>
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
    case ParamType::boolean: return "true, false";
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

} // namespace

std::string plugin_listing(const PluginRegistry& registry, const std::string& name) {
    std::ostringstream out;
    bool found = false;
    for (const PluginInfo* info : sorted(registry)) {
        if (!name.empty() && info->type != name) continue;
        found = true;
        out << to_string(info->kind) << " " << info->type << " ("
            << (info->file.empty() ? "built in" : info->file) << ")\n  " << info->doc << "\n";
        for (const ParamSpec& p : info->params)
            out << "    " << p.name << ": " << to_string(p.type) << " = " << value_text(p.default_value)
                << "  (" << range_text(p) << ")  " << p.doc << "\n";
    }
    if (!found)
        throw Error(ErrorKind::scene, "plugin \"" + name + "\": not found in built-ins or in the "
                                                          "plugin folders");
    return out.str();
}

std::string plugin_markdown(const PluginRegistry& registry) {
    std::ostringstream out;
    out << "# glint plugins\n\n"
        << "Generated from the plugins' parameter schemas by `glint plugins --markdown`; a test "
           "fails when this file is stale. Every parameter is optional and takes the default "
           "shown; an unknown parameter is an error.\n";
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
            out << "| `" << p.name << "` | " << to_string(p.type) << " | `"
                << value_text(p.default_value) << "` | " << range_text(p) << " | " << p.doc
                << " |\n";
    }
    return out.str();
}

} // namespace glint::cli
