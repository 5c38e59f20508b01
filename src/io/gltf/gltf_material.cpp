#include "gltf_material.h"

#include "glint/image/colour_config.h"
#include "glint/image/texture_cache.h"
#include "gltf_ir.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace glint::gltf {

namespace {

namespace fs = std::filesystem;

constexpr double k_pi = 3.14159265358979323846;

// The image texture's colour-space keywords (plugins/texture/image.cpp): sRGB-encoded colour
// (glTF 2.0 §3.9.2, §3.9.5), found in the config by role; non-colour data, not converted
// (§3.9.3 metallicRoughness, the alpha channel).
constexpr const char* k_srgb = "srgb_encoded";
constexpr const char* k_linear = "data";

// A number member of an extension object, or `fallback`.
double ext_number(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.IsObject() || !object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// A 3-number array member (a colour) of an extension object, or `fallback`.
Color ext_color(const tinygltf::Value& object, const char* key, const Color& fallback) {
    if (!object.IsObject() || !object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsArray() || v.ArrayLen() < 3) return fallback;
    Color c;
    for (int i = 0; i < 3; ++i) {
        const tinygltf::Value& x = v.Get(i);
        c[i] = x.IsNumber() ? static_cast<float>(x.GetNumberAsDouble()) : fallback[i];
    }
    return c;
}

const tinygltf::Value* find_extension(const tinygltf::ExtensionMap& map, const char* name) {
    auto it = map.find(name);
    return it == map.end() ? nullptr : &it->second;
}

double clamp01(double v) {
    return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

Color clamp01(const Color& c) {
    return Color(static_cast<float>(clamp01(c[0])), static_cast<float>(clamp01(c[1])),
                 static_cast<float>(clamp01(c[2])));
}

// %XX escapes of a URI reference (RFC 3986 §2.1), as glTF 2.0 §2.8 requires of file URIs.
std::string uri_decode(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uri[i + 1]) &&
            std::isxdigit(uri[i + 2])) {
            out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// The file the image texture reads for glTF image `index`: the referenced file itself, or the
// embedded bytes (data URI, bufferView) written once into the texture cache.
std::string image_file(const tinygltf::Model& model, int index, const std::string& file,
                       const std::string& where, Diagnostics& d) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.images.size()) {
        d.error({file, 0, 0}, where + ": image " + std::to_string(index) +
                                  " does not exist (the file has " +
                                  std::to_string(model.images.size()) + ")");
        return {};
    }
    const tinygltf::Image& image = model.images[static_cast<std::size_t>(index)];
    const bool external = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
    if (external) {
        std::error_code ec;
        // Absolute: the image texture would resolve a relative name against the scene's folder.
        const fs::path path =
            fs::absolute(fs::path(file).parent_path() / uri_decode(image.uri), ec);
        if (!fs::is_regular_file(path, ec))
            throw Error(ErrorKind::missing_file, SourceLoc{file, 0, 0},
                        "/images/" + std::to_string(index) + "/uri: \"" + image.uri +
                            "\" does not exist (looked for " + path.string() + ")");
        return path.string();
    }
    if (image.image.empty()) {
        d.error({file, 0, 0}, "/images/" + std::to_string(index) + ": has no image data");
        return {};
    }
    const std::string& mime = image.mimeType;
    const std::string extension = mime == "image/jpeg"  ? ".jpg"
                                  : mime == "image/png" ? ".png"
                                                        : ".img";
    return cache_file_by_content(image.image, "gltf-", extension).string();
}

// An `image` texture for a glTF textureInfo (§3.9.4 textures, §3.8 samplers, and
// KHR_texture_transform), multiplied by `tint`.
ir::NodePtr texture_node(const tinygltf::Model& model, const tinygltf::TextureInfo& info,
                         const Color& tint, const char* colorspace, const std::string& file,
                         const std::string& where, std::vector<std::string>& warnings,
                         Diagnostics& d) {
    if (info.index < 0 || static_cast<std::size_t>(info.index) >= model.textures.size()) {
        d.error({file, 0, 0}, where + "/index: texture " + std::to_string(info.index) +
                                  " does not exist (the file has " +
                                  std::to_string(model.textures.size()) + ")");
        return nullptr;
    }
    const tinygltf::Texture& tex = model.textures[static_cast<std::size_t>(info.index)];
    const std::string tex_where = "/textures/" + std::to_string(info.index);
    const std::string path = image_file(model, tex.source, file, tex_where + "/source", d);
    if (path.empty()) return nullptr;
    auto node = ir_map(file);
    ir_set(*node, "type", ir_string("image", file));
    ir_set(*node, "file", ir_string(path, file));
    // Base colour and emissive textures are sRGB-encoded, metallic-roughness ones linear (glTF
    // 2.0 §3.9.2, §3.9.3, §3.9.5).
    ir_set(*node, "colorspace", ir_string(colorspace, file));
    ir_set(*node, "tint", ir_color(tint, file));
    int tex_coord = info.texCoord;
    if (const tinygltf::Value* t = find_extension(info.extensions, "KHR_texture_transform")) {
        const tinygltf::Value& ext = *t;
        if (ext.Has("offset") && ext.Get("offset").IsArray() && ext.Get("offset").ArrayLen() == 2) {
            ir_set(*node, "offset_u",
                   ir_number(ext.Get("offset").Get(0).GetNumberAsDouble(), file));
            ir_set(*node, "offset_v",
                   ir_number(ext.Get("offset").Get(1).GetNumberAsDouble(), file));
        }
        if (ext.Has("scale") && ext.Get("scale").IsArray() && ext.Get("scale").ArrayLen() == 2) {
            ir_set(*node, "scale_u", ir_number(ext.Get("scale").Get(0).GetNumberAsDouble(), file));
            ir_set(*node, "scale_v", ir_number(ext.Get("scale").Get(1).GetNumberAsDouble(), file));
        }
        ir_set(*node, "rotation", ir_number(ext_number(ext, "rotation", 0.0) * 180.0 / k_pi, file));
        tex_coord = static_cast<int>(ext_number(ext, "texCoord", tex_coord));
    }
    if (tex_coord != 0)
        warnings.push_back(where + ": uses TEXCOORD_" + std::to_string(tex_coord) +
                           "; only TEXCOORD_0 is imported, so it is used instead");
    if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) < model.samplers.size()) {
        const tinygltf::Sampler& s = model.samplers[static_cast<std::size_t>(tex.sampler)];
        // §3.8.4 (Samplers): wrapS and wrapT apply to u and v each; OIIO's TextureOpt wraps
        // s and t separately, MIRRORED_REPEAT as its WrapMirror.
        const auto mode = [](int wrap) {
            return wrap == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? "clamp"
                   : wrap == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? "mirror"
                                                                   : "periodic";
        };
        if (s.wrapS == s.wrapT) {
            if (s.wrapS != TINYGLTF_TEXTURE_WRAP_REPEAT)
                ir_set(*node, "wrap", ir_string(mode(s.wrapS), file));
        } else {
            ir_set(*node, "wrap_u", ir_string(mode(s.wrapS), file));
            ir_set(*node, "wrap_v", ir_string(mode(s.wrapT), file));
        }
        if (s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
            ir_set(*node, "filter", ir_string("closest", file));
    }
    return node;
}

} // namespace

double roughness_to_exponent(double roughness) {
    const double alpha = roughness * roughness;
    if (!(alpha > 0.0)) return 1e6;
    return std::clamp(2.0 / (alpha * alpha) - 2.0, 0.0, 1e6);
}

double volume_transmittance(double c, double d) {
    if (!(d > 0.0) || std::isinf(d) || c >= 1.0) return 1.0;
    if (!(c > 0.0)) return 0.0;
    return std::exp(std::log(c) / d);
}

namespace {

// A glTF material with KHR_materials_transmission: hall, the material with a refracted ray
// (docs/gltf.md "Transmissive materials").
void map_transmissive(ir::Node& node, const tinygltf::Material& m, const Color& base,
                      const ir::NodePtr& base_texture, double metallic, double roughness,
                      double ior, double transmission, const std::string& file) {
    const tinygltf::Value none;
    const tinygltf::Value* vol_ext = find_extension(m.extensions, "KHR_materials_volume");
    const tinygltf::Value* spec_ext = find_extension(m.extensions, "KHR_materials_specular");
    const double specular = clamp01(ext_number(spec_ext ? *spec_ext : none, "specularFactor", 1.0));
    const Color specular_color =
        clamp01(ext_color(spec_ext ? *spec_ext : none, "specularColorFactor", Color(1.0f)));
    const Color attenuation = ext_color(vol_ext ? *vol_ext : none, "attenuationColor", Color(1.0f));
    const double distance = ext_number(vol_ext ? *vol_ext : none, "attenuationDistance",
                                       std::numeric_limits<double>::infinity());
    const double exponent = roughness_to_exponent(roughness);
    // Fresnel from the ior, scaled by KHR_materials_specular's factor and colour; light not
    // reflected is diffused, or transmitted (tinted by the base colour, KHR_materials_transmission
    // "Transmission") in the proportion transmissionFactor.
    ir_set(node, "type", ir_string("hall", file));
    ir_set(node, "exponent", ir_number(exponent, file));
    ir_set(node, "color", base_texture ? base_texture : ir_color(base, file));
    ir_set(node, "fresnel", ir_string("dielectric", file));
    ir_set(node, "ior", ir_number(ior, file));
    ir_set(node, "specular", ir_color(specular_color * static_cast<float>(specular), file));
    ir_set(node, "diffuse", ir_number((1.0 - metallic) * (1.0 - transmission), file));
    ir_set(node, "transmission", ir_color(base * static_cast<float>(transmission), file));
    ir_set(node, "transmission_exponent", ir_number(exponent, file));
    Color t;
    for (int i = 0; i < 3; ++i)
        t[i] = static_cast<float>(volume_transmittance(attenuation[i], distance));
    ir_set(node, "transmittance", ir_color(t, file));
}

} // namespace

GltfMaterial map_material(const tinygltf::Model& model, int index, const std::string& file,
                          std::vector<std::string>& warnings, Diagnostics& d) {
    const tinygltf::Material& m = model.materials[static_cast<std::size_t>(index)];
    const std::string where = "/materials/" + std::to_string(index);
    GltfMaterial out;
    out.name = m.name.empty() ? "material" + std::to_string(index) : m.name;
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;

    Color base(1.0f);
    for (std::size_t i = 0; i < 3 && i < pbr.baseColorFactor.size(); ++i)
        base[static_cast<int>(i)] = static_cast<float>(pbr.baseColorFactor[i]);
    base = clamp01(base);
    const double metallic = clamp01(pbr.metallicFactor);
    const double roughness = clamp01(pbr.roughnessFactor);

    const tinygltf::Value none;
    const tinygltf::Value* ior_ext = find_extension(m.extensions, "KHR_materials_ior");
    const tinygltf::Value* tr_ext = find_extension(m.extensions, "KHR_materials_transmission");
    const tinygltf::Value* vol_ext = find_extension(m.extensions, "KHR_materials_volume");
    const tinygltf::Value* spec_ext = find_extension(m.extensions, "KHR_materials_specular");
    const tinygltf::Value* strength_ext =
        find_extension(m.extensions, "KHR_materials_emissive_strength");
    // KHR_materials_ior: default 1.5; glint's dielectric Fresnel needs an index >= 1.
    const double ior = std::clamp(ext_number(ior_ext ? *ior_ext : none, "ior", 1.5), 1.0, 1e3);
    const double transmission =
        clamp01(ext_number(tr_ext ? *tr_ext : none, "transmissionFactor", 0.0));

    auto node = ir_map(file);
    const std::string base_where = where + "/pbrMetallicRoughness/baseColorTexture";
    ir::NodePtr base_texture;
    if (pbr.baseColorTexture.index >= 0)
        base_texture =
            texture_node(model, pbr.baseColorTexture, base, k_srgb, file, base_where, warnings, d);
    // Transmission is the dielectric's (glTF Appendix B: the metal BRDF has none).
    const bool transmissive = transmission > 0.0 && metallic < 0.5;
    if (transmissive) {
        map_transmissive(*node, m, base, base_texture, metallic, roughness, ior, transmission,
                         file);
        if (pbr.metallicRoughnessTexture.index >= 0)
            warnings.push_back(where + "/pbrMetallicRoughness/metallicRoughnessTexture: ignored "
                                       "on a transmissive material (the factors are used)");
    } else {
        // glTF 2.0 Appendix B, metallic-roughness: the `pbr` material is that model.
        ir_set(*node, "type", ir_string("pbr", file));
        ir_set(*node, "base_color", base_texture ? base_texture : ir_color(base, file));
        ir_set(*node, "metallic", ir_number(metallic, file));
        ir_set(*node, "roughness", ir_number(roughness, file));
        ir_set(*node, "ior", ir_number(ior, file));
        if (pbr.metallicRoughnessTexture.index >= 0) {
            // Linear data: roughness in G, metalness in B (§3.9.3), times the factors (pbr
            // multiplies them).
            ir::NodePtr mr =
                texture_node(model, pbr.metallicRoughnessTexture, Color(1.0f), k_linear, file,
                             where + "/pbrMetallicRoughness/metallicRoughnessTexture", warnings, d);
            if (mr) ir_set(*node, "metallic_roughness", mr);
        }
        if (spec_ext) {
            ir_set(*node, "specular",
                   ir_number(clamp01(ext_number(*spec_ext, "specularFactor", 1.0)), file));
            Color sc = ext_color(*spec_ext, "specularColorFactor", Color(1.0f));
            for (int i = 0; i < 3; ++i)
                sc[i] = std::isfinite(sc[i]) ? std::clamp(sc[i], 0.0f, 1e3f) : 1.0f;
            ir_set(*node, "specular_color", ir_color(sc, file));
        }
        // emissive = emissiveFactor × emissiveTexture (§3.9.5) × KHR_materials_emissive_strength's
        // emissiveStrength (default 1): a pixel value in glint's units, which are cd/m² for
        // glTF's lights (docs/gltf.md "Lights").
        Color emission(0.0f);
        for (std::size_t i = 0; i < 3 && i < m.emissiveFactor.size(); ++i)
            emission[static_cast<int>(i)] = static_cast<float>(m.emissiveFactor[i]);
        emission = clamp01(emission);
        double strength = ext_number(strength_ext ? *strength_ext : none, "emissiveStrength", 1.0);
        if (!std::isfinite(strength) || strength < 0.0) strength = 1.0;
        if (emission.max_band() * strength > 1e3) {
            // The image texture's tint is limited to 10³.
            strength = 1e3 / emission.max_band();
            warnings.push_back(where + "/extensions/KHR_materials_emissive_strength: limited so "
                                       "that the emission is at most 1000");
        }
        emission = emission * static_cast<float>(strength);
        if (emission.max_band() > 0.0f) {
            ir::NodePtr e;
            if (m.emissiveTexture.index >= 0)
                e = texture_node(model, m.emissiveTexture, emission, k_srgb, file,
                                 where + "/emissiveTexture", warnings, d);
            ir_set(*node, "emission", e ? e : ir_color(emission, file));
        }
        if (transmission > 0.0)
            warnings.push_back(where + ": transmission on a metal (metallicFactor >= 0.5) is "
                                       "ignored");
        if (m.alphaMode == "MASK" || m.alphaMode == "BLEND") {
            // §3.9.4 "Alpha Coverage": alpha = baseColorFactor's fourth component × the base
            // colour texture's alpha channel (linear).
            const bool mask = m.alphaMode == "MASK";
            const double alpha =
                pbr.baseColorFactor.size() >= 4 ? clamp01(pbr.baseColorFactor[3]) : 1.0;
            ir_set(*node, "alpha_mode", ir_string(mask ? "mask" : "blend", file));
            if (mask) ir_set(*node, "alpha_cutoff", ir_number(clamp01(m.alphaCutoff), file));
            ir::NodePtr a;
            if (pbr.baseColorTexture.index >= 0) {
                std::vector<std::string> repeated; // the base colour texture's, said once
                a = texture_node(model, pbr.baseColorTexture, Color(static_cast<float>(alpha)),
                                 k_linear, file, base_where, repeated, d);
                if (a) ir_set(*a, "channels", ir_string("alpha", file));
            }
            ir_set(*node, "alpha", a ? a : ir_color(Color(static_cast<float>(alpha)), file));
        }
    }
    if (m.normalTexture.index >= 0) warnings.push_back(where + "/normalTexture: ignored");
    if (m.occlusionTexture.index >= 0) warnings.push_back(where + "/occlusionTexture: ignored");
    if (transmissive) {
        if (m.emissiveTexture.index >= 0) warnings.push_back(where + "/emissiveTexture: ignored");
        for (double e : m.emissiveFactor)
            if (e != 0.0) {
                warnings.push_back(where + "/emissiveFactor: ignored on a transmissive material "
                                           "(hall has no emission)");
                break;
            }
    }
    if (m.alphaMode != "OPAQUE" &&
        (transmissive || (m.alphaMode != "MASK" && m.alphaMode != "BLEND")))
        warnings.push_back(where + "/alphaMode: " + m.alphaMode + " is rendered as OPAQUE");
    for (const char* ext : {"KHR_materials_transmission", "KHR_materials_specular"}) {
        const tinygltf::Value* e = find_extension(m.extensions, ext);
        if (e && (e->Has("transmissionTexture") || e->Has("specularTexture") ||
                  e->Has("specularColorTexture")))
            warnings.push_back(where + "/extensions/" + ext + ": textures ignored");
    }
    if (vol_ext && vol_ext->Has("thicknessFactor"))
        warnings.push_back(where + "/extensions/KHR_materials_volume/thicknessFactor: ignored "
                                   "(glint traces the mesh's real thickness)");
    // glTF 2.0 §3.9.2: colour factors are linear, with Rec.709 (sRGB) primaries.
    ir_set(*node, "colorspace", ir_string(k_builtin_lin_rec709, file));
    out.params = node;
    return out;
}

} // namespace glint::gltf
