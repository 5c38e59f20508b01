#pragma once
// glTF 2.0 import (tinygltf): one .gltf (external or data-URI buffers) or .glb file -> the pieces
// of a SceneDesc, in the asset's own world space (right-handed, +Y up, metres; glint's
// convention too). The scene validator places them with the referencing shape's transform, maps
// the materials through the plugin schemas and applies the scene's overrides (docs/gltf.md).
//
// Errors name the file and the JSON path of the offending element, e.g.
// `box.gltf: error: /meshes/0/primitives/0/attributes/POSITION: accessor 7 does not exist (the
// file has 3)`; every structural error of the file is reported (Error(scene)); a missing buffer or
// image file is Error(missing_file).
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/core/stop.h"
#include "glint/scene/ir.h"
#include "glint/scene/scene_desc.h"

#include <string>
#include <vector>

namespace glint {

// A glTF material mapped onto glint's `pbr` material (`hall` when it transmits): `params` is an
// IR map {type: pbr, ...} (docs/gltf.md "Materials" gives the mapping).
struct GltfMaterial {
    std::string name; // the glTF name, or "material<i>" when it has none
    ir::NodePtr params;
};

enum class GltfLightType { point, spot, directional };

// A KHR_lights_punctual light placed by a node (KHR_lights_punctual README, "Light Types").
struct GltfLight {
    std::string name; // the glTF light's name, or "light<i>"
    GltfLightType type = GltfLightType::point;
    Color color{1.0f};
    double intensity = 1.0;    // candela (point, spot) or lux (directional)
    Vec3d position{0.0};       // asset world space
    Vec3d direction{0, 0, -1}; // unit; the node's −Z
    double inner_cone = 0.0;   // radians (spot)
    double outer_cone = 0.7853981633974483;
};

// A camera placed by a node; a glTF camera looks down −Z of its node with +Y up (glTF 2.0
// §3.10.1), which is glint's look_at/up convention after the node's transform.
struct GltfCamera {
    std::string name; // the glTF camera's name, or "camera<i>"
    CameraDesc camera;
};

struct GltfAsset {
    std::string file;
    // Triangle meshes, one per primitive of each mesh node: vertices and normals in the mesh's own
    // space, `transform` the node's world matrix (glTF 2.0 §3.5.3), `material` an index into
    // `materials` plus one, or 0 for a primitive without material (glint's default material).
    // A mesh placed by several nodes is one definition (its primitives, in mesh space) placed by
    // `instance` shapes, so Embree builds it once.
    std::vector<ShapeDesc> shapes;
    std::vector<DefinitionDesc> definitions;
    std::vector<GltfMaterial> materials;
    std::vector<GltfLight> lights;
    std::vector<GltfCamera> cameras;
    std::vector<std::string> warnings; // unsupported extensions and features, tinygltf's warnings
    // Every file the import read (the glTF itself, external buffers and images), canonical: the
    // inputs no output may replace (src/cli/input_guard.h) and that the scene's content hash
    // covers.
    std::vector<std::string> files;
};

// Loads `path` (.gltf or .glb, chosen by the file's first bytes). Embedded images (data URIs and
// bufferViews) are written once into the texture cache folder (texture_cache.h) so that the
// `image` texture can read them.
// `stop` (if given) is polled while the file is read (every 16 MiB) and while its accessors are
// decoded (every 2^20 elements): a stop lands within one large file's import.
GltfAsset import_gltf(const std::string& path, const StopToken* stop = nullptr);

// Whether a file name ends in .gltf or .glb (any case).
bool is_gltf_file(const std::string& path);

// The `light` plugin parameters of a glTF light after `placement` (row vectors, p' = p·M), and
// the intensity conversion of docs/gltf.md "Lights": glint I = glTF intensity / π.
ir::NodePtr gltf_light_node(const GltfLight& light, const Mat4d& placement,
                            const std::string& file);
CameraDesc place_camera(const CameraDesc& camera, const Mat4d& placement);

} // namespace glint
