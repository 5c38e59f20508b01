#pragma once
// The plugin registry: type name -> kind, parameter schema and factory. Every material, light,
// texture and integrator is a shared-library plugin, loaded with dlopen by type name on first
// use, only from the registry's plugin folders, so a scene can never name a file to load
// code from. The registry is owned by whoever renders (no global state).
#include "glint/plugin/plugin_abi.h"

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace glint {

struct PluginInfo {
    PluginKind kind = PluginKind::material;
    std::string type;
    std::string doc;
    std::vector<ParamSpec> params;
    PresetTable presets;
    std::string file; // the shared library it came from; empty for built-ins
    std::function<std::unique_ptr<Material>(const ParamValues&, const CreateContext&)>
        make_material;
    std::function<std::unique_ptr<Light>(const ParamValues&, const CreateContext&)> make_light;
    std::function<std::unique_ptr<Integrator>(const ParamValues&, const CreateContext&)>
        make_integrator;
    std::function<std::unique_ptr<Texture>(const ParamValues&, const CreateContext&)> make_texture;
};

class PluginRegistry {
  public:
    // `plugin_dirs` are searched in order for <type>.so.
    explicit PluginRegistry(std::vector<std::string> plugin_dirs = {});
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    void add(PluginInfo info);

    // The plugin of that kind and type, loading <type>.so on first use; nullptr if there is none.
    // Throws Error(scene) naming the file when a plugin file is broken (no entry point, other ABI
    // version, other kind, type name different from the file name).
    const PluginInfo* find(PluginKind kind, const std::string& type) const;

    // Sorted type names of one kind: built-ins and every plugin file in the folders, read from
    // the files' .note.glint sections without loading any (for "unknown type" messages).
    std::vector<std::string> types(PluginKind kind) const;

    // Every plugin of every kind, loading all plugin files that carry a glint note; files that
    // fail to load are skipped and listed by broken_files(). For `glint plugins`.
    std::vector<const PluginInfo*> all() const;
    // File or refused folder -> why it was skipped by all() or types().
    std::map<std::string, std::string> broken_files() const;

    // Shared-library files loaded so far, in load order (for the render log and stats).
    std::vector<std::string> loaded_files() const;

    const std::vector<std::string>& plugin_dirs() const { return m_dirs; }

  private:
    // Throws Error(scene) when `dir` is refused (plugin_trust.h); the verdict is kept.
    void check_folder(const std::string& dir) const;
    // Checks owner and mode of `path` and reads its .note.glint without loading it; throws
    // Error(scene) naming the file when it is not a trusted glint plugin of `expected_type`.
    PluginKind inspect(const std::string& path, const std::string& expected_type) const;
    const PluginInfo* load_file(const std::string& path, const std::string& expected_type) const;
    std::vector<std::string> plugin_files() const;

    std::vector<std::string> m_dirs;
    mutable std::recursive_mutex m_mutex;
    mutable std::map<std::pair<PluginKind, std::string>, PluginInfo> m_plugins;
    mutable std::map<std::string, const PluginInfo*> m_by_file;
    mutable std::vector<std::string> m_load_order;
    mutable std::vector<void*> m_handles;
    mutable std::map<std::string, std::string> m_broken;
    mutable std::map<std::string, std::string> m_folder_verdicts; // folder -> refusal, or ""
    mutable std::map<std::string, PluginKind> m_note_kind;        // file -> kind in its note
};

// The default plugin folders: $GLINT_PLUGIN_PATH (colon-separated) first, then the plugins
// built or installed with libglint_core.so (shipped_plugin_dir(), core/install_paths.h).
std::vector<std::string> default_plugin_dirs();

} // namespace glint
