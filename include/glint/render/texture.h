#pragma once
// What a texture plugin implements: a colour at a surface point. Any material colour parameter
// marked texturable takes either a colour or a texture ({type: checker, ...}).
#include "glint/core/color.h"
#include "glint/core/math.h"

namespace glint {

struct TextureContext {
    Vec3d position;           // world space
    float u = 0.0f, v = 0.0f; // surface parameterisation of the shape (see docs/plugins.md)
    // The footprint of one pixel here (ray differentials, Igehy 1999; pbrt-v4 §10.1): how
    // position and uv change per pixel step in x and y. All zero when the scene computes none
    // (no texture filters) or the shape has no ∂p/∂u: point-sample then.
    Vec3d dpdx = Vec3d(0.0), dpdy = Vec3d(0.0); // world units per pixel
    float dudx = 0.0f, dvdx = 0.0f, dudy = 0.0f, dvdy = 0.0f;
};

class Texture {
  public:
    virtual ~Texture() = default;
    virtual Color eval(const TextureContext& context) const = 0;
    // True if eval reads context.u/v: hits then compute the surface parameterisation, which
    // costs a sphere an atan2 and an acos (only textures that read it pay for it).
    virtual bool uses_uv() const { return true; }
    // True if eval reads the footprint (dpdx.. dvdy): the renderer then traces ray
    // differentials, which scenes without such a texture never pay for.
    virtual bool uses_differentials() const { return false; }
    // The unit shading normal this texture turns the unit normal `n` (world directions) into at
    // the context's point when a material uses it as its `normal` (POV-Ray's normal { },
    // reference manual §3.4.6.2). Textures without a normal pattern leave it as it is.
    virtual Vec3d perturb(const TextureContext& context, const Vec3d& n) const {
        (void)context;
        return n;
    }
    // True if perturb() changes normals (a pattern texture); materials reject the others.
    virtual bool perturbs() const { return false; }
    // True if the texture has a value a material can pick the entries of its own map by
    // (select_value(); the povray material's `texture_pattern`, POV-Ray's texture_map).
    virtual bool selects() const { return false; }
    // That value at the context's point: a pattern's value after its wave form, in [0, 1]
    // (glint/render/pattern.h). Only asked of textures whose selects() is true.
    virtual double select_value(const TextureContext& context) const {
        (void)context;
        return 0.0;
    }
};

// A plain colour seen through the texture interface.
class ConstantTexture final : public Texture {
  public:
    explicit ConstantTexture(const Color& c) : m_color(c) {}
    Color eval(const TextureContext&) const override { return m_color; }
    bool uses_uv() const override { return false; }

  private:
    Color m_color;
};

} // namespace glint
