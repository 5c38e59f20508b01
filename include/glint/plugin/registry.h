#pragma once
// The plugin registry: type name -> kind, parameter schema and factory. Built-in plugins register
// through the same table as shared-library ones, explicitly (register_builtins), never through
// static initialisers. The registry is owned by the RenderContext, not global.
#include "glint/plugin/params.h"
#include "glint/render/integrator.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint {

enum class PluginKind { material, light, texture, integrator };

const char* to_string(PluginKind kind);

// Where render space is: world position = render position + render_origin. Factories of plugins
// that hold positions (lights) subtract it.
struct CreateContext {
    Vec3d render_origin;
};

struct PluginInfo {
    PluginKind kind = PluginKind::material;
    std::string type;
    std::string doc;
    std::vector<ParamSpec> params;
    std::function<std::unique_ptr<Material>(const ParamValues&, const CreateContext&)> make_material;
    std::function<std::unique_ptr<Light>(const ParamValues&, const CreateContext&)> make_light;
    std::function<std::unique_ptr<Integrator>(const ParamValues&, const CreateContext&)>
        make_integrator;
};

class PluginRegistry {
  public:
    void add(PluginInfo info);
    // nullptr if no plugin of that kind and type exists.
    const PluginInfo* find(PluginKind kind, const std::string& type) const;
    // Sorted type names of one kind, for "unknown type" messages and `glint plugins`.
    std::vector<std::string> types(PluginKind kind) const;

  private:
    std::map<std::pair<PluginKind, std::string>, PluginInfo> m_plugins;
};

// Registers the built-in placeholder shading (diffuse material, point light, direct integrator).
void register_builtins(PluginRegistry& registry);

} // namespace glint
