#include "glint/image/aov.h"

#include "glint/image/cryptomatte.h"

#include <array>

namespace glint {

namespace {

constexpr std::array<const char*, k_aov_count> k_names = {"depth",
                                                          "position",
                                                          "normal",
                                                          "geometric_normal",
                                                          "albedo",
                                                          "object_id",
                                                          "material_id",
                                                          "ambient",
                                                          "diffuse",
                                                          "highlight",
                                                          "transmitted_highlight",
                                                          "mirror",
                                                          "refraction",
                                                          "emission",
                                                          "background",
                                                          "crypto_object",
                                                          "crypto_material"};

// The layer name of each AOV in EXR files: OpenEXR's standard names where it has them (Z, and
// the common P, N, Ng, albedo; "Interpreting OpenEXR Deep Pixels" and the Technical
// Introduction's "Channel Names"), the AOV's own name otherwise.
constexpr std::array<const char*, k_aov_count> k_layers = {"Z",
                                                           "P",
                                                           "N",
                                                           "Ng",
                                                           "albedo",
                                                           "objectId",
                                                           "materialId",
                                                           "ambient",
                                                           "diffuse",
                                                           "highlight",
                                                           "transmitted_highlight",
                                                           "mirror",
                                                           "refraction",
                                                           "emission",
                                                           "background",
                                                           "CryptoObject",
                                                           "CryptoMaterial"};

} // namespace

const char* aov_name(Aov aov) {
    return k_names[static_cast<std::size_t>(aov)];
}

std::optional<Aov> aov_from_name(std::string_view name) {
    for (int i = 0; i < k_aov_count; ++i)
        if (name == k_names[static_cast<std::size_t>(i)]) return static_cast<Aov>(i);
    return std::nullopt;
}

std::vector<Aov> aov_list(std::string_view name) {
    std::vector<Aov> out;
    if (name == "all") {
        for (int i = 0; i < k_aov_count; ++i) out.push_back(static_cast<Aov>(i));
    } else if (name == "hall") {
        for (int i = static_cast<int>(Aov::ambient); i <= static_cast<int>(Aov::background); ++i)
            out.push_back(static_cast<Aov>(i));
    } else if (const auto a = aov_from_name(name)) {
        out.push_back(*a);
    }
    return out;
}

std::string aov_names() {
    std::string s;
    for (const char* n : k_names) s += std::string(n) + ", ";
    return s + "all, hall";
}

std::vector<std::string> aov_channels(Aov aov) {
    const std::string layer = k_layers[static_cast<std::size_t>(aov)];
    switch (aov) {
    case Aov::depth:
    case Aov::object_id:
    case Aov::material_id:
        return {layer};
    case Aov::crypto_object:
    case Aov::crypto_material: {
        // Specification, "Channel contents": {type}NN.R/B the ids of ranks 2·NN and 2·NN + 1,
        // .G/.A their coverages.
        std::vector<std::string> out;
        for (int l = 0; l < k_cryptomatte_ranks / 2; ++l) {
            const std::string name = layer + (l < 10 ? "0" : "") + std::to_string(l);
            for (const char* c : {".R", ".G", ".B", ".A"}) out.push_back(name + c);
        }
        return out;
    }
    case Aov::position:
    case Aov::normal:
    case Aov::geometric_normal:
        return {layer + ".X", layer + ".Y", layer + ".Z"};
    default:
        return {layer + ".R", layer + ".G", layer + ".B"};
    }
}

const char* cryptomatte_type(Aov aov) {
    return k_layers[static_cast<std::size_t>(aov)];
}

bool is_cryptomatte_channel(std::string_view channel) {
    return channel.starts_with("CryptoObject") || channel.starts_with("CryptoMaterial");
}

} // namespace glint
