// Stage 2, validate: IR -> SceneDesc. Reads every section with ObjectReader so that unknown keys,
// wrong types and out-of-range values are all reported, each with file:line:col.
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/polygon.h"
#include "glint/geometry/transform.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"
#include "io/gltf/gltf_ir.h"
#include "mesh_attributes.h"
#include "mesh_subdivision.h"
#include "number_tuples.h"
#include "object_reader.h"
#include "transform_reader.h"
#include "validate_gltf.h"
#include "validate_plugin.h"
#include "validate_quality.h"
#include "validate_solid.h"
#include "validate_spheres.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

namespace glint {

namespace {

// Defined with read_transform, below.
void check_instance_reach(const SceneDesc& scene, Diagnostics& diagnostics);

// True if the shape, or for a csg one of its solids, takes the default material.
bool takes_default_material(const ShapeDesc& s) {
    if (s.kind == ShapeKind::csg)
        return std::any_of(s.children.begin(), s.children.end(), takes_default_material);
    return s.kind != ShapeKind::instance && s.material == 0;
}

// True if a shape (not an instance, which carries no material) takes the default material.
bool uses_default_material(const SceneDesc& scene) {
    auto any = [](const std::vector<ShapeDesc>& shapes) {
        return std::any_of(shapes.begin(), shapes.end(), takes_default_material);
    };
    return any(scene.shapes) || std::any_of(scene.definitions.begin(), scene.definitions.end(),
                                            [&](const DefinitionDesc& d) { return any(d.shapes); });
}

// The material of shapes that name none: `hall` (its matte preset) in grey 0.8, validated as if
// it were written in the scene. Made only when a shape needs it, so a scene that names all its
// materials loads no plugin for it.
std::optional<PluginDesc> default_material(const PluginRegistry& registry,
                                           Diagnostics& diagnostics) {
    const ir::NodePtr node = gltf::ir_map("");
    gltf::ir_set(*node, "type", gltf::ir_string("hall", ""));
    gltf::ir_set(*node, "color", gltf::ir_color(Color(0.8f), ""));
    ObjectReader reader(*node, "default material", diagnostics);
    return validate_plugin(reader, PluginKind::material, registry);
}
constexpr int k_scene_format_version = 1;
// Embree drops primitives whose bounds exceed +-1.844e18 (numerics.md §0 item 6); we keep every
// coordinate and size well inside that, so padded bounds stay representable.
constexpr double k_max_coordinate = 1e15;
constexpr long long k_max_pixels = 1LL << 28; // 16384 x 16384

class SceneValidator {
  public:
    SceneValidator(const PluginRegistry& registry, Diagnostics& diagnostics,
                   const ValidateOptions& options)
        : m_registry(registry), m_diagnostics(diagnostics), m_options(options) {}

    SceneDesc run(const ir::Node& document);

  private:
    void read_image(const ir::Node& node, SceneDesc& scene);
    void read_camera(const ir::Node& node, SceneDesc& scene);
    void read_camera_vectors(ObjectReader& r, CameraDesc& cam);
    void read_materials(const ir::Node& node, SceneDesc& scene);
    void read_definitions(const ir::Node& node, SceneDesc& scene);
    void read_lights(const ir::Node& node, SceneDesc& scene);
    std::optional<Fog> read_fog(const ir::Node& node);
    std::optional<ShapeDesc> read_shape(const ir::Node& node, const std::string& context,
                                        bool inside_definition);
    void read_csg(ObjectReader& r, ShapeDesc& shape);
    void read_mesh_inside_vector(ObjectReader& r, ShapeDesc& shape);
    void check_mesh_solid(const ShapeDesc& mesh, const std::string& ctx);
    std::vector<ShapeDesc> read_solids(ObjectReader& r, const std::string& key);
    Mat4d read_transform(const ir::Node& node, const std::string& context);
    std::vector<Vec3d> read_points(ObjectReader& reader, const std::string& key);
    void check_coordinate(ObjectReader& reader, const std::string& key, const Vec3d& v);
    void read_gltf(const ir::Node& node, const std::string& context, SceneDesc& scene);

    const PluginRegistry& m_registry;
    Diagnostics& m_diagnostics;
    const ValidateOptions& m_options;
    std::vector<GltfCamera> m_gltf_cameras;
    std::optional<std::pair<std::string, SourceLoc>> m_camera_from_gltf; // camera: {gltf: NAME}
    std::set<std::string> m_camera_keys; // the keys written under `camera` (standalone overlay)
    CameraDesc m_gltf_camera_keys;       // camera: {gltf: NAME, ...}: the other keys' values
    bool m_resolution_given = false;     // image.resolution written (or set with --set)
    std::map<std::string, std::uint32_t> m_material_index;
    std::set<std::string> m_gltf_warnings;    // logged once for a file placed several times
    GltfPlacements m_gltf_placements;         // a file placed several times is imported once
    std::vector<std::string> m_sidecar_files; // sphere side-cars read (scene.input_files)
    std::map<std::string, std::uint32_t> m_definition_index;
    int m_csg_depth = 0; // csg shapes being read, one inside the other
};

SceneDesc SceneValidator::run(const ir::Node& document) {
    SceneDesc scene;
    scene.file = document.loc.file;
    ObjectReader top(document, "scene", m_diagnostics);
    if (!top.is_map()) return scene;

    top.get("include"); // consumed by the loader; named here so it is listed as a known key
    if (const ir::Node* n = top.get("animation")) {
        ObjectReader r(*n, "animation", m_diagnostics);
        if (r.is_map()) {
            scene.fps = r.positive_number("fps", scene.fps, 1e6);
            r.finish();
        }
    }
    const ir::Node* version = top.get("glint");
    if (!version) {
        m_diagnostics.error(document.loc, "scene key \"glint\": missing (expected the format "
                                          "version, glint: 1, at the top of the file)");
    } else if (auto v = read_number(*version, "scene key \"glint\"", m_diagnostics)) {
        // Version upgrades would run here on the IR; version 1 is the only one so far.
        if (*v != k_scene_format_version)
            m_diagnostics.error(version->loc, "scene key \"glint\": unsupported format version "
                                              "(expected 1, got " +
                                                  version->scalar + ")");
    }

    // Index 0 is the material of shapes that name none; it is made at the end, if one does.
    PluginDesc unused_default;
    unused_default.name = "<default>";
    scene.materials.push_back(unused_default);

    if (const ir::Node* n = top.get("image")) read_image(*n, scene);
    if (const ir::Node* n = top.get("quality")) scene.quality = read_quality(*n, m_diagnostics);
    if (const ir::Node* n = top.get("camera")) read_camera(*n, scene);
    if (const ir::Node* n = top.get("colors")) {
        ObjectReader r(*n, "colors", m_diagnostics);
        if (r.is_map()) {
            scene.colorspace = r.string("colorspace", "");
            if (const ir::MapEntry* c = n->find("colorspace")) scene.colorspace_loc = c->value->loc;
            r.finish();
        }
    }
    scene.background = top.color("background", Color(0.0f), 0.0, 1e18);
    if (const ir::Node* n = top.get("sky")) {
        ObjectReader reader(*n, "sky", m_diagnostics);
        if (reader.is_map()) scene.sky = validate_plugin(reader, PluginKind::texture, m_registry);
    }
    if (const ir::Node* n = top.get("fog")) scene.fog = read_fog(*n);
    if (const ir::Node* n = top.get("materials")) read_materials(*n, scene);

    {
        static const ir::Node empty_map = [] {
            ir::Node n;
            n.kind = ir::NodeKind::map;
            return n;
        }();
        const ir::Node* n = top.get("integrator");
        ObjectReader reader(n ? *n : empty_map, "integrator", m_diagnostics);
        if (reader.is_map()) {
            if (auto desc = validate_plugin(reader, PluginKind::integrator, m_registry,
                                            k_default_integrator))
                scene.integrator = std::move(*desc);
        }
    }

    if (const ir::Node* n = top.get("definitions")) read_definitions(*n, scene);
    if (const ir::Node* n = top.get("lights")) read_lights(*n, scene);
    if (const ir::Node* n = top.get("shapes")) {
        if (n->kind != ir::NodeKind::sequence) {
            m_diagnostics.error(n->loc, "scene key \"shapes\": not a list (expected a list of "
                                        "shapes, got " +
                                            n->describe() + ")");
        } else {
            // Count each glTF file's placements first: one placed more than once is imported
            // once and placed by instances (read_gltf_shape).
            for (const ir::NodePtr& item : n->items) {
                const ir::MapEntry* type =
                    item->kind == ir::NodeKind::map ? item->find("type") : nullptr;
                if (type && type->value->kind == ir::NodeKind::scalar &&
                    type->value->scalar == "gltf")
                    if (const std::string file = gltf_shape_file(*item); !file.empty())
                        ++m_gltf_placements.count[file];
            }
            for (std::size_t i = 0; i < n->items.size(); ++i) {
                const ir::Node& item = *n->items[i];
                const std::string context = "shapes[" + std::to_string(i) + "]";
                const ir::MapEntry* type =
                    item.kind == ir::NodeKind::map ? item.find("type") : nullptr;
                if (type && type->value->kind == ir::NodeKind::scalar &&
                    type->value->scalar == "gltf") {
                    read_gltf(item, context, scene);
                    continue;
                }
                auto shape = read_shape(item, context, false);
                if (shape) scene.shapes.push_back(std::move(*shape));
            }
        }
    }
    if (m_camera_from_gltf) {
        resolve_gltf_camera(m_camera_from_gltf->first, m_camera_from_gltf->second, m_gltf_cameras,
                            scene, m_diagnostics);
        if (!m_camera_keys.empty())
            apply_camera_keys(m_gltf_camera_keys, m_camera_keys, m_camera_from_gltf->second,
                              scene.camera, m_diagnostics);
    }
    if (m_options.standalone_gltf) {
        StandaloneCamera written{m_camera_keys, std::nullopt};
        if (m_camera_from_gltf) written.from_gltf = m_camera_from_gltf->first;
        complete_standalone_gltf(m_gltf_cameras, m_registry, m_options.log, !m_resolution_given,
                                 written, scene, m_diagnostics);
    }
    // Adaptive subdivision levels depend on the camera, so they come after it is final.
    resolve_subdivision_levels(scene, m_diagnostics);
    check_instance_reach(scene, m_diagnostics); // the camera is final here
    if (uses_default_material(scene)) {
        if (auto desc = default_material(m_registry, m_diagnostics)) {
            desc->name = "<default>";
            scene.materials[0] = std::move(*desc);
        }
    }
    top.finish();
    apply_fresnel_choice(scene);
    scene.input_files.insert(scene.input_files.end(), m_sidecar_files.begin(),
                             m_sidecar_files.end());
    return scene;
}

void SceneValidator::read_gltf(const ir::Node& node, const std::string& context, SceneDesc& scene) {
    ObjectReader r(node, context, m_diagnostics);
    r.get("type");
    Mat4d placement;
    if (const ir::Node* t = r.get("transform")) placement = read_transform(*t, context);
    read_gltf_shape(r, placement,
                    GltfContext{m_registry, m_material_index, m_options.log, &m_gltf_warnings,
                                &m_gltf_placements, m_options.stop},
                    scene, m_gltf_cameras);
    r.finish();
}

void SceneValidator::read_image(const ir::Node& node, SceneDesc& scene) {
    ObjectReader r(node, "image", m_diagnostics);
    if (!r.is_map()) return;
    if (const ir::Node* res = r.get("resolution")) {
        m_resolution_given = true;
        if (res->kind != ir::NodeKind::sequence || res->items.size() != 2) {
            r.error("resolution",
                    "not a resolution (expected [width, height], got " + res->describe() + ")");
        } else {
            int wh[2] = {scene.image.width, scene.image.height};
            for (int i = 0; i < 2; ++i) {
                const std::string subject = r.subject("resolution") + "[" + std::to_string(i) + "]";
                auto v = read_number(*res->items[i], subject, m_diagnostics);
                if (!v) continue;
                if (std::floor(*v) != *v || *v < 1 || *v > 65536) {
                    m_diagnostics.error(res->items[i]->loc,
                                        subject +
                                            ": out of range (expected an integer in "
                                            "[1, 65536], got " +
                                            res->items[i]->scalar + ")");
                    continue;
                }
                wh[i] = static_cast<int>(*v);
            }
            if (static_cast<long long>(wh[0]) * wh[1] > k_max_pixels) {
                r.error("resolution", "too large (expected at most " +
                                          std::to_string(k_max_pixels) + " pixels, got " +
                                          std::to_string(static_cast<long long>(wh[0]) * wh[1]) +
                                          ")");
            } else {
                scene.image.width = wh[0];
                scene.image.height = wh[1];
            }
        }
    }
    scene.image.samples_per_pixel = r.integer("spp", 1, 1, 65536);
    if (const ir::Node* aovs = r.get("aovs")) {
        // aovs: [depth, normal, ...] (docs/aovs.md); "all" and "hall" stand for lists.
        if (aovs->kind != ir::NodeKind::sequence) {
            r.error("aovs", "not a list of AOV names (expected e.g. [depth, normal], got " +
                                aovs->describe() + ")");
        } else {
            for (std::size_t i = 0; i < aovs->items.size(); ++i) {
                const ir::Node& item = *aovs->items[i];
                const std::vector<Aov> named =
                    item.kind == ir::NodeKind::scalar ? aov_list(item.scalar) : std::vector<Aov>{};
                if (named.empty()) {
                    m_diagnostics.error(item.loc,
                                        r.subject("aovs") + "[" + std::to_string(i) +
                                            "]: not an AOV (expected one of: " + aov_names() +
                                            "; got " + item.describe() + ")");
                    continue;
                }
                for (Aov a : named)
                    if (std::find(scene.image.aovs.begin(), scene.image.aovs.end(), a) ==
                        scene.image.aovs.end())
                        scene.image.aovs.push_back(a);
            }
        }
    }
    if (const ir::Node* ws = r.get("working_space")) {
        using WS = ImageDesc::WorkingSpace;
        if (ws->kind == ir::NodeKind::scalar && !ws->quoted &&
            (ws->scalar == "linear" || ws->scalar == "srgb")) {
            scene.image.working_space = ws->scalar == "srgb" ? WS::srgb : WS::linear;
        } else if (ws->kind == ir::NodeKind::map && ws->entries.size() == 1 &&
                   ws->entries[0].key == "gamma") {
            auto g = read_number(*ws->entries[0].value, r.subject("working_space") + ".gamma",
                                 m_diagnostics);
            if (g && !(*g > 0.0 && *g <= 10.0))
                m_diagnostics.error(ws->entries[0].value->loc, r.subject("working_space") +
                                                                   ".gamma: out of range (expected "
                                                                   "a number in (0, 10], got " +
                                                                   format_number(*g) + ")");
            else if (g) {
                scene.image.working_space = WS::gamma;
                scene.image.working_gamma = *g;
            }
        } else {
            r.error("working_space", "not a working space (expected linear, srgb or {gamma: G}, "
                                     "got " +
                                         ws->describe() + ")");
        }
    }
    r.finish();
}

void SceneValidator::read_camera(const ir::Node& node, SceneDesc& scene) {
    ObjectReader r(node, "camera", m_diagnostics);
    if (!r.is_map()) return;
    for (const ir::MapEntry& e : node.entries) m_camera_keys.insert(e.key);
    if (r.has("gltf")) {
        // camera: {gltf: NAME, KEY: value...}, resolved once the shapes (and their glTF files)
        // are read; the other keys written replace those of the glTF camera (`--camera NAME
        // --set camera.fov=30`).
        if (auto name = r.required_string("gltf")) m_camera_from_gltf.emplace(*name, r.loc("gltf"));
        m_camera_keys.erase("gltf");
        CameraDesc& over = m_gltf_camera_keys;
        if (r.has("type")) {
            const std::string type = r.string("type", "perspective");
            if (type == "perspective" || type == "orthographic")
                over.type =
                    type == "orthographic" ? CameraType::orthographic : CameraType::perspective;
            else
                r.error("type", "unknown camera type \"" + type +
                                    "\" (expected one of: orthographic, perspective)");
        }
        const double fov = r.number("fov", over.fov_degrees, -1e300, 1e300);
        if (!(fov > 0.0 && fov < 180.0))
            r.error("fov",
                    "out of range (expected degrees in (0, 180), got " + format_number(fov) + ")");
        else
            over.fov_degrees = fov;
        over.height = r.positive_number("height", over.height, k_max_coordinate);
        over.position = r.vec3("position", over.position);
        over.look_at = r.vec3("look_at", over.look_at);
        over.up = r.vec3("up", over.up);
        check_coordinate(r, "position", over.position);
        check_coordinate(r, "look_at", over.look_at);
        r.finish();
        return;
    }
    CameraDesc& cam = scene.camera;
    if (r.has("direction")) {
        read_camera_vectors(r, cam);
        r.finish();
        return;
    }
    if (r.has("right"))
        r.error("right", "only used with direction (POV-Ray's camera vectors; docs/scene-format.md "
                         "\"Camera vectors\")");
    const std::string type = r.string("type", "perspective");
    // Each type has one size key; the other one is named as wrong rather than as unknown.
    const char* own = type == "orthographic" ? "height" : "fov";
    const char* other = type == "orthographic" ? "fov" : "height";
    if (r.has(other) && (type == "perspective" || type == "orthographic"))
        r.error(other, std::string("not used by ") + (type == "orthographic" ? "an " : "a ") +
                           type + " camera (expected \"" + own + "\")");
    if (type == "cylinder") {
        r.error("type", "a cylinder camera needs direction, right and up (POV-Ray's camera "
                        "vectors; docs/scene-format.md \"Cylindrical camera\")");
    } else if (type == "fisheye" || type == "ultra_wide_angle" || type == "panoramic" ||
               type == "spherical") {
        r.error("type", "a " + type +
                            " camera needs direction, right and up (POV-Ray's camera vectors; "
                            "docs/scene-format.md \"Angular cameras\")");
    } else if (type == "perspective") {
        cam.type = CameraType::perspective;
        // Open interval: 0 and 180 degrees have no finite image plane.
        const double fov = r.number("fov", cam.fov_degrees, -1e300, 1e300);
        if (!(fov > 0.0 && fov < 180.0))
            r.error("fov",
                    "out of range (expected degrees in (0, 180), got " + format_number(fov) + ")");
        else
            cam.fov_degrees = fov;
    } else if (type == "orthographic") {
        cam.type = CameraType::orthographic;
        cam.height = r.positive_number("height", cam.height, k_max_coordinate);
    } else {
        r.error("type", "unknown camera type \"" + type +
                            "\" (expected one of: orthographic, perspective)");
    }
    cam.position = r.vec3("position", cam.position);
    cam.look_at = r.vec3("look_at", cam.look_at);
    cam.up = r.vec3("up", cam.up);
    check_coordinate(r, "position", cam.position);
    check_coordinate(r, "look_at", cam.look_at);
    if (r.has("aspect")) cam.aspect = r.positive_number("aspect", 1.0, 1e6);
    const Vec3d forward = cam.look_at - cam.position;
    if (forward.length() == 0.0) {
        r.error("look_at", "equals the camera position (expected a point to look at)");
    } else if (cam.up.length() == 0.0 ||
               forward.normalized().cross(cam.up.normalized()).length() < 1e-9) {
        r.error("up", "parallel to the viewing direction or zero (expected a vector that is not "
                      "parallel to look_at - position)");
    }
    r.finish();
}

// POV-Ray's camera model: the view spanned by direction, right and up as written
// (docs/scene-format.md "Camera vectors"; povray-3.7.md §1).
void SceneValidator::read_camera_vectors(ObjectReader& r, CameraDesc& cam) {
    const std::string type = r.string("type", "perspective");
    // The types of POV-Ray's camera vectors; cylinder and the angular ones are POV-Ray's
    // projections (glint/render/camera_cylinder.h, camera_angular.h).
    static const std::pair<const char*, CameraType> k_types[] = {
        {"cylinder", CameraType::cylinder},
        {"fisheye", CameraType::fisheye},
        {"orthographic", CameraType::orthographic},
        {"panoramic", CameraType::panoramic},
        {"perspective", CameraType::perspective},
        {"spherical", CameraType::spherical},
        {"ultra_wide_angle", CameraType::ultra_wide_angle}};
    bool known = false;
    for (const auto& [name, value] : k_types)
        if (type == name) {
            cam.type = value;
            known = true;
        }
    if (!known)
        r.error("type", "unknown camera type \"" + type +
                            "\" (expected one of: cylinder, fisheye, orthographic, panoramic, "
                            "perspective, spherical, ultra_wide_angle)");
    // angle: the span around the cylinder's axis, the fisheye's angle across its circle, the
    // ultra_wide_angle's across the image and the spherical camera's horizontal angle, each
    // at most a whole turn (the manual: "Both values can reach 360" for spherical).
    const bool has_angle = type == "cylinder" || type == "fisheye" || type == "ultra_wide_angle" ||
                           type == "spherical";
    auto angle_key = [&](const char* key, double fallback, double& out) {
        const double angle = r.number(key, fallback, -1e300, 1e300);
        if (!(angle > 0.0 && angle <= 360.0))
            r.error(key, "out of range (expected degrees in (0, 360], got " + format_number(angle) +
                             ")");
        else
            out = angle;
    };
    if (type == "cylinder") cam.cylinder = r.integer("cylinder", cam.cylinder, 1, 4);
    if (has_angle) angle_key("angle", type == "spherical" ? 360.0 : 90.0, cam.angle_degrees);
    if (type == "spherical")
        angle_key("vertical_angle", cam.angle_degrees / 2.0, cam.vertical_angle_degrees);
    if (type != "cylinder" && r.has("cylinder"))
        r.error("cylinder", "only used by a cylinder camera (remove \"cylinder\" or write "
                            "type: cylinder)");
    if (!has_angle && r.has("angle"))
        r.error("angle", "only used by a cylinder, fisheye, spherical or ultra_wide_angle "
                         "camera (remove \"angle\")");
    if (type != "spherical" && r.has("vertical_angle"))
        r.error("vertical_angle", "only used by a spherical camera (remove \"vertical_angle\" "
                                  "or write type: spherical)");
    for (const char* key : {"look_at", "fov", "height", "aspect"})
        if (r.has(key))
            r.error(key, std::string("not used with direction/right/up (the vectors span the "
                                     "view; remove \"") +
                             key + "\")");
    cam.position = r.vec3("position", cam.position);
    check_coordinate(r, "position", cam.position);
    CameraDesc::Vectors v;
    v.direction = r.vec3("direction", Vec3d(0.0, 0.0, 1.0));
    v.right = r.vec3("right", Vec3d(1.0, 0.0, 0.0));
    v.up = r.vec3("up", Vec3d(0.0, 1.0, 0.0));
    check_coordinate(r, "direction", v.direction);
    check_coordinate(r, "right", v.right);
    check_coordinate(r, "up", v.up);
    // The three must span space, or rows or columns of the image collapse onto one ray.
    const double volume = std::abs(v.right.cross(v.up).dot(v.direction));
    const double scale = v.right.length() * v.up.length() * v.direction.length();
    if (!(scale > 0.0) || volume < 1e-9 * scale)
        r.error("direction", "direction, right and up are zero or lie in one plane (expected "
                             "three independent vectors)");
    cam.vectors = v;
}

void SceneValidator::read_materials(const ir::Node& node, SceneDesc& scene) {
    if (node.kind != ir::NodeKind::map) {
        m_diagnostics.error(node.loc, "scene key \"materials\": not a map (expected name: "
                                      "{type: ...} entries, got " +
                                          node.describe() + ")");
        return;
    }
    for (const ir::MapEntry& entry : node.entries) {
        ObjectReader r(*entry.value, "material \"" + entry.key + "\"", m_diagnostics);
        if (!r.is_map()) continue;
        auto desc = validate_plugin(r, PluginKind::material, m_registry);
        if (!desc) continue;
        desc->name = entry.key;
        m_material_index[entry.key] = static_cast<std::uint32_t>(scene.materials.size());
        scene.materials.push_back(std::move(*desc));
    }
}

// fog: POV-Ray's fog (include/glint/render/fog.h, docs/scene-format.md "fog").
std::optional<Fog> SceneValidator::read_fog(const ir::Node& node) {
    ObjectReader r(node, "fog", m_diagnostics);
    if (!r.is_map()) return std::nullopt;
    Fog fog;
    if (!r.has("distance")) r.error("distance", "missing (expected the fog distance, > 0)");
    fog.distance = r.positive_number("distance", 1.0, 1e15);
    fog.color = r.color("color", Color(0.0f), 0.0, 1e6);
    fog.filter = static_cast<float>(r.number("filter", 0.0, 0.0, 1.0));
    fog.transmit = static_cast<float>(r.number("transmit", 0.0, 0.0, 1.0));
    const std::string type = r.string("type", "constant");
    if (type != "constant" && type != "ground")
        r.error("type", "unknown value \"" + type + "\" (expected one of: constant, ground)");
    fog.ground = type == "ground";
    fog.offset = r.number("offset", 0.0, -1e15, 1e15);
    fog.altitude = r.positive_number("altitude", 1.0, 1e15);
    const Vec3d up = r.vec3("up", Vec3d(0.0, 1.0, 0.0));
    if (!(up.length() > 0.0))
        r.error("up", "zero vector (expected the direction heights are measured along)");
    else
        fog.up = up.normalized();
    r.finish();
    return fog;
}

void SceneValidator::read_lights(const ir::Node& node, SceneDesc& scene) {
    if (node.kind != ir::NodeKind::sequence) {
        m_diagnostics.error(node.loc, "scene key \"lights\": not a list (expected a list of "
                                      "lights, got " +
                                          node.describe() + ")");
        return;
    }
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        ObjectReader r(*node.items[i], "lights[" + std::to_string(i) + "]", m_diagnostics);
        if (!r.is_map()) continue;
        if (auto desc = validate_plugin(r, PluginKind::light, m_registry))
            scene.lights.push_back(std::move(*desc));
    }
}

void SceneValidator::read_definitions(const ir::Node& node, SceneDesc& scene) {
    if (node.kind != ir::NodeKind::map) {
        m_diagnostics.error(node.loc, "scene key \"definitions\": not a map (expected name: "
                                      "shape entries, got " +
                                          node.describe() + ")");
        return;
    }
    for (const ir::MapEntry& entry : node.entries) {
        const std::string context = "definition \"" + entry.key + "\"";
        DefinitionDesc def;
        def.name = entry.key;
        def.loc = entry.key_loc;
        const ir::Node& value = *entry.value;
        const ir::MapEntry* type = value.kind == ir::NodeKind::map ? value.find("type") : nullptr;
        if (type && type->value->kind == ir::NodeKind::scalar && type->value->scalar == "group") {
            ObjectReader r(value, context, m_diagnostics);
            r.get("type");
            const ir::Node* shapes = r.get("shapes");
            if (!shapes || shapes->kind != ir::NodeKind::sequence || shapes->items.empty()) {
                r.error("shapes", "missing or empty (expected a list of shapes)");
            } else {
                for (std::size_t i = 0; i < shapes->items.size(); ++i) {
                    auto s = read_shape(*shapes->items[i],
                                        context + " shapes[" + std::to_string(i) + "]", true);
                    if (s) def.shapes.push_back(std::move(*s));
                }
            }
            r.finish();
        } else if (auto s = read_shape(value, context, true)) {
            def.shapes.push_back(std::move(*s));
        }
        m_definition_index[entry.key] = static_cast<std::uint32_t>(scene.definitions.size());
        scene.definitions.push_back(std::move(def));
    }
}

void SceneValidator::check_coordinate(ObjectReader& r, const std::string& key, const Vec3d& v) {
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(v[i]) > k_max_coordinate) {
            m_diagnostics.error(r.loc(key), r.subject(key) + "[" + std::to_string(i) +
                                                "]: out of range (expected a coordinate within "
                                                "+-1e+15, got " +
                                                format_number(v[i]) + ")");
            return;
        }
    }
}

std::vector<Vec3d> SceneValidator::read_points(ObjectReader& r, const std::string& key) {
    std::vector<Vec3d> points;
    const ir::Node* list = r.get(key);
    if (!list) {
        r.error(key, "missing (expected a list of [x, y, z] points)");
        return points;
    }
    if (list->kind != ir::NodeKind::sequence) {
        r.error(key,
                "not a list (expected a list of [x, y, z] points, got " + list->describe() + ")");
        return points;
    }
    // Subjects are built only for a problem: a million vertices would build a million.
    const NumberTuples tuples(*list);
    bool ok = true;
    points.reserve(tuples.size());
    for (std::size_t i = 0; i < tuples.size(); ++i) {
        auto subject = [&] { return r.subject(key) + "[" + std::to_string(i) + "]"; };
        if (tuples.length(i) != 3) { // as read_vec3 reports it
            m_diagnostics.error(tuples.loc(i), subject() +
                                                   ": not a vector (expected a list of 3 "
                                                   "numbers, got " +
                                                   tuples.describe(i) + ")");
            ok = false;
            continue;
        }
        Vec3d p;
        bool numbers = true;
        for (std::size_t k = 0; k < 3; ++k) {
            const auto c = tuples.number(
                i, k, [&] { return subject() + "[" + std::to_string(k) + "]"; }, m_diagnostics);
            if (c)
                p[static_cast<int>(k)] = *c;
            else
                numbers = false;
        }
        if (!numbers) {
            ok = false;
            continue;
        }
        if (max_abs_component(p) > k_max_coordinate) {
            m_diagnostics.error(tuples.loc(i),
                                subject() + ": out of range (expected coordinates within +-1e+15)");
            ok = false;
        }
        points.push_back(p);
    }
    if (!ok) points.clear();
    return points;
}

// Embree asserts that a ray, in an instance's own space, stays below FLT_LARGE (1.844e18); a
// camera ray starts there at |camera - translation| / (smallest scale factor). Within the scale
// range of transform.h a tiny instance far away still crossed it (scale 1e-9 at 3e9: exit 134),
// so the reach is bounded too, with a margin of 18. Rays starting elsewhere (shadow and
// secondary rays) are not covered: docs/scene-format.md "Transform operations".
constexpr double k_max_instance_reach = 1e17;

void check_instance_reach(const SceneDesc& scene, Diagnostics& diagnostics) {
    for (const ShapeDesc& s : scene.shapes) {
        double uniform = 1.0;
        const bool instance = s.kind == ShapeKind::instance ||
                              (s.kind == ShapeKind::sphere && !is_similarity(s.transform, uniform));
        if (!instance) continue;
        double smallest = 0.0, largest = 0.0;
        scale_range(s.transform, smallest, largest);
        if (smallest == 0.0) continue;
        const Vec3d offset =
            Vec3d(s.transform[3][0], s.transform[3][1], s.transform[3][2]) - scene.camera.position;
        const double reach = offset.length() / smallest;
        if (!(reach > k_max_instance_reach)) continue;
        char text[256];
        std::snprintf(text, sizeof text,
                      "shape: the camera is %.3g away from it in its own space (scale factor "
                      "%.3g at %.3g from the camera; expected at most 1e+17: Embree traces "
                      "instances in float)",
                      reach, smallest, offset.length());
        diagnostics.error(s.loc, text);
    }
}

// visibility: {camera, reflections, shadows}: which rays see the shape (docs/scene-format.md
// "visibility"); each is true unless written false.
static std::uint8_t read_visibility(const ir::Node& node, const std::string& subject,
                                    Diagnostics& diagnostics) {
    ObjectReader r(node, subject, diagnostics); // reports a value that is not a map
    if (!r.is_map()) return k_seen_by_all;
    std::uint8_t bits = 0;
    if (r.boolean("camera", true)) bits |= k_seen_by_camera;
    if (r.boolean("reflections", true)) bits |= k_seen_in_reflections;
    if (r.boolean("shadows", true)) bits |= k_casts_shadows;
    r.finish();
    return bits;
}

Mat4d SceneValidator::read_transform(const ir::Node& node, const std::string& context) {
    return read_transform_ops(node, context + " key \"transform\"", m_diagnostics);
}

std::optional<ShapeDesc> SceneValidator::read_shape(const ir::Node& node, const std::string& ctx,
                                                    bool inside_definition) {
    // Once per shape: a scene of many shapes (or many glTF files) stops between two of them.
    if (m_options.stop) m_options.stop->check();
    ObjectReader r(node, ctx, m_diagnostics);
    if (!r.is_map()) return std::nullopt;
    auto type = r.required_string("type");
    if (!type) return std::nullopt;
    ShapeDesc shape;
    shape.loc = node.loc;
    const std::size_t errors_before = m_diagnostics.list().size();

    if (const ir::Node* t = r.get("transform")) shape.transform = read_transform(*t, ctx);
    if (const ir::Node* v = r.get("visibility"))
        shape.visibility = read_visibility(*v, r.subject("visibility"), m_diagnostics);
    const bool has_material = r.has("material");
    shape.material_given = has_material;
    const std::string material = r.string("material", "");
    if (has_material && material.empty()) {
        r.error("material", "empty name (expected the name of a material)");
    } else if (has_material) {
        auto it = m_material_index.find(material);
        if (it == m_material_index.end()) {
            std::string names;
            for (const auto& [name, index] : m_material_index)
                names += (names.empty() ? "" : ", ") + name;
            r.error("material", "unknown material \"" + material + "\" (expected one of: " +
                                    (names.empty() ? "<none defined>" : names) + ")");
        } else {
            shape.material = it->second;
        }
    }

    if (*type == "sphere") {
        shape.kind = ShapeKind::sphere;
        shape.center = r.vec3("center", Vec3d(0.0));
        check_coordinate(r, "center", shape.center);
        shape.radius = r.positive_number("radius", 1.0, k_max_coordinate);
        shape.graze_tolerance = r.number("graze_tolerance", 0.0, 0.0, 1.0);
    } else if (*type == "plane") {
        shape.kind = ShapeKind::plane;
        shape.point = r.vec3("point", Vec3d(0.0));
        check_coordinate(r, "point", shape.point);
        shape.normal = r.vec3("normal", Vec3d(0.0, 1.0, 0.0));
        if (shape.normal.length() == 0.0)
            r.error("normal", "zero vector (expected a direction)");
        else
            shape.normal.normalize();
    } else if (*type == "polygon") {
        shape.kind = ShapeKind::polygon;
        const std::size_t before = m_diagnostics.list().size();
        shape.vertices = read_points(r, "vertices");
        // Holes (POV-Ray's sub-polygons inside the outline): each a list of points, bridged into
        // the outline and triangulated with it (glint/geometry/polygon.h); the vertices are the
        // outline's followed by each hole's.
        std::vector<std::vector<Vec3d>> holes;
        if (const ir::Node* list = r.get("holes")) {
            if (list->kind != ir::NodeKind::sequence || list->items.size() > 4096) {
                r.error("holes", "not a list of up to 4096 holes (expected a list of outlines, "
                                 "each a list of [x, y, z] points, got " +
                                     list->describe() + ")");
            } else {
                for (std::size_t i = 0; i < list->items.size(); ++i) {
                    const ir::Node& loop = *list->items[i];
                    const std::string subject = r.subject("holes") + "[" + std::to_string(i) + "]";
                    if (loop.kind != ir::NodeKind::sequence || loop.items.size() < 3) {
                        m_diagnostics.error(loop.loc, subject +
                                                          ": not an outline (expected a list of "
                                                          "at least 3 [x, y, z] points, got " +
                                                          loop.describe() + ")");
                        continue;
                    }
                    std::vector<Vec3d> hole;
                    for (std::size_t j = 0; j < loop.items.size(); ++j) {
                        const auto v = read_vec3(
                            *loop.items[j], subject + "[" + std::to_string(j) + "]", m_diagnostics);
                        if (v && max_abs_component(*v) > k_max_coordinate)
                            m_diagnostics.error(loop.items[j]->loc,
                                                subject + "[" + std::to_string(j) +
                                                    "]: out of range (expected components "
                                                    "within +-1e+15)");
                        else if (v)
                            hole.push_back(*v);
                    }
                    holes.push_back(std::move(hole));
                }
            }
        }
        if (m_diagnostics.list().size() == before) {
            Triangulation tri = holes.empty() ? triangulate_polygon(shape.vertices)
                                              : triangulate_polygon(shape.vertices, holes);
            if (!tri.problem.empty())
                r.error(holes.empty() ? "vertices" : "holes", "polygon " + tri.problem);
            shape.indices = std::move(tri.indices);
            for (const auto& hole : holes)
                shape.vertices.insert(shape.vertices.end(), hole.begin(), hole.end());
        }
    } else if (*type == "mesh") {
        shape.kind = ShapeKind::mesh;
        read_mesh_inside_vector(r, shape);
        r.has("normals"); // known keys even when the vertices are broken and they go unread
        r.has("uvs");
        declare_mesh_subdivision_keys(r);
        const std::size_t before = m_diagnostics.list().size();
        shape.vertices = read_points(r, "vertices");
        const ir::Node* tris = r.get("triangles");
        const bool has_faces = r.node().find("faces") != nullptr;
        if (m_diagnostics.list().size() != before) {
            // Vertex errors are reported; indices into a broken vertex list would only repeat them.
        } else if (shape.vertices.empty()) {
            r.error("vertices", "empty (expected a list of [x, y, z] points)");
        } else if (has_faces && tris) {
            r.error("faces", "not allowed with \"triangles\" (expected one of triangles or faces)");
        } else if (has_faces) {
            shape.normals = read_mesh_normals(r, shape.vertices.size());
            shape.uvs = read_mesh_uvs(r, shape.vertices.size());
            std::vector<std::uint32_t> sizes, indices;
            if (read_mesh_faces(r, shape.vertices.size(), sizes, indices))
                finish_mesh_topology(r, shape, "faces", std::move(sizes), std::move(indices));
            else
                check_subdivision_keys(r);
        } else if (!tris || tris->kind != ir::NodeKind::sequence ||
                   NumberTuples(*tris).size() == 0) {
            r.error("triangles", "missing or empty (expected a list of [i, j, k] vertex indices)");
        } else {
            const NumberTuples t(*tris);
            const double vertex_count = static_cast<double>(shape.vertices.size());
            shape.indices.reserve(3 * t.size());
            for (std::size_t i = 0; i < t.size(); ++i) {
                // Built only for a problem, or for yaml-cpp's nodes (read_number's subject).
                auto subject = [&] {
                    return r.subject("triangles") + "[" + std::to_string(i) + "]";
                };
                if (t.length(i) != 3) {
                    m_diagnostics.error(t.loc(i), subject() +
                                                      ": not a triangle (expected 3 vertex "
                                                      "indices, got " +
                                                      t.describe(i) + ")");
                    continue;
                }
                for (std::size_t k = 0; k < 3; ++k) {
                    auto index = t.number(i, k, subject, m_diagnostics);
                    if (!index) continue;
                    if (std::floor(*index) != *index || *index < 0 || *index >= vertex_count) {
                        m_diagnostics.error(t.loc(i, k),
                                            subject() +
                                                ": vertex index out of range (expected an "
                                                "integer in [0, " +
                                                std::to_string(shape.vertices.size()) + "), got " +
                                                t.text(i, k) + ")");
                        continue;
                    }
                    shape.indices.push_back(static_cast<std::uint32_t>(*index));
                }
            }
            shape.normals = read_mesh_normals(r, shape.vertices.size());
            shape.uvs = read_mesh_uvs(r, shape.vertices.size());
            if (m_diagnostics.list().size() == before) {
                // Triangles are a cage of 3-sided faces when the mesh is subdivided.
                std::vector<std::uint32_t> sizes(shape.indices.size() / 3, 3u);
                std::vector<std::uint32_t> indices = std::move(shape.indices);
                shape.indices.clear();
                finish_mesh_topology(r, shape, "triangles", std::move(sizes), std::move(indices));
            }
        }
    } else if (*type == "instance") {
        shape.kind = ShapeKind::instance;
        if (inside_definition) {
            r.error("type", "instance inside a definition (instances cannot be nested; Embree "
                            "is built for one instance level)");
        }
        if (auto of = r.required_string("of")) {
            auto it = m_definition_index.find(*of);
            if (it == m_definition_index.end()) {
                std::string names;
                for (const auto& [name, index] : m_definition_index)
                    names += (names.empty() ? "" : ", ") + name;
                r.error("of", "unknown definition \"" + *of + "\" (expected one of: " +
                                  (names.empty() ? "<none defined>" : names) + ")");
            } else {
                shape.definition = it->second;
            }
        }
        // `material` (read above): the definition's shapes that name no material of their own
        // take this one instead of the default, as a POV-Ray object's texture fills its
        // untextured parts (reference §3.4.6.1 "object"); the others keep theirs.
    } else if (*type == "spheres") {
        read_sphere_array(r, k_max_coordinate, shape, m_sidecar_files);
    } else if (*type == "csg") {
        shape.kind = ShapeKind::csg;
        read_csg(r, shape);
    } else if (is_solid_type(*type)) {
        read_solid_shape(r, *type, k_max_coordinate, shape);
    } else if (*type == "gltf") {
        r.error("type", "a glTF file inside a definition (place it with a gltf shape in "
                        "\"shapes\" instead)");
        return std::nullopt;
    } else {
        r.error("type", "unknown shape type \"" + *type +
                            "\" (expected one of: box, cone, csg, cylinder, disc, gltf, instance, "
                            "mesh, plane, poly, polygon, quadric, sphere, spheres, text, "
                            "torus)");
        return std::nullopt;
    }
    double scale = 1.0;
    if (inside_definition && shape.kind == ShapeKind::sphere &&
        !is_similarity(shape.transform, scale)) {
        // Outside definitions such a sphere becomes an ellipsoid through its own Embree
        // instance; inside one it would need a second instance level, which Embree lacks here.
        r.error("transform", "turns the sphere into an ellipsoid, which is not supported inside a "
                             "definition (expected uniform scale, rotation and translation only)");
    }
    r.finish();
    if (m_diagnostics.list().size() != errors_before) return std::nullopt;
    return shape;
}

// CSG nodes may nest, but not without end: every level costs the ray classification a level of
// recursion (csg.h), so a generated scene nesting thousands deep is an error, not a stack
// overflow. The YAML reader stops at 256 nested maps and lists (three per csg level).
constexpr int k_max_csg_depth = 128;

// The child solids under `key` of a csg shape: any shape that bounds a volume (not a polygon,
// mesh, instance or glTF file).
std::vector<ShapeDesc> SceneValidator::read_solids(ObjectReader& r, const std::string& key) {
    std::vector<ShapeDesc> out;
    const ir::Node* list = r.get(key);
    if (!list) return out;
    if (list->kind != ir::NodeKind::sequence || list->items.empty()) {
        r.error(key, "not a list of solids (expected a non-empty list of shapes such as "
                     "{type: sphere}, got " +
                         list->describe() + ")");
        return out;
    }
    for (std::size_t i = 0; i < list->items.size(); ++i) {
        const ir::Node& item = *list->items[i];
        const std::string ctx = r.context() + " " + key + "[" + std::to_string(i) + "]";
        const ir::MapEntry* type = item.kind == ir::NodeKind::map ? item.find("type") : nullptr;
        if (type && type->value->kind == ir::NodeKind::scalar &&
            (type->value->scalar == "polygon" || type->value->scalar == "instance" ||
             type->value->scalar == "gltf" || type->value->scalar == "spheres")) {
            m_diagnostics.error(type->value->loc,
                                ctx +
                                    " key \"type\": not a solid (expected one of: box, cone, "
                                    "csg, cylinder, disc, mesh, plane, poly, quadric, sphere, "
                                    "text, torus; got " +
                                    type->value->scalar + ")");
            continue;
        }
        // A csg child may take any transform: its solid is intersected in its own space.
        if (auto child = read_shape(item, ctx, false)) {
            // The csg is one object to every ray (its own `visibility` says which see it).
            if (child->visibility != k_seen_by_all)
                m_diagnostics.error(child->loc, ctx + " key \"visibility\": not allowed on a "
                                                      "csg child (expected it on the csg)");
            if (child->kind == ShapeKind::mesh) check_mesh_solid(*child, ctx);
            out.push_back(std::move(*child));
        }
    }
    return out;
}

// `inside_vector` (POV-Ray's, glint/geometry/mesh_solid.h): the direction of a mesh's inside
// test, which only a mesh inside a csg has.
void SceneValidator::read_mesh_inside_vector(ObjectReader& r, ShapeDesc& shape) {
    if (!r.has("inside_vector")) return;
    if (m_csg_depth == 0) {
        r.error("inside_vector", "only on a mesh inside a csg (a mesh elsewhere is a surface)");
        return;
    }
    const Vec3d v = r.vec3("inside_vector", shape.inside_vector);
    if (!(v.length() > 0.0) || !std::isfinite(v.length()))
        r.error("inside_vector", "not a direction (expected a non-zero finite vector)");
    else
        shape.inside_vector = v;
}

// A mesh inside a csg bounds a volume: it has triangles (no subdivision cage) and is closed,
// every edge (between distinct positions) shared by an even number of triangles, so the parity rule
// (mesh_solid.h) gives the same inside along every line.
void SceneValidator::check_mesh_solid(const ShapeDesc& mesh, const std::string& ctx) {
    if (mesh.subdivision) {
        m_diagnostics.error(mesh.loc, ctx + ": a subdivision mesh inside a csg (expected "
                                            "triangles: the cage is refined after csg is built)");
        return;
    }
    // A csg hit carries the leaf and its normal, not the triangle (csg.h): vertex normals and
    // uvs would go unused, which is a silent change.
    const char* unused = !mesh.normals.empty() ? "normals" : !mesh.uvs.empty() ? "uvs" : nullptr;
    if (unused) {
        m_diagnostics.error(mesh.loc, ctx + ": a mesh inside a csg has " + unused +
                                          " (expected none: a csg hit is shaded with the "
                                          "triangle's own normal and has no uv)");
        return;
    }
    if (const auto open = find_open_edge(mesh.vertices, mesh.indices))
        m_diagnostics.error(mesh.loc, ctx + ": the mesh is not closed: the edge from vertex " +
                                          std::to_string(open->from) + " to vertex " +
                                          std::to_string(open->to) + " has " +
                                          std::to_string(open->triangles) +
                                          " triangle(s) (expected a closed mesh inside a csg, "
                                          "every edge shared by an even number)");
}

void SceneValidator::read_csg(ObjectReader& r, ShapeDesc& shape) {
    if (m_csg_depth >= k_max_csg_depth) {
        r.error("type", "csg nested more than " + std::to_string(k_max_csg_depth) +
                            " levels deep (a limit, see docs/scene-format.md \"csg\")");
        r.get("operation");
        r.get("children");
        r.get("clipped_by");
        r.get("bounded_by");
        r.get("inverse");
        return;
    }
    ++m_csg_depth;
    if (auto op = r.required_string("operation")) {
        if (*op == "union")
            shape.csg_op = CsgOp::group;
        else if (*op == "merge")
            shape.csg_op = CsgOp::merge;
        else if (*op == "intersection")
            shape.csg_op = CsgOp::intersection;
        else if (*op == "difference")
            shape.csg_op = CsgOp::difference;
        else
            r.error("operation", "unknown csg operation \"" + *op +
                                     "\" (expected one of: difference, intersection, merge, "
                                     "union)");
    }
    shape.inverse = r.boolean("inverse", false);
    if (!r.has("children")) r.error("children", "missing (expected a non-empty list of solids)");
    shape.children = read_solids(r, "children");
    shape.clipped_by = read_solids(r, "clipped_by");
    if (r.has("bounded_by") && m_csg_depth > 1) {
        r.error("bounded_by", "only on a top-level csg (expected it on the outermost csg)");
        r.get("bounded_by");
    } else {
        shape.bounded_by = read_solids(r, "bounded_by");
    }
    --m_csg_depth;
    if (m_csg_depth == 0) inherit_material(shape, shape.material);
}

} // namespace

SceneDesc validate_scene(const ir::Node& document, const PluginRegistry& registry,
                         const ValidateOptions& options) {
    Diagnostics diagnostics;
    SceneValidator validator(registry, diagnostics, options);
    SceneDesc scene = validator.run(document);
    diagnostics.throw_if_any(ErrorKind::scene);
    return scene;
}

// A csg child without its own material takes its parent's, all the way down (docs).
void inherit_material(ShapeDesc& shape, std::uint32_t material) {
    if (!shape.material_given) shape.material = material;
    for (ShapeDesc& c : shape.children) inherit_material(c, shape.material);
    for (ShapeDesc& c : shape.clipped_by) inherit_material(c, shape.material);
    for (ShapeDesc& c : shape.bounded_by) inherit_material(c, shape.material);
}

} // namespace glint
