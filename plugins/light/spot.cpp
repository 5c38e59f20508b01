// Spot light with POV-Ray 3.7's cone (povray-3.7.md §2): with cosθ = A·(−L), the factor is 0
// when cosθ ≤ 0, else cosθ^tightness, times the smoothstep s(u) = (3 − 2u)u² with
// u = (cosθ − cos falloff)/(cos radius − cos falloff) between the two cones, and 0 outside the
// falloff cone. Profile `gltf` uses u² instead of s(u), KHR_lights_punctual's angular
// attenuation (README, "Inner and Outer Cone Angles"). Optional POV-Ray distance fade as for point
// lights, or physical inverse square (1/d², as KHR_lights_punctual's spot lights).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/light_falloff.h"
#include "glint/render/light_params.h"

#include <cmath>

namespace {

using namespace glint;

class SpotLight final : public Light {
  public:
    SpotLight(const Vec3f& position, const Vec3f& axis, const Color& intensity, double radius_deg,
              double falloff_deg, double tightness, bool fade, double fade_distance,
              double fade_power, bool inverse_square, bool gltf_profile)
        : m_position(position), m_axis(axis), m_intensity(intensity),
          m_cos_radius(std::cos(radians(radius_deg))),
          m_cos_falloff(std::cos(radians(falloff_deg))), m_tightness(tightness), m_fade(fade),
          m_fade_distance(fade_distance), m_fade_power(fade_power),
          m_inverse_square(inverse_square), m_gltf_profile(gltf_profile) {}

    LightSample sample(const Vec3f& position) const override {
        const Vec3f to_light = m_position - position;
        const float distance = to_light.length();
        LightSample s;
        s.distance = distance;
        // At the light's own position the direction is undefined: no light (as point.cpp).
        if (!(distance > 0.0f)) {
            s.direction = m_axis;
            s.intensity = Color(0.0f);
            return s;
        }
        s.direction = to_light / distance;
        s.intensity =
            m_intensity * static_cast<float>(cone(-s.direction.dot(m_axis)) * fade(distance));
        return s;
    }

  private:
    double cone(double cos_theta) const {
        if (cos_theta <= 0.0) return 0.0;
        double factor = m_tightness > 0.0 ? std::pow(cos_theta, m_tightness) : 1.0;
        if (cos_theta < m_cos_radius) {
            if (cos_theta < m_cos_falloff) return 0.0;
            const double span = m_cos_radius - m_cos_falloff;
            const double u = span > 0.0 ? (cos_theta - m_cos_falloff) / span : 0.0;
            factor *= m_gltf_profile ? u * u : (3.0 - 2.0 * u) * u * u;
        }
        return factor;
    }
    double fade(double d) const {
        if (m_inverse_square) return d > 0.0 ? 1.0 / (d * d) : 0.0;
        return m_fade ? povray_light_fade(d, m_fade_distance, m_fade_power) : 1.0;
    }

    Vec3f m_position, m_axis;
    Color m_intensity;
    double m_cos_radius, m_cos_falloff, m_tightness;
    bool m_fade;
    double m_fade_distance, m_fade_power;
    bool m_inverse_square;
    bool m_gltf_profile;
};

const std::vector<ParamSpec> k_params = {
    {"position", ParamType::vec3, Vec3d(0.0, 1.0, 0.0), -1e15, 1e15, "world position", {}},
    {"point_at", ParamType::vec3, Vec3d(0.0), -1e15, 1e15, "the point the cone's axis aims at", {}},
    light_intensity_param(),
    {"radius",
     ParamType::number,
     30.0,
     0.0,
     180.0,
     "half-angle of the full-intensity cone, degrees",
     {}},
    // Beyond 90: POV-Ray 3.7.0.10 uses radius and falloff as given, through their cosines
    // (lights/laser.pov has falloff 100, and radius 100 with falloff 250; measured on a plane
    // 1 unit away, tightness 0, radius 30: falloff 100 gives 0.5249 where 90 gives 0.4902, 52°
    // off the axis; glint's renders of both match within 1e-3); the cone still ends at cosθ ≤ 0.
    {"falloff",
     ParamType::number,
     45.0,
     0.0,
     360.0,
     "half-angle where the light reaches 0, degrees (beyond 90: only the smoothstep widens)",
     {}},
    {"tightness", ParamType::number, 0.0, 0.0, 1e4, "exponent k of the cosθ^k factor", {}},
    {"fade", ParamType::boolean, false, 0, 0, "apply POV-Ray's distance fade", {}},
    {"fade_distance",
     ParamType::number,
     1.0,
     0.0,
     1e15,
     "fade: distance at which the factor is 1",
     {}},
    {"fade_power", ParamType::number, 2.0, 0.0, 1e3, "fade: exponent", {}},
    {"inverse_square",
     ParamType::boolean,
     false,
     0,
     0,
     "physical 1/d² distance falloff (instead of fade)",
     {}},
    {"profile",
     ParamType::string,
     std::string("povray"),
     0,
     0,
     "blend between the cones: povray (smoothstep), gltf (squared linear, KHR_lights_punctual)",
     {"povray", "gltf"}},
};

std::unique_ptr<Light> make(const ParamValues& p, const CreateContext& ctx) {
    Vec3d axis = p.vec3("point_at") - p.vec3("position");
    if (axis.length() == 0.0) axis = Vec3d(0.0, -1.0, 0.0);
    return std::make_unique<SpotLight>(
        to_float(p.vec3("position") - ctx.render_origin), to_float(axis.normalized()),
        p.color("intensity"), p.number("radius"), std::max(p.number("radius"), p.number("falloff")),
        p.number("tightness"), p.boolean("fade"), p.number("fade_distance"), p.number("fade_power"),
        p.boolean("inverse_square"), p.string("profile") == "gltf");
}

PluginDescriptor descriptor() {
    return light_plugin("spot",
                        "Spot light with POV-Ray's radius/falloff/tightness cone; it lights "
                        "nothing at its own position.",
                        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
