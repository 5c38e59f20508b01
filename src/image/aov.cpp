#include "glint/image/aov.h"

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
                                                          "background"};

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
                                                           "background"};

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
    const int first = name == "hall" ? static_cast<int>(Aov::ambient) : 0;
    if (name == "all" || name == "hall") {
        for (int i = first; i < k_aov_count; ++i) out.push_back(static_cast<Aov>(i));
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
    case Aov::position:
    case Aov::normal:
    case Aov::geometric_normal:
        return {layer + ".X", layer + ".Y", layer + ".Z"};
    default:
        return {layer + ".R", layer + ".G", layer + ".B"};
    }
}

} // namespace glint
