#pragma once
// The AOVs (arbitrary output variables) a render can write beside its colour and coverage, by
// the names scenes (image.aovs) and `glint render --aov` use, and the EXR channels each one is
// written as. docs/aovs.md defines every one.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class Aov : std::uint8_t {
    depth,
    position,
    normal,
    geometric_normal,
    albedo,
    object_id,
    material_id,
    // One per Hall term (render/integrator.h HallTerm, in its order), and the rest.
    ambient,
    diffuse,
    highlight,
    transmitted_highlight,
    mirror,
    refraction,
    emission,
    background,
    // Cryptomatte (docs/aovs.md "Cryptomatte"): ranked ids and coverages of objects, materials.
    crypto_object,
    crypto_material,
};
constexpr int k_aov_count = 17;

// The scene and command-line name ("depth", "geometric_normal", "transmitted_highlight").
const char* aov_name(Aov aov);
// The AOV of that name; "all" and "hall" are lists, see aov_list.
std::optional<Aov> aov_from_name(std::string_view name);
// The AOVs a name stands for: one, every AOV ("all"), or the eight Hall-term layers ("hall");
// empty if the name is unknown.
std::vector<Aov> aov_list(std::string_view name);
// "depth, position, ..., all, hall": for error messages and help.
std::string aov_names();
// Channels, with OpenEXR's layer.channel naming: Z; P.X/Y/Z; N.X/Y/Z; Ng.X/Y/Z; albedo.R/G/B;
// objectId; materialId; <term>.R/G/B; CryptoObject00.R/G/B/A, CryptoObject01..., and
// CryptoMaterial00... (k_cryptomatte_ranks / 2 layers of R, G, B, A).
std::vector<std::string> aov_channels(Aov aov);
// A first-hit AOV (from one ray through the pixel centre) rather than one of the Hall terms.
inline bool is_first_hit_aov(Aov aov) {
    return aov < Aov::ambient;
}
inline bool is_hall_aov(Aov aov) {
    return aov >= Aov::ambient && aov <= Aov::background;
}
inline bool is_cryptomatte_aov(Aov aov) {
    return aov == Aov::crypto_object || aov == Aov::crypto_material;
}
// "CryptoObject" or "CryptoMaterial": the cryptomatte type name its layers and metadata use.
const char* cryptomatte_type(Aov aov);
// A channel of a cryptomatte layer ("CryptoObject00.R"): ids are bit patterns that a half
// float would destroy, so EXR outputs keep these 32-bit whatever --half says.
bool is_cryptomatte_channel(std::string_view channel);
// The index of a Hall-term AOV's term (HallTerm), for aov >= Aov::ambient.
inline std::size_t hall_term_index(Aov aov) {
    return static_cast<std::size_t>(aov) - static_cast<std::size_t>(Aov::ambient);
}

} // namespace glint
