#pragma once
// glTF extensions (glTF 2.0 §3.12): those glint reads, and what ignoring one it does not read
// means for the render (docs/gltf.md "Extensions" lists both).
#include <string>

namespace glint::gltf {

// An extension glint reads: a file may require it.
bool is_supported_extension(const std::string& name);

// For the one warning about a used extension glint does not read: what is lost, e.g.
// "the clear-coat layer is not rendered".
std::string ignored_extension_effect(const std::string& name);

} // namespace glint::gltf
