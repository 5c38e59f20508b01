// Directional light (POV-Ray's `parallel`): the same direction and intensity everywhere, shadow
// rays of unbounded length. POV-Ray stops parallel-light shadow rays at the plane through its
// light position; glint has no position for this light, so objects "behind" it still shadow.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/light_params.h"

namespace {

using namespace glint;

class DirectionalLight final : public Light {
  public:
    DirectionalLight(const Vec3f& towards_light, const Color& intensity)
        : m_towards_light(towards_light), m_intensity(intensity) {}

    LightSample sample(const Vec3f&) const override {
        LightSample s;
        s.direction = m_towards_light;
        s.intensity = m_intensity;
        return s; // distance stays +infinity
    }

  private:
    Vec3f m_towards_light;
    Color m_intensity;
};

const std::vector<ParamSpec> k_params = {
    {"direction",
     ParamType::vec3,
     Vec3d(0.0, -1.0, 0.0),
     -1e15,
     1e15,
     "direction the light travels in (need not be unit length, must not be zero)",
     {},
     true},
    light_intensity_param(),
};

std::unique_ptr<Light> make(const ParamValues& p, const CreateContext&) {
    const Vec3d d = p.vec3("direction"); // validated non-zero
    return std::make_unique<DirectionalLight>(to_float(-d.normalized()), p.color("intensity"));
}

PluginDescriptor descriptor() {
    return light_plugin(
        "directional",
        "Directional light: one direction everywhere, no falloff (POV-Ray's parallel).", k_params,
        make);
}

} // namespace

GLINT_PLUGIN(descriptor())
