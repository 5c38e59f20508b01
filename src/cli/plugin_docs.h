#pragma once
// `glint plugins`: the plugins' schemas as text, or as the Markdown of docs/plugins.md.
#include "glint/plugin/registry.h"

#include <string>

namespace glint::cli {

// All plugins (or only `name`) as a readable listing. Throws Error(scene) for an unknown name.
std::string plugin_listing(const PluginRegistry& registry, const std::string& name);

// docs/plugins.md, generated from the schemas.
std::string plugin_markdown(const PluginRegistry& registry);

// The plugin part of docs/scene.schema.json: a JSON object of JSON Schema $defs, one per plugin
// ("<type>_<kind>") and one per kind ("material", "light", "integrator") that dispatches on type.
std::string plugin_json_schema(const PluginRegistry& registry,
                               const std::string& default_integrator);

} // namespace glint::cli
