#pragma once
// What an integrator plugin implements, and the services the renderer offers it: ray queries
// against the committed scene, the material and light tables, the background.
#include "glint/accel/ray.h"
#include "glint/core/color.h"
#include "glint/render/fog.h"
#include "glint/render/light.h"
#include "glint/render/material.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace glint {

// One scene query as Embree saw it, kept by `glint render --bare-embree` to trace the same ray
// tree again with no shading (the intersection ceiling, docs/performance.md).
struct RecordedQuery {
    Ray ray;
    enum class Kind : std::uint8_t { closest, occluded, probe } kind = Kind::closest;
};

struct RayCounters {
    std::uint64_t camera = 0;
    std::uint64_t shadow = 0;
    std::uint64_t secondary = 0;
    std::uint64_t invalid = 0;           // rejected before reaching Embree (non-finite, degenerate)
    bool record = false;                 // keep every query in `recorded`
    std::vector<RecordedQuery> recorded; // in the order this tile made them

    RayCounters& operator+=(const RayCounters& o) {
        camera += o.camera;
        shadow += o.shadow;
        secondary += o.secondary;
        invalid += o.invalid;
        recorded.insert(recorded.end(), o.recorded.begin(), o.recorded.end());
        return *this;
    }
};

class SceneQueries {
  public:
    virtual ~SceneQueries() = default;
    // Closest hit; an invalid ray (see is_valid_ray) is counted and reported as a miss.
    virtual Hit intersect(const Ray& ray, RayCounters& counters) const = 0;
    // True if anything lies between tnear and tfar.
    virtual bool occluded(const Ray& ray, RayCounters& counters) const = 0;
    // One any-hit traversal that passes through surfaces whose material may transmit, noting
    // whether it met any: a shadow ray in a scene with glass needs the walk through the
    // transmitting surfaces (intersect with SurfaceFilter::transmissive) only if it did.
    struct Occlusion {
        bool blocked = false;
        bool met_transmissive = false;
    };
    virtual Occlusion occluded_by_opaque(const Ray& ray, RayCounters& counters) const = 0;
};

// A sphere that contains a point, outermost first: the media a camera placed inside glass
// starts in.
struct ContainingSolid {
    std::uint64_t object = 0; // as Hit::object
    std::uint32_t material = 0;
};

struct ShadingScene {
    const SceneQueries* queries = nullptr;
    const std::vector<std::unique_ptr<Material>>* materials = nullptr;
    const std::vector<std::unique_ptr<Light>>* lights = nullptr;
    Color background;
    const Texture* sky = nullptr; // looked up by direction instead of `background`, if set
    const Fog* fog = nullptr;     // blended into every ray outside objects, if set
    // Some material transmits: integrators need refraction rays, a medium stack and attenuated
    // shadow rays only then.
    bool has_transmission = false;
    Vec3d render_origin;                       // world = render + render_origin, for textures
    std::vector<ContainingSolid> camera_media; // solids containing the camera position
    // Some material filters textures: camera rays carry differentials (Ray::differential) and
    // integrators pass them on to the rays they scatter (glint/render/ray_differential.h).
    bool uses_differentials = false;

    // What a ray that hits nothing sees, arriving along the unit `direction`: the sky texture at
    // the point `direction` of the unit sphere (POV-Ray's sky_sphere: its pigment evaluated at
    // the normalised ray direction, reference manual §3.4.3.4), with uv as a sphere hit's
    // (u = 1/2 + atan2(z, x)/2π, v = acos(y)/π), or else the background colour.
    Color miss(const Vec3d& direction) const {
        if (!sky) return background;
        TextureContext at{direction, 0.0f, 0.0f};
        if (sky->uses_uv()) {
            constexpr double pi = 3.141592653589793;
            at.u = static_cast<float>(0.5 + std::atan2(direction.z, direction.x) / (2.0 * pi));
            at.v = static_cast<float>(std::acos(std::clamp(direction.y, -1.0, 1.0)) / pi);
        }
        return sky->eval(at);
    }

    SurfacePoint surface_point(const Hit& hit, const Vec3f& normal, const Vec3f& outgoing) const {
        return SurfacePoint{hit.position, normal, outgoing,
                            TextureContext{hit.precise_position + render_origin, hit.u, hit.v},
                            hit.vertex_color};
    }
};

// The radiance of a camera ray split by the terms of Hall's model (architecture: the
// illumination model) at the camera hit, plus the surface's own light (the local response with
// every term off: emission) and what reaches the camera without leaving a surface there
// (background, sky, fog's own light): the eight add up to the radiance up to float rounding.
// Whatever arrives through a reflection lobe goes whole into `mirror`, through a transmission
// lobe into `refraction`, whatever happens below. docs/aovs.md defines each one.
enum class HallTerm : std::uint8_t {
    ambient,
    diffuse,
    highlight,             // specular reflection of lights
    transmitted_highlight, // specular transmission of lights
    mirror,
    refraction,
    emission,
    background,
};
constexpr std::size_t k_hall_term_count = 8;
using HallTerms = std::array<Color, k_hall_term_count>;

class Integrator {
  public:
    virtual ~Integrator() = default;
    // Radiance arriving along a camera ray (scene-linear).
    virtual Color radiance(const Ray& ray, const ShadingScene& scene,
                           RayCounters& counters) const = 0;
    // The same radiance for the film: also says whether the ray hit a surface the camera sees
    // (coverage alpha), and, when `terms` is set, splits the radiance by Hall term. The default,
    // for integrators that do not implement it, spends one more query on `hit` and puts the
    // whole radiance into HallTerm::background.
    virtual Color camera_radiance(const Ray& ray, const ShadingScene& scene, RayCounters& counters,
                                  bool& hit, HallTerms* terms) const {
        hit = scene.queries->occluded(ray, counters);
        const Color c = radiance(ray, scene, counters);
        if (terms) {
            terms->fill(Color(0.0f));
            (*terms)[static_cast<std::size_t>(HallTerm::background)] = c;
        }
        return c;
    }
};

} // namespace glint
