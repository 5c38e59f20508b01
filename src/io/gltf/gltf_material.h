#pragma once
// glTF 2.0 materials (§3.9, metallic-roughness) and the KHR_materials_ior, _transmission,
// _volume, _specular, _emissive_strength and KHR_texture_transform extensions -> glint's `pbr`
// material, or `hall` for a transmissive one (docs/gltf.md "Materials" lists the mapping).
#include "glint/io/gltf_import.h"

#include <tiny_gltf.h>

namespace glint::gltf {

// `index`-th material of `model` as {type: pbr, ...} or {type: hall, ...}; embedded images are
// written to the texture cache. Warnings name the JSON path of what is ignored.
GltfMaterial map_material(const tinygltf::Model& model, int index, const std::string& file,
                          std::vector<std::string>& warnings, Diagnostics& diagnostics);

// GGX's α = roughness² (glTF 2.0 Appendix B) as a Blinn–Phong exponent by the Phong–Beckmann
// correspondence n = 2/α² − 2 (Walter et al., "Microfacet Models for Refraction", EGSR 2007),
// with the GGX width taken as the Beckmann one; limited to hall's [0, 1e6].
double roughness_to_exponent(double roughness);

// KHR_materials_volume ("Properties"): light keeps attenuationColor c after attenuationDistance
// d, so per unit distance T = c^(1/d) = exp(ln(c)/d) (Beer–Lambert), hall's `transmittance`.
double volume_transmittance(double attenuation_color, double attenuation_distance);

} // namespace glint::gltf
