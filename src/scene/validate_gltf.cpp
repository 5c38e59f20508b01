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

std::string format_vec(const Vec3d& v) {
    return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}

bool is_false(const ir::Node& node) {
    return node.kind == ir::NodeKind::scalar && !node.quoted &&
           (node.scalar == "false" || node.scalar == "off" || node.scalar == "no");
}

// The overrides as text: placements of one file share an import only when these agree.
void dump(const ir::Node* n, std::string& out) {
    if (!n) return;
    out += static_cast<char>('0' + static_cast<int>(n->kind));
    out += n->quoted ? "\"" : "'";
    out += n->scalar + "{";
    for (const ir::MapEntry& e : n->entries) {
        out += e.key + ":";
        dump(e.value.get(), out);
        out += ",";
    }
    for (const ir::NodePtr& item : n->items) {
        dump(item.get(), out);
        out += ",";
    }
    out += "}";
}

} // namespace

std::string gltf_shape_file(const ir::Node& shape) {
    if (shape.kind != ir::NodeKind::map) return "";
    const ir::MapEntry* file = shape.find("file");
    if (!file || file->value->kind != ir::NodeKind::scalar || file->value->scalar.empty())
        return "";
    fs::path path(file->value->scalar);
    if (path.is_relative()) path = fs::path(shape.loc.file).parent_path() / path;
    std::error_code ec;
    return fs::weakly_canonical(path, ec).string();
}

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
    const std::string canonical = fs::weakly_canonical(path, ec).string();
    if (std::find(scene.input_files.begin(), scene.input_files.end(), canonical) ==
        scene.input_files.end())
        scene.input_files.push_back(canonical);
    bool scale_reported = false;
    const auto check_scale = [&](const ShapeDesc& s) {
        // Instances go to Embree with this matrix; other shapes are baked in double.
        if (const double factor =
                s.kind == ShapeKind::instance ? scale_out_of_range(s.transform) : 0.0;
            factor != 0.0 && !scale_reported) {
            r.error("file", "a node placing a mesh of the file, after the shape's transform: " +
                                scale_range_problem(factor));
            scale_reported = true;
        }
    };
    // Placed more than once: imported once, then every placement is instances (GltfShared).
    const bool share = ctx.placements && ctx.placements->count[canonical] > 1;
    std::string share_key;
    if (share) {
        share_key = canonical + "\n";
        dump(material_overrides, share_key);
    }
    const auto place_shared = [&](const GltfShared& shared) {
        if (shared.file_definition != GltfShared::k_none) {
            ShapeDesc instance;
            instance.kind = ShapeKind::instance;
            instance.loc = r.node().loc;
            instance.definition = shared.file_definition;
            instance.transform = placement;
            check_scale(instance);
            scene.shapes.push_back(std::move(instance));
        }
        for (ShapeDesc instance : shared.instances) {
            instance.transform = instance.transform * placement;
            check_scale(instance);
            scene.shapes.push_back(std::move(instance));
        }
    };
    const GltfShared* shared = nullptr;
    if (share)
        if (auto it = ctx.placements->shared.find(share_key); it != ctx.placements->shared.end())
            shared = &it->second;
    GltfAsset asset;
    if (!shared) {
        if (ctx.stop) {
            // The importer reads the file whole, decodes its accessors and validation keeps the
            // mesh in double: a 180 MB .glb of 10 M triangles peaked at 821 MB (4.6 times the
            // file, `glint check`, /usr/bin/time -f %M), so five times the file is asked of
            // --max-memory before the import starts.
            ctx.stop->check();
            const auto size = fs::file_size(path, ec);
            if (!ec) ctx.stop->reserve(5 * static_cast<long long>(size));
        }
        try {
            asset = import_gltf(path.string(), ctx.stop);
        } catch (const Error& e) {
            if (e.kind() != ErrorKind::scene) throw;
            for (const Diagnostic& diag : e.diagnostics()) d.error(diag.loc, diag.message);
            return;
        }
        if (ctx.stop) ctx.stop->check();
    }
    if (!shared) {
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
                                               " (expected one of: " + names_of(material_names) +
                                               ")");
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
        if (share) {
            GltfShared made;
            DefinitionDesc whole;
            whole.name = path.filename().string();
            whole.loc = r.node().loc;
            for (ShapeDesc& s : asset.shapes) {
                if (s.kind == ShapeKind::instance) {
                    s.definition += first_definition;
                    made.instances.push_back(std::move(s));
                } else {
                    s.material = material_index[s.material];
                    whole.shapes.push_back(std::move(s)); // the node's world matrix stays its own
                }
            }
            if (!whole.shapes.empty()) {
                made.file_definition = static_cast<std::uint32_t>(scene.definitions.size());
                scene.definitions.push_back(std::move(whole));
            }
            made.lights = std::move(asset.lights);
            made.cameras = std::move(asset.cameras);
            shared = &(ctx.placements->shared[share_key] = std::move(made));
        } else {
            for (ShapeDesc& s : asset.shapes) {
                s.transform =
                    s.transform * placement; // first the node's world matrix, then the shape's
                check_scale(s);
                if (s.kind == ShapeKind::instance)
                    s.definition += first_definition;
                else
                    s.material = material_index[s.material];
                scene.shapes.push_back(std::move(s));
            }
        }
    }
    if (shared) place_shared(*shared);
    const std::vector<GltfLight>& file_lights = shared ? shared->lights : asset.lights;
    const std::vector<GltfCamera>& file_cameras = shared ? shared->cameras : asset.cameras;

    // Lights: all of the file's unless `lights: false`; by name, replaced or dropped.
    bool keep_lights = true;
    std::map<std::string, const ir::Node*> light_map;
    if (light_overrides) {
        if (light_overrides->kind == ir::NodeKind::map) {
            std::vector<std::string> names;
            for (const GltfLight& l : file_lights) names.push_back(l.name);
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
        for (const GltfLight& l : file_lights) {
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
    for (GltfCamera c : file_cameras) {
        c.camera = place_camera(c.camera, placement);
        cameras.push_back(std::move(c));
    }
}

void resolve_gltf_camera(const std::string& name, const SourceLoc& loc,
                         const std::vector<GltfCamera>& cameras, SceneDesc& scene,
                         Diagnostics& diagnostics) {
    const GltfCamera* chosen = nullptr;
    for (const GltfCamera& c : cameras)
        if (c.name == name) {
            chosen = &c;
            break;
        }
    // No camera of that name: an index into the cameras in the order they were found
    // (`--camera 1`), so unnamed duplicates can still be told apart.
    if (!chosen && !name.empty() && name.size() < 10 &&
        std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
        if (const std::size_t i = std::stoul(name); i < cameras.size()) chosen = &cameras[i];
    if (chosen) {
        // The vertical field of view (or ymag) is kept and the image's own aspect used, so a
        // glTF aspectRatio different from the image's never stretches it (glTF 2.0 §3.10.2
        // leaves letterboxing or cropping to the client).
        scene.camera = chosen->camera;
        scene.camera.aspect.reset();
        return;
    }
    std::string names;
    for (const GltfCamera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
    const std::string indices =
        cameras.empty()
            ? ""
            : (cameras.size() == 1 ? ", or the index 0"
                                   : ", or an index 0 to " + std::to_string(cameras.size() - 1));
    diagnostics.error(loc, "camera key \"gltf\": no camera \"" + name +
                               "\" in the scene's glTF files (expected one of: " +
                               (names.empty() ? "<none>" : names) + indices + ")");
}

void apply_camera_keys(const CameraDesc& given, const std::set<std::string>& keys,
                       const SourceLoc& loc, CameraDesc& cam, Diagnostics& diagnostics) {
    const auto wrote = [&keys](const char* key) { return keys.count(key) != 0; };
    if (wrote("direction")) {
        cam = given; // POV-Ray's vectors span the whole view
        return;
    }
    if (wrote("type")) cam.type = given.type;
    if (wrote("fov")) cam.fov_degrees = given.fov_degrees;
    if (wrote("height")) cam.height = given.height;
    if (wrote("position")) cam.position = given.position;
    if (wrote("look_at")) cam.look_at = given.look_at;
    if (wrote("up")) cam.up = given.up;
    if (wrote("aspect")) cam.aspect = given.aspect;
    const Vec3d forward = cam.look_at - cam.position;
    if (forward.length() == 0.0 || cam.up.length() == 0.0 ||
        forward.normalized().cross(cam.up.normalized()).length() < 1e-9)
        diagnostics.error(loc, "camera: the keys written and the camera they change give no view "
                               "(position " +
                                   format_vec(cam.position) + ", look_at " +
                                   format_vec(cam.look_at) + ", up " + format_vec(cam.up) + ")");
}

namespace {

// The camera's orthonormal frame: u right, v up in the image, w towards the viewer (−forward).
void camera_frame(const CameraDesc& cam, Vec3d& u, Vec3d& v, Vec3d& w) {
    const Vec3d forward = cam.vectors ? cam.vectors->direction : cam.look_at - cam.position;
    const Vec3d up = cam.vectors ? cam.vectors->up : cam.up;
    w = -forward.normalized();
    u = forward.cross(up).normalized();
    v = w.cross(u);
}

PluginDesc directional_light(const std::string& name, const Vec3d& travel, float intensity,
                             const PluginRegistry& registry, const std::string& file) {
    PluginDesc light;
    light.type = "directional";
    light.name = name;
    light.loc.file = file;
    light.params.set("direction", travel.normalized());
    light.params.set("intensity", Color(intensity));
    if (const PluginInfo* info = registry.find(PluginKind::light, "directional"))
        for (const ParamSpec& spec : info->params)
            if (spec.name != "direction" && spec.name != "intensity")
                light.params.set(spec.name, spec.default_value);
    return light;
}

} // namespace

// `glint render model.glb`: the camera the scene chose (`--camera`), else the file's first
// camera, else one framing the scene; then every camera key written (`--set camera.KEY=...`)
// replaces that field. Key and fill lights if the file has no lights. Each default is logged.
void complete_standalone_gltf(const std::vector<GltfCamera>& cameras,
                              const PluginRegistry& registry, Logger* log, bool shape_image,
                              const StandaloneCamera& written, SceneDesc& scene,
                              Diagnostics& diagnostics) {
    const std::string file = std::filesystem::path(scene.file).filename().string();
    const CameraDesc given = scene.camera; // the written keys' values (others are defaults)
    const auto wrote = [&written](const char* key) { return written.keys.count(key) != 0; };
    if (written.from_gltf) {
        // `--camera NAME` (or camera.gltf): resolved already; its aspect is the image's.
        if (log) log->info(file + ": using its camera \"" + *written.from_gltf + "\"");
    } else if (!cameras.empty()) {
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
        const double fov = wrote("fov") ? given.fov_degrees : CameraDesc{}.fov_degrees;
        scene.camera = frame_bounds(
            scene, static_cast<double>(scene.image.width) / static_cast<double>(scene.image.height),
            fov);
        if (log)
            log->info(file + ": no camera; a default camera (fov " + format_number(fov) +
                      ") looks at the centre of the model's bounds from above front right "
                      "(azimuth 45, elevation 30), the bounding sphere in frame");
    }
    // `--set camera.KEY=...` always wins, field by field, over the camera chosen above.
    if (!written.keys.empty() && !written.from_gltf) {
        apply_camera_keys(given, written.keys, SourceLoc{scene.file, 0, 0}, scene.camera,
                          diagnostics);
        if (log) log->info(file + ": the camera keys written replace the default camera's");
    }
    if (scene.lights.empty()) {
        // A key light from above left of the camera and a weaker fill from its right, in the
        // camera's frame (u right, v up, w towards the viewer), so what the camera sees is lit
        // whatever the view; the document's ambient 0.15 (load_scene.cpp) keeps faces turned
        // from both off black. A white diffuse surface facing the camera gets
        // 0.75·(w·k) + 0.3·(w·f) + 0.15 ≈ 1.0. Intensity 1 is π lux in glTF units
        // (docs/gltf.md "Lights").
        Vec3d u, v, w;
        camera_frame(scene.camera, u, v, w);
        const Vec3d key = (w + 0.6 * v - 0.5 * u).normalized();  // towards the light
        const Vec3d fill = (w + 0.7 * u - 0.2 * v).normalized(); // towards the light
        scene.lights.push_back(directional_light("<key>", -key, 0.75f, registry, scene.file));
        scene.lights.push_back(directional_light("<fill>", -fill, 0.3f, registry, scene.file));
        if (log)
            log->info(file + ": no lights; a default key light (intensity 0.75) from above left "
                             "of the camera and a fill light (0.3) from its right");
    }
}

CameraDesc frame_bounds(const SceneDesc& scene, double aspect, double fov_degrees) {
    CameraDesc cam;
    cam.fov_degrees = fov_degrees;
    Imath::Box3d box;
    const auto extend = [&box](const ShapeDesc& s, const Mat4d& m) {
        if (s.kind != ShapeKind::mesh) return;
        const Mat4d world = s.transform * m;
        for (const Vec3d& v : s.vertices) {
            Vec3d p;
            world.multVecMatrix(v, p);
            box.extendBy(p);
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
    // The bounding sphere (centre of the box, radius its half diagonal) fits the narrower of the
    // two fields of view: vertical fov f, horizontal 2·atan(aspect·tan(f/2)); a sphere of radius
    // R seen from distance D subtends the half angle asin(R/D), so D = R / sin(half angle), plus
    // 5 % margin. The view: an elevated three-quarter view from the front (+Z, glTF's front,
    // §3.4) right (+X), azimuth 45°, elevation 30°, +Y up.
    const double half_v = radians(cam.fov_degrees) / 2.0;
    const double half_h = std::atan(aspect * std::tan(half_v));
    const double distance = 1.05 * radius / std::sin(std::min(half_v, half_h));
    const double azimuth = radians(45.0), elevation = radians(30.0);
    const Vec3d towards_camera(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                               std::cos(elevation) * std::cos(azimuth));
    cam.position = center + distance * towards_camera;
    cam.look_at = center;
    return cam;
}

} // namespace glint
