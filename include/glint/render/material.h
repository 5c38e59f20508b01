#pragma once
// What a material plugin implements. The call is coarse (architecture: plugins): a material is
// asked once per hit for its coefficients at that point, never once per light per term. The
// shading issue extends SurfaceResponse with the remaining Whitted/Hall coefficients.
#include "glint/core/color.h"
#include "glint/core/math.h"

namespace glint {

struct SurfacePoint {
    Vec3f position;
    Vec3f normal;   // unit, facing the incoming ray
    Vec3f outgoing; // unit, towards where the ray came from
};

struct SurfaceResponse {
    Color diffuse; // k_dr·F_dr: diffuse reflectance of light sources and ambient light
};

class Material {
  public:
    virtual ~Material() = default;
    virtual SurfaceResponse at(const SurfacePoint& point) const = 0;
};

} // namespace glint
