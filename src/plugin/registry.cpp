#include "glint/plugin/registry.h"

namespace glint {

const char* to_string(PluginKind kind) {
    switch (kind) {
    case PluginKind::material: return "material";
    case PluginKind::light: return "light";
    case PluginKind::texture: return "texture";
    case PluginKind::integrator: return "integrator";
    }
    return "?";
}

void PluginRegistry::add(PluginInfo info) {
    auto key = std::make_pair(info.kind, info.type);
    m_plugins[key] = std::move(info);
}

const PluginInfo* PluginRegistry::find(PluginKind kind, const std::string& type) const {
    auto it = m_plugins.find({kind, type});
    return it == m_plugins.end() ? nullptr : &it->second;
}

std::vector<std::string> PluginRegistry::types(PluginKind kind) const {
    std::vector<std::string> names;
    for (const auto& [key, info] : m_plugins)
        if (key.first == kind) names.push_back(key.second);
    return names;
}

} // namespace glint
