#pragma once
// Asks a material plugin directly, through the material contract, what it returns at one hit:
// a light-query service with fixed, unshadowed lights, and a hit described by its geometry. For
// closed-form tests of a material's model without a scene, a camera or an integrator.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"

#include <vector>

namespace glint::test {

class FixedLights final : public LightQuery {
  public:
    explicit FixedLights(std::vector<LightSample> lights, Color ambient = Color(0.0f))
        : m_lights(std::move(lights)), m_ambient(ambient) {}
    std::size_t count() const override { return m_lights.size(); }
    const LightSample& sample(std::size_t j) override { return m_lights.at(j); }
    Color arriving(std::size_t j, Side) override {
        ++m_shadow_queries;
        return m_lights.at(j).intensity;
    }
    const Color& ambient() const override { return m_ambient; }
    const LocalTerms& terms() const override { return m_terms; }

    LocalTerms m_terms;
    int m_shadow_queries = 0;

  private:
    std::vector<LightSample> m_lights;
    Color m_ambient;
};

// A light of intensity `intensity` in unit direction `to_light`, at infinity.
inline LightSample light_from(const Vec3f& to_light, Color intensity = Color(1.0f)) {
    LightSample s;
    s.direction = to_light.normalized();
    s.intensity = intensity;
    return s;
}

// A hit on the plane z = 0 (normal +z) seen from unit direction `to_viewer`, entering from air
// into an interior of index `ior`.
inline ShadingHit hit_on_plane(const Vec3d& to_viewer, double ior = 1.5) {
    ShadingHit h;
    h.point.normal = Vec3f(0, 0, 1);
    h.point.outgoing = to_float(to_viewer.normalized());
    h.direction = -to_viewer.normalized();
    h.crossing = Crossing{true, ior, 1.0};
    return h;
}

struct Shaded {
    Color local;
    Lobes lobes;
};

inline Shaded shade(const Material& m, const ShadingHit& hit, FixedLights& lights) {
    Shaded out;
    out.local = m.shade(hit, lights, out.lobes);
    return out;
}

} // namespace glint::test
