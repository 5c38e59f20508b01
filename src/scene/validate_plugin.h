#pragma once
// Checks one plugin object ({type: NAME, params...}) against the registry: the type must exist
// (otherwise the available ones are listed) and every parameter must match the schema.
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

#include <optional>

namespace glint {

std::optional<PluginDesc> validate_plugin(ObjectReader& reader, PluginKind kind,
                                          const PluginRegistry& registry,
                                          const std::string& fallback_type = {});

} // namespace glint
