#pragma once
// What a material plugin implements. A material owns its shading model: the integrator asks it
// once per hit, coarsely (architecture: plugins), for
//  - the light it returns toward the viewer from the light sources and the ambient light (its
//    local response), computed with the light-query service the integrator passes in;
//  - a short list of scattered rays (lobes) for the integrator to trace;
// and, when a shadow ray crosses it, for the filter that ray is multiplied by. Its interior (a
// Medium) gives the index of refraction and how light fades inside. The integrator owns
// recursion, depth, the cut-off, the medium stack, shadow rays and the counters, and knows no
// material model. docs/plugins.md ("The material contract") gives the design and why.
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/render/light.h"
#include "glint/render/texture.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace glint {

struct SurfacePoint {
    Vec3f position;           // render space
    Vec3f normal;             // unit shading normal, facing the incoming ray
    Vec3f outgoing;           // unit, towards where the ray came from
    TextureContext texture;   // world position and uv, for textures
    Color vertex_color{1.0f}; // the mesh's per-vertex colour here (glTF COLOR_0), else white
};

// What the ray crosses at a hit, from the integrator's medium stack.
struct Crossing {
    bool entering = true;      // the ray goes into the hit object's interior
    double relative_ior = 1.0; // n_t / n_i
    double outside_ior = 1.0;  // n_i: the index of the medium the ray arrives in
};

// The inside of a material. The integrator keeps a stack of them along each ray and asks the
// innermost one for the attenuation of every segment a ray travels.
class Medium {
  public:
    explicit Medium(double ior) : m_ior(ior) {}
    virtual ~Medium() = default;
    double ior() const { return m_ior; }
    // Fraction of light kept over `distance` travelled inside (distance may be +∞: a ray that
    // leaves the scene from inside), along a camera or secondary ray, or along a shadow ray.
    virtual Color attenuation(double distance, bool shadow_ray) const = 0;

  private:
    double m_ior;
};

// The terms of the local response the integrator asks for (its switches, to see each one on
// its own). A material maps them onto its own model.
struct LocalTerms {
    bool ambient = true;                // light from the ambient term
    bool diffuse = true;                // light scattered diffusely from the sources
    bool highlights = true;             // highlights of the sources, reflected
    bool transmitted_highlights = true; // highlights of the sources seen through the surface
};

// What the integrator offers a material while it shades one hit: the lights as seen from the
// shading point, with shadow rays traced (and their transmittance applied) on request. Each
// answer is cached for the hit, so asking twice costs nothing.
class LightQuery {
  public:
    // The side of the surface a shadow ray leaves from: the incoming ray's side, or the other
    // (through the surface: into the interior when the ray enters it, out of it when it leaves).
    enum class Side : std::uint8_t { front, back };

    virtual std::size_t count() const = 0;
    // Light `j` sampled at the shading point, before shadowing.
    virtual const LightSample& sample(std::size_t j) = 0;
    // Its intensity after shadowing: sample(j).intensity × the shadow ray's transmittance (or
    // unshadowed when the integrator's shadows are off).
    virtual Color arriving(std::size_t j, Side side) = 0;
    // The ambient light I_a of the scene.
    virtual const Color& ambient() const = 0;
    // Which local terms to include.
    virtual const LocalTerms& terms() const = 0;

    virtual ~LightQuery() = default;
};

// One ray the material scatters. The integrator traces it if its kind is switched on, the
// depth allows (when it uses depth) and the ray's accumulated weight × importance reaches the
// cut-off; the radiance found, raised to `radiance_power`, is multiplied by `weight` and added
// to the local response, in list order.
struct Lobe {
    enum class Kind : std::uint8_t { reflection, transmission };
    Vec3d direction;              // unit, leaving the surface
    Color weight;                 // multiplies the traced radiance
    float importance = 0.0f;      // factor on the accumulated weight (adaptive depth control)
    float radiance_power = 1.0f;  // traced radiance raised to this per band before weighting
    Kind kind = Kind::reflection; // which integrator switch governs it
    bool crosses = false;         // passes through the surface: the medium stack changes
    bool uses_depth = true;       // counts as a bounce (false: a straight continuation)
    std::int8_t replaces = -1;    // index of a later lobe that is dropped if this one is traced
};

// A material scatters at most this many rays per hit (Whitted: reflection and refraction;
// POV-Ray: the same, with total internal reflection in place of refraction).
class Lobes {
  public:
    static constexpr std::size_t k_capacity = 4;
    // Adds a lobe; returns its index (lobes beyond the capacity are ignored: returns -1).
    // Inlined: a material adds its lobes on every hit (measured with callgrind on
    // scenes/qa/glass_tir.yaml: 0.3 % fewer render instructions than the call GCC made).
    [[gnu::always_inline]] int add(const Lobe& lobe) {
        if (m_size == k_capacity) return -1;
        std::construct_at(&m_items[m_size], lobe);
        return static_cast<int>(m_size++);
    }
    std::size_t size() const { return m_size; }
    const Lobe& operator[](std::size_t i) const { return m_items[i]; }

    Lobes() {} // leaves m_items unconstructed: entries past m_size are never read
    Lobes(const Lobes& o) : m_size(o.m_size) {
        for (std::size_t i = 0; i < m_size; ++i) std::construct_at(&m_items[i], o.m_items[i]);
    }
    Lobes& operator=(const Lobes& o) {
        for (std::size_t i = 0; i < o.m_size; ++i) std::construct_at(&m_items[i], o.m_items[i]);
        m_size = o.m_size;
        return *this;
    }

  private:
    // A union member, so that making the list (once per hit) does not construct its four
    // entries (issue 15: the integrator's per-hit set-up); add() writes an entry before it is
    // counted.
    union {
        std::array<Lobe, k_capacity> m_items;
    };
    std::size_t m_size = 0;
};

// Everything about one hit that a material shades from.
struct ShadingHit {
    SurfacePoint point;
    Vec3d direction; // unit direction of the incoming ray, in double
    Crossing crossing;
    // The medium the incoming ray travelled through and how far (nullptr: none, the outside),
    // for models that apply attenuation at the surface rather than along the way.
    const Medium* arriving_medium = nullptr;
    double arriving_distance = 0.0;
    // The integrator's cut-off (adaptive depth control), for models that prune their own
    // lobes by a rule of their own as well.
    float cutoff = 0.0f;
};

class Material {
  public:
    virtual ~Material() = default;
    // The light returned toward hit.point.outgoing from the lights and ambient light (local
    // response), and the lobes to trace, added to `lobes`. Called once per hit.
    virtual Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const = 0;
    // The factor a shadow ray's light is multiplied by when it crosses this surface at `point`:
    // 0 for an opaque surface.
    virtual Color shadow_filter(const SurfacePoint& point, const Crossing& crossing) const = 0;
    // The material's interior (nullptr: none; the ray stays in the medium it is in, index 1).
    virtual const Medium* interior() const { return nullptr; }
    // True if the material can ever transmit light: the renderer then traces refraction and
    // attenuated shadow rays, which opaque scenes never pay for.
    virtual bool transmits() const { return false; }
    // True if shading reads the surface parameterisation (uv): hits compute it only then.
    virtual bool uses_uv() const { return false; }
    // True if some texture of the material filters over the pixel footprint
    // (Texture::uses_differentials): the renderer computes ray differentials only then.
    virtual bool uses_differentials() const { return false; }
    // The albedo AOV (docs/aovs.md "albedo"): the colour the material scatters diffusely at
    // `point`, before lighting (its diffuse coefficient times its pigment); 0 when it has none.
    virtual Color albedo(const SurfacePoint& /*point*/) const { return Color(0.0f); }
};

} // namespace glint
