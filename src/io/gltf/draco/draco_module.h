#pragma once
// The boundary between glint_core and glint_draco.so, the module that decodes
// KHR_draco_mesh_compression buffers with Google's Draco library (Debian's libdraco-dev,
// Apache-2.0). Like glint_oiio.so (src/image/oiio/oiio_module.h) it is loaded with dlopen, and
// only when a glTF file needs a Draco primitive decoded: libdraco stays out of glint_core and of
// every other render. Both sides are built from this tree with the same compiler, so C++ types
// may cross the boundary.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace glint::draco_module {

inline constexpr int k_abi_version = 1;

// One attribute to take out of the decoded mesh: Draco's unique id (the extension's
// `attributes` value), and the glTF accessor's component type (TINYGLTF_COMPONENT_TYPE_*) and
// component count its values are converted to.
struct AttributeRequest {
    int unique_id = -1;
    int component_type = 0;
    int components = 0;
};

struct DecodedMesh {
    std::size_t points = 0;             // vertices, the accessors' count
    std::vector<std::uint32_t> indices; // 3 per triangle, each < points
    // Per request: points × components values of its component type, tightly packed in the
    // machine's byte order (little-endian, as glTF's buffers).
    std::vector<std::vector<unsigned char>> attributes;
};

struct Functions {
    int abi_version;
    // Decodes the Draco bitstream `data` (size bytes) as a triangle mesh, at most `max_points`
    // vertices and `max_faces` triangles, and takes out the requested attributes. Returns "" on
    // success, else the reason (never throws; a corrupt buffer is a reason, not a crash).
    std::string (*decode)(const unsigned char* data, std::size_t size,
                          const std::vector<AttributeRequest>& requests, std::size_t max_points,
                          std::size_t max_faces, DecodedMesh& out);
};

} // namespace glint::draco_module

extern "C" const glint::draco_module::Functions* glint_draco_module();
