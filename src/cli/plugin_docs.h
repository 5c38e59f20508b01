#pragma once
// `glint plugins`: the plugins' schemas as text, or as the Markdown of docs/plugins.md.
#include "glint/plugin/registry.h"

#include <string>

namespace glint::cli {

// All plugins (or only `name`) as a readable listing. Throws Error(scene) for an unknown name.
std::string plugin_listing(const PluginRegistry& registry, const std::string& name);

// docs/plugins.md, generated from the schemas.
std::string plugin_markdown(const PluginRegistry& registry);

} // namespace glint::cli
