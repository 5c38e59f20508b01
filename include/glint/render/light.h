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
    // A fill light (POV-Ray's `shadowless`, povray-3.7.md §2): it casts no shadows and lights
    // only the diffuse term, adding no highlights. Set by the renderer, not by plugins.
    bool shadowless = false;
};

class Light {
  public:
    virtual ~Light() = default;
    virtual LightSample sample(const Vec3f& position) const = 0;

    // Every light type takes the parameter `shadowless` (added by the registry, applied by the
    // instantiate stage), so plugins need not know about it.
    bool shadowless() const { return m_shadowless; }
    void set_shadowless(bool on) { m_shadowless = on; }

  private:
    bool m_shadowless = false;
};

} // namespace glint
