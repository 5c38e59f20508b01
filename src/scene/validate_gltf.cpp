#include "validate_gltf.h"

#include "glint/geometry/transform.h"

#include "object_reader.h"
#include "validate_plugin.h"

#include <Imath/ImathBox.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint {

namespace {

namespace fs = std::filesystem;

std::string names_of(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return list.empty() ? "<none in the file>" : list;
}

bool is_false(const ir::Node& node) {
    return node.kind == ir::NodeKind::scalar && !node.quoted &&
           (node.scalar == "false" || node.scalar == "off" || node.scalar == "no");
}

} // namespace

std::string scale_range_problem(double factor) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", factor);
    return std::string("scale factor ") + text +
           " is out of range (expected the scale factors of the transform within [1e-09, "
           "1e+09]: Embree inverts instance transforms in float)";
}

void read_gltf_shape(ObjectReader& r, const Mat4d& placement, const GltfContext& ctx,
                     SceneDesc& scene, std::vector<GltfCamera>& cameras) {
    Diagnostics& d = r.diagnostics();
    const auto file = r.required_string("file");
    const ir::Node* material_overrides = r.get("materials");
    const ir::Node* light_overrides = r.get("lights");
    if (!file) return;
    // Relative to the file that names it, as include paths are (docs/scene-format.md "gltf").
    fs::path path(*file);
    if (path.is_relative()) path = fs::path(r.node().loc.file).parent_path() / path;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(ErrorKind::missing_file, r.loc("file"),
                    r.subject("file") + ": glTF file \"" + path.string() + "\" does not exist");
    scene.input_files.push_back(fs::weakly_canonical(path, ec).string());
    GltfAsset asset;
    if (ctx.stop) {
        // The importer reads the file whole, decodes its accessors and validation keeps the
        // mesh in double: a 180 MB .glb of 10 M triangles peaked at 821 MB (4.6 times the file,
        // `glint check`, /usr/bin/time -f %M), so five times the file is asked of --max-memory
        // before the import starts.
        ctx.stop->check();
        const auto size = fs::file_size(path, ec);
        if (!ec) ctx.stop->reserve(5 * static_cast<long long>(size));
    }
    try {
        asset = import_gltf(path.string());
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::scene) throw;
        for (const Diagnostic& diag : e.diagnostics()) d.error(diag.loc, diag.message);
        return;
    }
    if (ctx.stop) ctx.stop->check();
    // Its buffers and images are inputs too (the .gltf itself is already listed).
    for (const std::string& f : asset.files)
        if (std::find(scene.input_files.begin(), scene.input_files.end(), f) ==
            scene.input_files.end())
            scene.input_files.push_back(f);
    if (ctx.log)
        for (const std::string& w : asset.warnings)
            if (!ctx.logged || ctx.logged->insert(w).second) ctx.log->warn(w);

    // Materials: the file's, each replaced by an override of the same name if there is one.
    std::vector<std::string> material_names;
    for (const GltfMaterial& m : asset.materials) material_names.push_back(m.name);
    std::map<std::string, const ir::Node*> overrides;
    if (material_overrides) {
        if (material_overrides->kind != ir::NodeKind::map) {
            r.error("materials", "not a map (expected glTF material name: scene material name "
                                 "or {type: ...})");
        } else {
            for (const ir::MapEntry& e : material_overrides->entries) {
                if (std::find(material_names.begin(), material_names.end(), e.key) ==
                    material_names.end())
                    d.error(e.key_loc, r.subject("materials") + ": no material \"" + e.key +
                                           "\" in " + path.filename().string() +
                                           " (expected one of: " + names_of(material_names) + ")");
                else
                    overrides[e.key] = e.value.get();
            }
        }
    }
    std::vector<std::uint32_t> material_index(asset.materials.size() + 1, 0);
    for (std::size_t i = 0; i < asset.materials.size(); ++i) {
        const GltfMaterial& m = asset.materials[i];
        const std::string context = "glTF material \"" + m.name + "\"";
        auto it = overrides.find(m.name);
        if (it != overrides.end() && it->second->kind == ir::NodeKind::scalar) {
            const std::string& name = it->second->scalar;
            auto found = ctx.scene_materials.find(name);
            if (found == ctx.scene_materials.end()) {
                d.error(it->second->loc, r.subject("materials") + " \"" + m.name +
                                             "\": unknown material \"" + name + "\"");
                continue;
            }
            material_index[i + 1] = found->second;
            continue;
        }
        ObjectReader mr(it != overrides.end() ? *it->second : *m.params, context, d);
        if (!mr.is_map()) continue;
        auto desc = validate_plugin(mr, PluginKind::material, ctx.registry);
        if (!desc) continue;
        desc->name = m.name;
        material_index[i + 1] = static_cast<std::uint32_t>(scene.materials.size());
        scene.materials.push_back(std::move(*desc));
    }

    const auto first_definition = static_cast<std::uint32_t>(scene.definitions.size());
    for (DefinitionDesc& def : asset.definitions) {
        def.name = path.filename().string() + def.name;
        for (ShapeDesc& s : def.shapes) s.material = material_index[s.material];
        scene.definitions.push_back(std::move(def));
    }
    bool scale_reported = false;
    for (ShapeDesc& s : asset.shapes) {
        s.transform = s.transform * placement; // first the node's world matrix, then the shape's
        // Instances go to Embree with this matrix; other shapes are baked in double.
        if (const double factor =
                s.kind == ShapeKind::instance ? scale_out_of_range(s.transform) : 0.0;
            factor != 0.0 && !scale_reported) {
            r.error("file", "a node placing a mesh of the file, after the shape's transform: " +
                                scale_range_problem(factor));
            scale_reported = true;
        }
        if (s.kind == ShapeKind::instance)
            s.definition += first_definition;
        else
            s.material = material_index[s.material];
        scene.shapes.push_back(std::move(s));
    }

    // Lights: all of the file's unless `lights: false`; by name, replaced or dropped.
    bool keep_lights = true;
    std::map<std::string, const ir::Node*> light_map;
    if (light_overrides) {
        if (light_overrides->kind == ir::NodeKind::map) {
            std::vector<std::string> names;
            for (const GltfLight& l : asset.lights) names.push_back(l.name);
            for (const ir::MapEntry& e : light_overrides->entries) {
                if (std::find(names.begin(), names.end(), e.key) == names.end())
                    d.error(e.key_loc, r.subject("lights") + ": no light \"" + e.key + "\" in " +
                                           path.filename().string() +
                                           " (expected one of: " + names_of(names) + ")");
                else
                    light_map[e.key] = e.value.get();
            }
        } else {
            keep_lights = r.boolean("lights", true);
        }
    }
    if (keep_lights) {
        for (const GltfLight& l : asset.lights) {
            auto it = light_map.find(l.name);
            if (it != light_map.end() && is_false(*it->second)) continue;
            const ir::NodePtr own = gltf_light_node(l, placement, path.string());
            ObjectReader lr(it != light_map.end() ? *it->second : *own,
                            "glTF light \"" + l.name + "\"", d);
            if (!lr.is_map()) continue;
            if (auto desc = validate_plugin(lr, PluginKind::light, ctx.registry)) {
                desc->name = l.name;
                scene.lights.push_back(std::move(*desc));
            }
        }
    }
    for (GltfCamera& c : asset.cameras) {
        c.camera = place_camera(c.camera, placement);
        cameras.push_back(std::move(c));
    }
}

void resolve_gltf_camera(const std::string& name, const SourceLoc& loc,
                         const std::vector<GltfCamera>& cameras, SceneDesc& scene,
                         Diagnostics& diagnostics) {
    for (const GltfCamera& c : cameras) {
        if (c.name != name) continue;
        // The vertical field of view (or ymag) is kept and the image's own aspect used, so a
        // glTF aspectRatio different from the image's never stretches it (glTF 2.0 §3.10.2
        // leaves letterboxing or cropping to the client).
        scene.camera = c.camera;
        scene.camera.aspect.reset();
        return;
    }
    std::string names;
    for (const GltfCamera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
    diagnostics.error(loc, "camera key \"gltf\": no camera \"" + name +
                               "\" in the scene's glTF files (expected one of: " +
                               (names.empty() ? "<none>" : names) + ")");
}

// `glint render model.glb`: the file's first camera, else one framing the scene; a head light if
// the file has no lights. Each default is logged.
void complete_standalone_gltf(const std::vector<GltfCamera>& cameras,
                              const PluginRegistry& registry, Logger* log, bool shape_image,
                              SceneDesc& scene) {
    const std::string file = std::filesystem::path(scene.file).filename().string();
    if (!cameras.empty()) {
        // On its own, the camera's aspect ratio shapes the image (height = width / aspect).
        scene.camera = cameras.front().camera;
        if (scene.camera.aspect && shape_image)
            scene.image.height = std::max(
                1, static_cast<int>(std::lround(scene.image.width / *scene.camera.aspect)));
        scene.camera.aspect.reset();
        if (log)
            log->info(file + ": using its camera \"" + cameras.front().name + "\" (" +
                      std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                      ")");
    } else {
        scene.camera = frame_bounds(scene, static_cast<double>(scene.image.width) /
                                               static_cast<double>(scene.image.height));
        if (log)
            log->info(file + ": no camera; a default camera (fov " +
                      format_number(scene.camera.fov_degrees) +
                      ") looks down -Z at the centre of the scene's bounds");
    }
    if (scene.lights.empty()) {
        // Intensity 1 is π lux in glTF units (docs/gltf.md "Lights"): a white diffuse surface
        // facing it renders as its base colour.
        PluginDesc light;
        light.type = "directional";
        light.name = "<default>";
        light.loc.file = scene.file;
        Vec3d direction = scene.camera.look_at - scene.camera.position;
        light.params.set("direction", direction.normalized());
        light.params.set("intensity", Color(1.0f));
        const PluginInfo* info = registry.find(PluginKind::light, "directional");
        if (info)
            for (const ParamSpec& spec : info->params)
                if (spec.name != "direction" && spec.name != "intensity")
                    light.params.set(spec.name, spec.default_value);
        scene.lights.push_back(std::move(light));
        if (log)
            log->info(file + ": no lights; a default directional light (intensity 1) shines "
                             "along the camera's view direction");
    }
}

CameraDesc frame_bounds(const SceneDesc& scene, double aspect) {
    CameraDesc cam;
    Imath::Box3d box;
    const auto extend = [&box](const ShapeDesc& s, const Mat4d& m) {
        if (s.kind != ShapeKind::mesh) return;
        for (const Vec3d& v : s.vertices) {
            Vec3d w;
            (s.transform * m).multVecMatrix(v, w);
            box.extendBy(w);
        }
    };
    for (const ShapeDesc& s : scene.shapes) {
        if (s.kind == ShapeKind::instance)
            for (const ShapeDesc& d : scene.definitions[s.definition].shapes)
                extend(d, s.transform);
        else
            extend(s, Mat4d());
    }
    if (box.isEmpty()) return cam;
    const Vec3d center = box.center();
    const double radius = std::max(0.5 * box.size().length(), 1e-6);
    // The bounding sphere fits the narrower of the two fields of view: vertical fov f, horizontal
    // 2·atan(aspect·tan(f/2)); distance = radius / sin(half angle), plus 5 % margin.
    const double half_v = radians(cam.fov_degrees) / 2.0;
    const double half_h = std::atan(aspect * std::tan(half_v));
    const double distance = 1.05 * radius / std::sin(std::min(half_v, half_h));
    cam.position = center + Vec3d(0.0, 0.0, distance);
    cam.look_at = center;
    return cam;
}

} // namespace glint
