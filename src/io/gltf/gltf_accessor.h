#pragma once
// Reading glTF accessors by the rules of glTF 2.0 §3.6.2 (accessors, byteStride, sparse storage)
// and §3.11 (normalized integers), with every range checked first: a bad file is reported with the
// JSON path of the offending element, never read out of bounds.
#include "glint/core/error.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace glint::gltf {

// The accessor's elements as `count × components` doubles, or an empty vector after reporting
// the problem to `diagnostics` (at `file`, naming `where`, the JSON path of the reference, and
// the accessor's own path). `allowed_types`: the accepted TINYGLTF_TYPE_* values.
struct AccessorRequest {
    int accessor = -1;
    std::string where; // e.g. "/meshes/0/primitives/0/attributes/POSITION"
    std::vector<int> types;
    std::vector<int> component_types; // accepted TINYGLTF_COMPONENT_TYPE_* values
};

std::vector<double> read_accessor(const tinygltf::Model& model, const AccessorRequest& request,
                                  const std::string& file, Diagnostics& diagnostics,
                                  int* components = nullptr);

// Checks every bufferView against its buffer (glTF 2.0 §3.6.1); returns false after reporting.
// Components per element of a TINYGLTF_TYPE_* (glTF 2.0 §3.6.2.2 accessor types); 0 if unknown.
int type_components(int type);

bool check_buffer_views(const tinygltf::Model& model, const std::string& file,
                        Diagnostics& diagnostics);

} // namespace glint::gltf
