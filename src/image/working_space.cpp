#include "glint/image/working_space.h"

#include <cmath>

namespace glint {

namespace {

// IEC 61966-2-1 sRGB electro-optical transfer function.
double srgb_decode(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

} // namespace

void decode_working_space(Film& film, const ImageDesc& image) {
    using WS = ImageDesc::WorkingSpace;
    if (image.working_space == WS::linear) return;
    for (float& v : film.rgb) {
        const double a = std::abs(static_cast<double>(v));
        const double d =
            image.working_space == WS::srgb ? srgb_decode(a) : std::pow(a, image.working_gamma);
        v = static_cast<float>(std::copysign(d, static_cast<double>(v)));
    }
}

} // namespace glint
