#include "glint/scene/image_overrides.h"

#include "glint/core/error.h"

namespace glint {

namespace {

void check_range(const std::optional<int>& v, const std::string& what, const char* name) {
    constexpr int k_max = 65536; // the CLI's option range (options.cpp)
    if (v && (*v < 1 || *v > k_max))
        throw Error(ErrorKind::scene, what + ": " + name + " expected an integer in [1, " +
                                          std::to_string(k_max) + "], got " + std::to_string(*v));
}

} // namespace

void apply_image_overrides(ImageDesc& image, const ImageOverrides& overrides,
                           const std::string& what) {
    check_range(overrides.width, what, "width");
    check_range(overrides.height, what, "height");
    check_range(overrides.samples_per_pixel, what, "spp");
    ImageDesc result = image;
    if (overrides.width) result.width = *overrides.width;
    if (overrides.height) result.height = *overrides.height;
    if (overrides.samples_per_pixel) result.samples_per_pixel = *overrides.samples_per_pixel;
    constexpr long long k_max_pixels = 1LL << 28; // the scene format's limit (validate.cpp)
    if (static_cast<long long>(result.width) * result.height > k_max_pixels)
        throw Error(ErrorKind::scene, what + ": " + std::to_string(result.width) + "x" +
                                          std::to_string(result.height) +
                                          " is too large (expected at most 2^28 pixels)");
    image = result;
}

} // namespace glint
