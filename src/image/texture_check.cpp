// glint check's image textures (glint/image/texture_check.h): the checks of the image texture
// plugin's factory (plugins/texture/image.cpp, make and linear_texture) up to its pixel limit,
// with the plugin's messages, and nothing after (no colour space, no cache, no decoding).
#include "glint/image/texture_check.h"

#include "glint/core/read_failure.h"
#include "glint/core/stop.h"
#include "glint/image/texture_limits.h"
#include "image/oiio/oiio_module.h"

#include <filesystem>
#include <map>
#include <optional>

namespace glint {

namespace {

namespace fs = std::filesystem;

struct Problem {
    ErrorKind kind;
    std::string message;
};

class TextureChecker {
  public:
    TextureChecker(const SceneDesc& scene, const StopToken* stop)
        // render_scene.cpp's CreateContext::scene_directory, which the plugin resolves against.
        : m_folder(fs::path(scene.file).parent_path().string()), m_stop(stop) {}

    // As instantiate.cpp's with_textures(): the parameters in name order, a texture's own
    // textures before it, at the texture's location or else its owner's.
    void params(const ParamValues& values, const SourceLoc& loc) {
        for (const auto& [name, value] : values.values()) {
            if (auto desc = std::get_if<TextureDescPtr>(&value); desc && *desc)
                texture(**desc, loc);
            if (auto map = std::get_if<ColorMap>(&value))
                for (const ColorMapEntry& e : *map)
                    if (e.desc) texture(*e.desc, loc);
        }
    }
    void texture(const TextureDesc& desc, const SourceLoc& owner) {
        const SourceLoc& at = desc.loc.file.empty() ? owner : desc.loc;
        params(desc.params, at);
        if (desc.type != "image") return;
        auto it = desc.params.values().find("file");
        if (it == desc.params.values().end()) return;
        const std::string* file = std::get_if<std::string>(&it->second);
        if (!file || file->empty()) return; // validation reports the required key
        if (m_stop) m_stop->check();
        fs::path path(*file);
        if (path.is_relative() && !m_folder.empty()) path = fs::path(m_folder) / path;
        if (const std::optional<Problem> p = problem(path.string()))
            m_found.push_back({p->kind, Diagnostic{at, p->message}});
    }
    void throw_if_any() const {
        if (m_found.empty()) return;
        std::vector<Diagnostic> list;
        for (const auto& [kind, d] : m_found) list.push_back(d);
        throw Error(m_found.front().first, std::move(list));
    }

  private:
    // The plugin's refusals of `path`, each file read once however many textures use it.
    std::optional<Problem> problem(const std::string& path) {
        auto known = m_seen.find(path);
        if (known != m_seen.end()) return known->second;
        std::optional<Problem> p;
        const std::string what = "image texture \"" + path + "\"";
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) {
            p = Problem{ErrorKind::missing_file, what + ": does not exist"};
        } else {
            oiio_module::ImageHeader header;
            const std::string reason = oiio_functions().read_header(path, header);
            if (!reason.empty())
                p = Problem{read_failure_kind(path), what + ": cannot be read (" + reason + ")"};
            else if (const std::string size =
                         texture_size_problem(header.width, header.height, header.depth);
                     !size.empty())
                p = Problem{ErrorKind::scene, what + ": " + size};
        }
        m_seen.emplace(path, p);
        return p;
    }

    std::string m_folder;
    const StopToken* m_stop;
    std::map<std::string, std::optional<Problem>> m_seen;
    std::vector<std::pair<ErrorKind, Diagnostic>> m_found;
};

} // namespace

void check_image_textures(const SceneDesc& scene, const StopToken* stop) {
    TextureChecker checker(scene, stop);
    // instantiate_plugins()'s order: materials, lights, the sky.
    for (const PluginDesc& m : scene.materials)
        if (!m.type.empty()) checker.params(m.params, m.loc);
    for (const PluginDesc& l : scene.lights) checker.params(l.params, l.loc);
    if (scene.sky) {
        TextureDesc sky{scene.sky->type, scene.sky->params, scene.sky->loc};
        checker.texture(sky, scene.sky->loc);
    }
    checker.throw_if_any();
}

} // namespace glint
