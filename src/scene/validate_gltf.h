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
#include <set>

namespace glint {

struct GltfContext {
    const PluginRegistry& registry;
    const std::map<std::string, std::uint32_t>& scene_materials; // name -> index
    Logger* log = nullptr;
    // The import warnings already logged: a file placed N times warns once, not N times.
    std::set<std::string>* logged = nullptr;
    const StopToken* stop = nullptr; // polled around each import (core/stop.h)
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

// `glint render model.glb`: the file's first camera, else frame_bounds(); a head light if the file
// has no lights. Each default is logged. `shape_image`: the camera's aspect ratio may set the
// image height (no resolution was given).
void complete_standalone_gltf(const std::vector<GltfCamera>& cameras,
                              const PluginRegistry& registry, Logger* log, bool shape_image,
                              SceneDesc& scene);

// For `glint render model.glb`: a camera framing the bounds of the scene's meshes, looking down
// −Z as a glTF viewer's default does; `aspect` is the image's width / height.
CameraDesc frame_bounds(const SceneDesc& scene, double aspect);

} // namespace glint
