#pragma once
// KHR_draco_mesh_compression (github.com/KhronosGroup/glTF, extensions/2.0/Khronos/
// KHR_draco_mesh_compression/README.md): a primitive's compressed bufferView decoded by
// glint_draco.so (loaded on first use) into plain bufferViews that its accessors then point at,
// so that the rest of the importer reads them as any other accessor.
#include "glint/core/error.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace glint::gltf {

// Why the Draco decoder module at `path` cannot be loaded, or "" when it can (the message a
// Draco primitive gets when glint_draco.so or libdraco is missing).
std::string draco_module_error(const std::string& path);

// tinygltf 2.7 (built without its own Draco support) stops at an indices accessor without a
// bufferView, which is how a Draco primitive's indices are written (after reading the accessors
// and meshes). Such an accessor gets its primitive's Draco bufferView as a stand-in, replaced
// when the primitive is decoded.
struct DracoStandIn {
    int accessor = -1;
    int buffer_view = -1;
};

// The stand-ins the model that tinygltf left when it stopped needs.
std::vector<DracoStandIn> draco_stand_ins(const tinygltf::Model& partial);

// The JSON text with the stand-ins written into its accessors, or "" when an accessor cannot be
// found in it.
std::string patch_draco_json(const std::string& json, const std::vector<DracoStandIn>& stand_ins);

// A .glb file's bytes with its JSON chunk (`json`, as read) replaced by `patched` (glTF 2.0 §4.4
// layout), or empty when the file is shorter than its chunk says.
std::vector<unsigned char> patch_draco_glb(const std::string& path, const std::string& json,
                                           std::string patched);

// Decodes every primitive that needs it: when the extension is required, when an attribute
// accessor it names has no data of its own, or when its indices accessor is in `patched`.
// Problems go to `d` with their JSON path; a missing decoder module is reported there too.
// Call after check_buffer_views.
void decode_draco_primitives(tinygltf::Model& model, const std::string& file,
                             const std::vector<DracoStandIn>& patched, Diagnostics& d);

} // namespace glint::gltf
