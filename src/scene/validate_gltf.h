#pragma once
// The `gltf` shape of a scene file: {type: gltf, file: model.glb, transform: [...],
// materials: {GltfName: scene-material-name | {type: ..., ...}}, lights: true | false |
// {GltfName: {type: ..., ...} | false}}. Imports the file (docs/gltf.md), validates its materials
// and lights through the plugin schemas like written ones, and appends shapes, materials and
// lights to the scene; the file's cameras are returned for `camera: {gltf: NAME}`.
#include "glint/core/log.h"
#include "glint/io/gltf_import.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

#include <map>
#include <optional>
#include <set>

namespace glint {

// One glTF file placed by several `gltf` shapes of a scene is imported once: the first placement
// turns its singly placed meshes into one definition, and every placement (the first too) adds
// instances of it and of the file's own definitions (docs/gltf.md "Placed many times").
struct GltfShared {
    static constexpr std::uint32_t k_none = ~0u;
    std::uint32_t file_definition = k_none; // the file's singly placed meshes, node matrices baked
    std::vector<ShapeDesc> instances;       // the file's instances (node matrix, final indices)
    std::vector<GltfLight> lights;          // in the file's space, placed per shape
    std::vector<GltfCamera> cameras;
};
struct GltfPlacements {
    std::map<std::string, int> count; // `gltf` shapes per canonical file path
    // By canonical path and the shape's `materials` overrides (placements with other overrides
    // get other materials, so their own copy).
    std::map<std::string, GltfShared> shared;
};

// The canonical path a `gltf` shape's `file` names (relative to the file the shape is written
// in), or "" without one.
std::string gltf_shape_file(const ir::Node& shape);

struct GltfContext {
    const PluginRegistry& registry;
    const std::map<std::string, std::uint32_t>& scene_materials; // name -> index
    Logger* log = nullptr;
    // The import warnings already logged: a file placed N times warns once, not N times.
    std::set<std::string>* logged = nullptr;
    GltfPlacements* placements = nullptr; // shared imports of files placed more than once
    const StopToken* stop = nullptr;       // polled around each import (core/stop.h)
};

// `placement` is the shape's `transform` (already read). Missing files throw Error(missing_file);
// every other problem goes to the reader's diagnostics.
void read_gltf_shape(ObjectReader& reader, const Mat4d& placement, const GltfContext& context,
                     SceneDesc& scene, std::vector<GltfCamera>& cameras);

// The problem text for a transform whose scale factor `factor` lies outside
// [k_min_transform_scale, k_max_transform_scale] (README "Limits"; transform.h says why).
std::string scale_range_problem(double factor);

// `camera: {gltf: NAME}` (written at `loc`): the named camera of the scene's glTF files, or an
// error listing the names there are.
void resolve_gltf_camera(const std::string& name, const SourceLoc& loc,
                         const std::vector<GltfCamera>& cameras, SceneDesc& scene,
                         Diagnostics& diagnostics);

// The camera keys a standalone document wrote (`--set camera.KEY=...`, `--camera NAME`).
struct StandaloneCamera {
    std::set<std::string> keys;           // the keys written under `camera`
    std::optional<std::string> from_gltf; // camera: {gltf: NAME}, already resolved
};

// `glint render model.glb`: the chosen glTF camera, else the file's first, else frame_bounds();
// the written camera keys replace their fields; key and fill lights if the file has no lights.
// Each default is logged. `shape_image`: the camera's aspect ratio may set the image height (no
// resolution was given).
void complete_standalone_gltf(const std::vector<GltfCamera>& cameras,
                              const PluginRegistry& registry, Logger* log, bool shape_image,
                              const StandaloneCamera& written, SceneDesc& scene,
                              Diagnostics& diagnostics);

// The camera keys written (`keys`, their values read into `given`) replace those fields of
// `cam`; a result with no view direction is an error at `loc`.
void apply_camera_keys(const CameraDesc& given, const std::set<std::string>& keys,
                       const SourceLoc& loc, CameraDesc& cam, Diagnostics& diagnostics);

// For `glint render model.glb`: a perspective camera of vertical field `fov_degrees` looking at
// the centre of the meshes' bounding box from azimuth 45° (between +Z and +X), elevation 30°,
// far enough that the box's bounding sphere fits the view with 5 % margin; `aspect` is the
// image's width / height.
CameraDesc frame_bounds(const SceneDesc& scene, double aspect, double fov_degrees = 45.0);

} // namespace glint
