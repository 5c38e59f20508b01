// Point light. Distance falloff: none (POV-Ray's default light_source), POV-Ray's fade
// (I·2 / (1 + (d/fade_distance)^fade_power), povray-3.7.md §2) or physical inverse square.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/light_falloff.h"
#include "glint/render/light_params.h"

#include <cmath>

namespace {

using namespace glint;

enum class Falloff { none, pov_fade, inverse_square };

class PointLight final : public Light {
  public:
    PointLight(const Vec3f& position, const Color& intensity, Falloff falloff, double fade_distance,
               double fade_power)
        : m_position(position), m_intensity(intensity), m_falloff(falloff),
          m_fade_distance(fade_distance), m_fade_power(fade_power) {}

    LightSample sample(const Vec3f& position) const override {
        const Vec3f to_light = m_position - position;
        const float distance = to_light.length();
        LightSample s;
        s.distance = distance;
        // A light at the shading point (distance 0, or below float resolution) has no
        // direction, so it lights nothing there: any choice of L would be arbitrary (before,
        // L = +y lit such points fully). docs/plugins.md, docs/extremes.md.
        if (!(distance > 0.0f)) {
            s.direction = Vec3f(0.0f, 1.0f, 0.0f);
            s.intensity = Color(0.0f);
            return s;
        }
        s.direction = to_light / distance;
        s.intensity = m_intensity * static_cast<float>(attenuation(distance));
        return s;
    }

  private:
    double attenuation(double d) const {
        switch (m_falloff) {
        case Falloff::none:
            return 1.0;
        case Falloff::pov_fade:
            return povray_light_fade(d, m_fade_distance, m_fade_power);
        case Falloff::inverse_square:
            return d > 0.0 ? 1.0 / (d * d) : 0.0;
        }
        return 1.0;
    }

    Vec3f m_position;
    Color m_intensity;
    Falloff m_falloff;
    double m_fade_distance, m_fade_power;
};

const std::vector<ParamSpec> k_params = {
    {"position", ParamType::vec3, Vec3d(0.0), -1e15, 1e15, "world position", {}},
    light_intensity_param(),
    {"falloff",
     ParamType::string,
     std::string("none"),
     0,
     0,
     "distance falloff: none, pov (POV-Ray fade), inverse_square",
     {"none", "pov", "inverse_square"}},
    {"fade_distance",
     ParamType::number,
     1.0,
     0.0,
     1e15,
     "pov falloff: distance at which the factor is 1",
     {}},
    {"fade_power", ParamType::number, 2.0, 0.0, 1e3, "pov falloff: exponent", {}},
};

std::unique_ptr<Light> make(const ParamValues& p, const CreateContext& ctx) {
    const std::string& f = p.string("falloff");
    const Falloff falloff = f == "pov"              ? Falloff::pov_fade
                            : f == "inverse_square" ? Falloff::inverse_square
                                                    : Falloff::none;
    return std::make_unique<PointLight>(to_float(p.vec3("position") - ctx.render_origin),
                                        p.color("intensity"), falloff, p.number("fade_distance"),
                                        p.number("fade_power"));
}

PluginDescriptor descriptor() {
    return light_plugin(
        "point",
        "Point light; no falloff by default (as POV-Ray), or POV-Ray fade, or 1/d²; it lights "
        "nothing at its own position (distance 0: no direction).",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
