#include "gltf_extensions.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace glint::gltf {

namespace {

const char* const k_supported[] = {
    "EXT_mesh_gpu_instancing",         "KHR_draco_mesh_compression", "KHR_lights_punctual",
    "KHR_materials_emissive_strength", "KHR_materials_ior",          "KHR_materials_specular",
    "KHR_materials_transmission",      "KHR_materials_volume",       "KHR_mesh_quantization",
    "KHR_texture_transform",
};

// Extensions real exports use that glint knows and does not read (the Khronos registry,
// github.com/KhronosGroup/glTF/tree/main/extensions).
const std::pair<const char*, const char*> k_ignored[] = {
    {"EXT_texture_webp", "the WebP images are not read; a texture's fallback source is used"},
    {"KHR_materials_anisotropy", "highlights are isotropic"},
    {"KHR_materials_clearcoat", "the clear-coat layer is not rendered"},
    {"KHR_materials_dispersion", "refraction has no dispersion"},
    {"KHR_materials_iridescence", "no thin-film iridescence"},
    {"KHR_materials_pbrSpecularGlossiness", "the metallic-roughness parameters are used"},
    {"KHR_materials_sheen", "no sheen layer"},
    {"KHR_materials_unlit", "the materials are lit"},
    {"KHR_materials_variants", "each primitive's default material is used"},
    {"KHR_texture_basisu", "the KTX2 images are not read; a texture's fallback source is used"},
    {"KHR_xmp_json_ld", "the metadata is not read"},
};

} // namespace

bool is_supported_extension(const std::string& name) {
    return std::find(std::begin(k_supported), std::end(k_supported), name) != std::end(k_supported);
}

std::string ignored_extension_effect(const std::string& name) {
    for (const auto& [ext, effect] : k_ignored)
        if (name == ext) return effect;
    return "glint does not know it";
}

} // namespace glint::gltf
