#pragma once
// What a light plugin implements: from a shading point, where the light is and what arrives.
#include "glint/core/color.h"
#include "glint/core/math.h"

#include <limits>

namespace glint {

struct LightSample {
    Vec3f direction; // unit, from the shading point towards the light
    float distance = std::numeric_limits<float>::infinity(); // to the light, along direction
    Color intensity;                                         // I_j before shadowing
};

class Light {
  public:
    virtual ~Light() = default;
    virtual LightSample sample(const Vec3f& position) const = 0;
};

} // namespace glint
