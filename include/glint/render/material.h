#pragma once
// What a material plugin implements. The call is coarse (architecture: plugins): a material is
// asked once per hit for the coefficients of Hall's illumination model at that point; the
// integrator evaluates the per-light and recursive terms from them:
//
//   I = k_sr Σ_j I_j F(θ_h,j) (N·H_j)^n            specular reflection of lights
//     + k_st Σ_j I_j (1 − F(θ_j)) (T·L_j)^n'       specular transmission of lights
//     + k_dr F_dr Σ_j I_j (N·L_j)                  diffuse
//     + k_sr F(θ_R) I_R T^Δ                        mirror reflection of the scene
//     + k_st (1 − F(θ_T)) I_T T^Δ                  refraction through the surface
//     + k_dr F_dr I_a                              ambient
//
// (Hall & Greenberg, "A Testbed for Realistic Image Synthesis", IEEE CG&A 3(8), 1983.)
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/render/fresnel.h"
#include "glint/render/texture.h"

namespace glint {

struct SurfacePoint {
    Vec3f position;         // render space
    Vec3f normal;           // unit, facing the incoming ray
    Vec3f outgoing;         // unit, towards where the ray came from
    TextureContext texture; // world position and uv, for textures
};

// POV-Ray 3.7's pigment/finish/interior (povray-3.7.md §3–4), for materials that reproduce
// POV-Ray exactly; the integrator then follows POV-Ray's bounce algorithm (§3.5) for the hit.
struct PovrayFinish {
    Color pigment{1.0f};   // C
    float filter = 0.0f;   // f
    float transmit = 0.0f; // t
    Color ambient{0.1f};   // k_a (× the ambient light)
    Color emission{0.0f};
    float diffuse = 0.6f, brilliance = 1.0f;
    float phong = 0.0f, phong_size = 40.0f;
    float specular = 0.0f, roughness = 0.05f;
    float metallic = 0.0f; // highlight tint
    Color reflection_min{0.0f}, reflection_max{0.0f};
    float reflection_falloff = 1.0f;
    bool reflection_fresnel = false;
    float reflection_metallic = 0.0f;
    float reflection_exponent = 1.0f;
    bool conserve_energy = false;
    // interior
    double fade_distance = 0.0, fade_power = 0.0;
    Color fade_color{0.0f};
};

struct SurfaceResponse {
    Color ambient;                       // multiplies the ambient light I_a (k_dr·F_dr for Hall)
    Color diffuse;                       // k_dr·F_dr
    Color specular;                      // k_sr: light highlights and the mirror ray
    float specular_exponent = 50.0f;     // n, on N·H (Blinn's half vector)
    Color transmission;                  // k_st: transmitted highlights and the refracted ray
    float transmission_exponent = 50.0f; // n', on T·L (T: the refracted view ray)
    Fresnel fresnel;                     // F; transmission uses 1 − F
    double ior = 1.0;                    // index of the medium behind the surface
    Color transmittance{1.0f};           // of that medium, per unit distance (Beer–Lambert)
    bool is_povray = false;              // use `povray` (and ior) with POV-Ray's semantics instead
    PovrayFinish povray;
};

class Material {
  public:
    virtual ~Material() = default;
    virtual SurfaceResponse at(const SurfacePoint& point) const = 0;
    // True if the material can ever transmit light (k_st > 0): the renderer then traces
    // refraction and attenuated shadow rays, which opaque scenes never pay for.
    virtual bool transmits() const { return false; }
};

} // namespace glint
