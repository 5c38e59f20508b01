#include "glint/io/gltf_import.h"
#include "glint/scene/loader.h"
#include "glint/scene/presets.h"
#include "glint/scene/scene_desc.h"

#include <filesystem>

namespace glint {

namespace {

// `glint render model.glb` reads as {glint: 1, image: {}, camera: {}, background: [0.18, 0.18,
// 0.18], integrator: {ambient: 0.15}, shapes: [{type: gltf, file: model.glb}]} (docs/gltf.md "On
// its own"): a mid-grey background (18 %, the photographic grey card) gives mirrors and metals
// something to reflect, and the ambient keeps faces that no default light reaches off black;
// `--set image.spp=4`, `--set background=...` and the like apply to it.
ir::NodePtr gltf_document(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(ErrorKind::missing_file,
                    "scene file \"" + path + "\": " +
                        (std::filesystem::exists(path, ec) ? "cannot be read" : "does not exist"));
    const SourceLoc loc{path, 0, 0};
    auto node = [&loc](ir::NodeKind kind, const std::string& scalar = {}) {
        auto n = std::make_shared<ir::Node>();
        n->kind = kind;
        n->loc = loc;
        n->scalar = scalar;
        return n;
    };
    auto shape = node(ir::NodeKind::map);
    shape->entries.push_back({"type", loc, node(ir::NodeKind::scalar, "gltf")});
    auto file = node(ir::NodeKind::scalar, std::filesystem::path(path).filename().string());
    file->quoted = true;
    shape->entries.push_back({"file", loc, file});
    auto shapes = node(ir::NodeKind::sequence);
    shapes->items.push_back(shape);
    auto doc = node(ir::NodeKind::map);
    doc->entries.push_back({"glint", loc, node(ir::NodeKind::scalar, "1")});
    doc->entries.push_back({"image", loc, node(ir::NodeKind::map)});
    // Empty: the camera is chosen after the import (validate_gltf.cpp), and `--set
    // camera.KEY=...` has a map to write into; every key written replaces the default's.
    doc->entries.push_back({"camera", loc, node(ir::NodeKind::map)});
    auto grey = [&](const char* value) {
        auto c = node(ir::NodeKind::sequence);
        for (int i = 0; i < 3; ++i) c->items.push_back(node(ir::NodeKind::scalar, value));
        return c;
    };
    doc->entries.push_back({"background", loc, grey("0.18")});
    auto integrator = node(ir::NodeKind::map);
    integrator->entries.push_back({"ambient", loc, grey("0.15")});
    doc->entries.push_back({"integrator", loc, integrator});
    doc->entries.push_back({"shapes", loc, shapes});
    return doc;
}

// The image files of `params` and of the textures inside them (colour maps too): texture type
// `image`, key `file`, relative to the scene's folder as the image plugin resolves it.
void add_texture_files(const ParamValues& params, const std::string& type,
                       const std::filesystem::path& folder, std::vector<std::string>& files) {
    namespace fs = std::filesystem;
    if (type == "image") {
        if (auto it = params.values().find("file"); it != params.values().end())
            if (auto file = std::get_if<std::string>(&it->second); file && !file->empty()) {
                fs::path path(*file);
                if (path.is_relative()) path = folder / path;
                std::error_code ec;
                files.push_back(fs::weakly_canonical(path, ec).string());
            }
    }
    for (const auto& [name, value] : params.values()) {
        if (auto desc = std::get_if<TextureDescPtr>(&value); desc && *desc)
            add_texture_files((*desc)->params, (*desc)->type, folder, files);
        if (auto map = std::get_if<ColorMap>(&value))
            for (const ColorMapEntry& e : *map)
                if (e.desc) add_texture_files(e.desc->params, e.desc->type, folder, files);
    }
}

} // namespace

SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides,
                     const PluginRegistry& registry, double frame, bool* animated, Logger* log,
                     const std::string& preset, const PovOptions& pov, const StopToken* stop) {
    const bool standalone = is_gltf_file(path);
    bool pov_animated = false;
    std::vector<std::string> files;
    ir::NodePtr document;
    if (standalone) {
        document = gltf_document(path);
        std::error_code ec;
        files.push_back(std::filesystem::weakly_canonical(path, ec).string());
    } else if (is_pov_file(path)) {
        PovOptions options = pov;
        options.frame = frame;
        options.stop = stop;
        document = load_pov_file(path, options, log, &pov_animated, &files);
    } else {
        document = load_scene_file(path, &files, stop);
    }
    for (const std::string& assignment : overrides) {
        if (document->kind != ir::NodeKind::map)
            throw Error(ErrorKind::scene, document->loc,
                        "scene: not a map (expected scene sections)");
        apply_override(*document, assignment);
    }
    apply_named_preset(*document, preset);
    const bool has_keys = evaluate_animation(document, frame);
    if (animated) *animated = has_keys || pov_animated;
    if (stop) stop->check();
    SceneDesc scene = validate_scene(*document, registry, ValidateOptions{log, standalone, stop});
    // Inputs no output may replace (input_guard.h): the scene and its includes, the glTF files
    // validation read (already in scene.input_files), and every image texture file.
    files.insert(files.end(), scene.input_files.begin(), scene.input_files.end());
    // The folder the image plugin resolves relative names against (render_scene.cpp).
    const std::filesystem::path folder = std::filesystem::path(scene.file).parent_path();
    for (const PluginDesc& m : scene.materials) add_texture_files(m.params, m.type, folder, files);
    for (const PluginDesc& l : scene.lights) add_texture_files(l.params, l.type, folder, files);
    if (scene.sky) add_texture_files(scene.sky->params, scene.sky->type, folder, files);
    scene.input_files = std::move(files);
    return scene;
}

} // namespace glint
