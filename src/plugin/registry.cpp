#include "glint/plugin/registry.h"

#include "glint/core/error.h"
#include "glint/core/install_paths.h"
#include "plugin/plugin_note.h"
#include "plugin/plugin_trust.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace glint {

namespace {

// Type names are plain identifiers, so no scene value can turn into a path.
bool is_type_name(const std::string& s) {
    if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
}

// The parameter every light takes (Light::shadowless): POV-Ray's `shadowless` fill light.
ParamSpec shadowless_param() {
    ParamSpec spec;
    spec.name = "shadowless";
    spec.type = ParamType::boolean;
    spec.default_value = false;
    spec.doc = "a fill light: casts no shadows and lights only the diffuse term, with no "
               "highlights (POV-Ray's shadowless)";
    return spec;
}

} // namespace

const char* to_string(PluginKind kind) {
    switch (kind) {
    case PluginKind::material:
        return "material";
    case PluginKind::light:
        return "light";
    case PluginKind::texture:
        return "texture";
    case PluginKind::integrator:
        return "integrator";
    }
    return "?";
}

PluginRegistry::PluginRegistry(std::vector<std::string> plugin_dirs)
    : m_dirs(std::move(plugin_dirs)) {}

// Plugin libraries stay loaded until the process ends: objects they created may outlive the
// registry, and unloading code that still has live objects is undefined behaviour.
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::add(PluginInfo info) {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    auto key = std::make_pair(info.kind, info.type);
    m_plugins[key] = std::move(info);
}

const PluginInfo* PluginRegistry::load_file(const std::string& path,
                                            const std::string& expected_type) const {
    if (auto it = m_by_file.find(path); it != m_by_file.end()) return it->second;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = ::dlerror();
        throw Error(ErrorKind::scene, "plugin \"" + path + "\": cannot be loaded (" +
                                          (why ? why : "unknown dlopen error") + ")");
    }
    m_handles.push_back(handle);
    using Entry = const PluginDescriptor* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, GLINT_PLUGIN_ENTRY_NAME));
    if (!entry)
        throw Error(ErrorKind::scene, "plugin \"" + path + "\": not a glint plugin (no " +
                                          GLINT_PLUGIN_ENTRY_NAME + " entry point)");
    const PluginDescriptor* d = entry();
    if (!d || d->abi_version != k_plugin_abi_version)
        throw Error(ErrorKind::scene, "plugin \"" + path + "\": built for plugin ABI version " +
                                          (d ? std::to_string(d->abi_version) : "?") +
                                          " (expected " + std::to_string(k_plugin_abi_version) +
                                          "; rebuild it against this glint)");
    if (auto note = m_note_kind.find(path); note != m_note_kind.end() && note->second != d->kind)
        throw Error(ErrorKind::scene, "plugin \"" + path + "\": its descriptor says " +
                                          to_string(d->kind) + " and its .note.glint says " +
                                          to_string(note->second) + " (rebuild it)");
    if (!d->type || expected_type != d->type)
        throw Error(ErrorKind::scene, "plugin \"" + path + "\": declares type \"" +
                                          (d->type ? d->type : "") + "\" (expected \"" +
                                          expected_type + "\", its file name)");
    const bool factory_ok = (d->kind == PluginKind::material && d->make_material) ||
                            (d->kind == PluginKind::light && d->make_light) ||
                            (d->kind == PluginKind::integrator && d->make_integrator) ||
                            (d->kind == PluginKind::texture && d->make_texture);
    if (!factory_ok)
        throw Error(ErrorKind::scene,
                    "plugin \"" + path + "\": has no factory for its kind " + to_string(d->kind));
    PluginInfo info;
    info.kind = d->kind;
    info.type = d->type;
    info.doc = d->doc ? d->doc : "";
    if (d->params) info.params = *d->params;
    if (info.kind == PluginKind::light) info.params.push_back(shadowless_param());
    if (d->presets) info.presets = *d->presets;
    info.file = path;
    info.make_material = d->make_material;
    info.make_light = d->make_light;
    info.make_integrator = d->make_integrator;
    info.make_texture = d->make_texture;
    auto key = std::make_pair(info.kind, info.type);
    auto [it, inserted] = m_plugins.emplace(key, std::move(info));
    if (!inserted && it->second.file != path) {
        // A plugin of this kind and type was found earlier (a built-in or an earlier folder).
        m_by_file[path] = &it->second;
        return &it->second;
    }
    m_by_file[path] = &it->second;
    m_load_order.push_back(path);
    return &it->second;
}

void PluginRegistry::check_folder(const std::string& dir) const {
    auto it = m_folder_verdicts.find(dir);
    if (it == m_folder_verdicts.end())
        it = m_folder_verdicts.emplace(dir, untrusted_folder_message(dir)).first;
    if (!it->second.empty()) throw Error(ErrorKind::scene, it->second);
}

PluginKind PluginRegistry::inspect(const std::string& path,
                                   const std::string& expected_type) const {
    if (auto it = m_note_kind.find(path); it != m_note_kind.end()) return it->second;
    const std::string where = "plugin \"" + path + "\": ";
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(ErrorKind::scene, where + "cannot be opened");
    struct stat st {};
    const std::string untrusted =
        ::fstat(fd, &st) == 0 ? untrusted_reason(st) : std::string("cannot be checked");
    std::string why;
    std::optional<PluginNote> note;
    if (untrusted.empty()) note = read_plugin_note(fd, why);
    ::close(fd);
    if (!untrusted.empty()) throw Error(ErrorKind::scene, where + untrusted + "; " + k_trust_rule);
    // Nothing in the file has run: dlopen, which runs its constructors, comes only after this.
    if (!note)
        throw Error(ErrorKind::scene,
                    where + "not a glint plugin (" + why + "; it was not loaded)");
    if (note->abi_version != k_plugin_abi_version)
        throw Error(ErrorKind::scene, where + "built for plugin ABI version " +
                                          std::to_string(note->abi_version) + " (expected " +
                                          std::to_string(k_plugin_abi_version) +
                                          "; rebuild it against this glint)");
    if (note->type != expected_type)
        throw Error(ErrorKind::scene, where + "declares type \"" + note->type + "\" (expected \"" +
                                          expected_type + "\", its file name)");
    m_note_kind[path] = note->kind;
    return note->kind;
}

const PluginInfo* PluginRegistry::find(PluginKind kind, const std::string& type) const {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    if (auto it = m_plugins.find({kind, type}); it != m_plugins.end()) return &it->second;
    if (!is_type_name(type)) return nullptr;
    for (const std::string& dir : m_dirs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec)) continue;
        check_folder(dir);
        const std::string path = (std::filesystem::path(dir) / (type + ".so")).string();
        if (!std::filesystem::is_regular_file(path, ec)) continue;
        const PluginKind found = inspect(path, type);
        if (found != kind)
            throw Error(ErrorKind::scene, "plugin \"" + path + "\": is a " + to_string(found) +
                                              " plugin (expected a " + to_string(kind) + ")");
        return load_file(path, type);
    }
    return nullptr;
}

std::vector<std::string> PluginRegistry::plugin_files() const {
    std::vector<std::string> files;
    for (const std::string& dir : m_dirs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec)) continue;
        try {
            check_folder(dir);
        } catch (const Error& e) {
            m_broken[dir] = e.diagnostics().front().message;
            continue;
        }
        // Sorted within the folder only: the folders' order is the search order, so the first
        // file of a type that all() loads is the one find() would load (a sort over every
        // folder let /tmp/ci/build's hall.so shadow a $GLINT_PLUGIN_PATH copy in /tmp/glint-…).
        const std::size_t first = files.size();
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
            const std::filesystem::path& p = entry.path();
            if (p.extension() == ".so" && is_type_name(p.stem().string()))
                files.push_back(p.string());
        }
        std::sort(files.begin() + static_cast<std::ptrdiff_t>(first), files.end());
    }
    return files;
}

std::vector<const PluginInfo*> PluginRegistry::all() const {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    for (const std::string& file : plugin_files()) {
        try {
            const std::string type = std::filesystem::path(file).stem().string();
            inspect(file, type);
            load_file(file, type);
        } catch (const Error& e) {
            // A broken file must not hide the working ones; it is reported by broken_files().
            m_broken[file] = e.diagnostics().front().message;
        }
    }
    std::vector<const PluginInfo*> out;
    for (const auto& [key, info] : m_plugins) out.push_back(&info);
    return out;
}

std::vector<std::string> PluginRegistry::types(PluginKind kind) const {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    std::vector<std::string> names;
    for (const auto& [key, info] : m_plugins)
        if (key.first == kind) names.push_back(info.type);
    // From the files' notes alone: an "unknown type" message loads no plugin.
    for (const std::string& file : plugin_files()) {
        try {
            const std::string type = std::filesystem::path(file).stem().string();
            if (inspect(file, type) == kind) names.push_back(type);
        } catch (const Error& e) {
            m_broken[file] = e.diagnostics().front().message;
        }
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

std::map<std::string, std::string> PluginRegistry::broken_files() const {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    return m_broken;
}

std::vector<std::string> PluginRegistry::loaded_files() const {
    std::lock_guard<std::recursive_mutex> lock(m_mutex);
    return m_load_order;
}

std::vector<std::string> default_plugin_dirs() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("GLINT_PLUGIN_PATH"); env && *env) {
        std::string paths(env);
        std::size_t start = 0;
        while (start <= paths.size()) {
            const std::size_t colon = paths.find(':', start);
            const std::string dir =
                paths.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
            if (!dir.empty()) dirs.push_back(dir);
            if (colon == std::string::npos) break;
            start = colon + 1;
        }
    }
    dirs.push_back(shipped_plugin_dir());
    return dirs;
}

} // namespace glint
