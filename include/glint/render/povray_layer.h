#pragma once
// What the `povray` material asks of a `povray_layer` texture (plugins/texture/povray_layer.cpp)
// besides its pigment: the pigment's filter and transmit where they vary over the surface (a
// pattern whose colours differ in them). Shared by those two plugins only.
#include "glint/render/texture.h"

namespace glint {

class PovrayLayer : public Texture {
  public:
    // (filter, transmit) at the point, or false when they are the layer's constant parameters.
    virtual bool filter_transmit(const TextureContext& context, float& filter,
                                 float& transmit) const = 0;
};

} // namespace glint
