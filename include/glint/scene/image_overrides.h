#pragma once
// Resolution and sample count chosen at render time (the CLI's --width/--height/--spp, the
// Python module's render() arguments), applied to a loaded scene with the scene format's limits.
#include "glint/scene/scene_desc.h"

#include <optional>
#include <string>

namespace glint {

struct ImageOverrides {
    std::optional<int> width, height, samples_per_pixel;
};

// Each given value must lie in [1, 65536] and the image may hold at most 2^28 pixels (the
// limits of validate.cpp); otherwise throws Error(scene) naming `what` ("options
// --width/--height" for the CLI).
void apply_image_overrides(ImageDesc& image, const ImageOverrides& overrides,
                           const std::string& what);

} // namespace glint
