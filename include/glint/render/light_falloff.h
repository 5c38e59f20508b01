#pragma once
// Distance falloff shared by the light plugins.
#include <cmath>

namespace glint {

// POV-Ray's light fade (povray-3.7.md §2): I·2/(1 + (d/fade_distance)^fade_power), applied only
// when fade_power > 0 and |fade_distance| > 1e-10; 2 at the light, 1 at d = fade_distance.
inline double povray_light_fade(double d, double fade_distance, double fade_power) {
    if (!(fade_power > 0.0) || !(std::fabs(fade_distance) > 1e-10)) return 1.0;
    // fade_power 1 (linear fade) skips the pow: pow(x, 1) is x exactly.
    const double x = d / fade_distance;
    return 2.0 / (1.0 + (fade_power == 1.0 ? x : std::pow(x, fade_power)));
}

} // namespace glint
