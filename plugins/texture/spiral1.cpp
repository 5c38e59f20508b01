// Texture `spiral1`: POV-Ray's spiral1 pattern (reference manual §3.4.7.1.25), a spiral winding
// about the z axis like a screw with `arms` arms, triangle wave by default. The manual gives no
// formula; measured on POV-Ray 3.7 (planes z = 0 and z = 0.3, 1 and 3 arms, ramp_wave, 40×40
// samples over [-2, 2]², residual RMSE 2.8e-5, the 16-bit output's rounding):
//   v = frac(r + arms·(θ/2π + 1/4) + z),  r = √(x² + y²), θ = atan2(y, x).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class Spiral1Texture final : public PatternTexture {
  public:
    explicit Spiral1Texture(const ParamValues& p) : PatternTexture(p), m_arms(p.number("arms")) {}
    double value(const Vec3d& p) const override {
        constexpr double two_pi = 6.28318530717958647692;
        const double r = std::sqrt(p.x * p.x + p.y * p.y);
        const double t = r + m_arms * (std::atan2(p.y, p.x) / two_pi + 0.25) + p.z;
        return t - std::floor(t);
    }

  private:
    double m_arms;
};

const std::vector<ParamSpec> k_params = with_pattern_params(
    {{"arms", ParamType::number, 1.0, -1e6, 1e6, "number of arms", {}, false, false}}, "triangle");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<Spiral1Texture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("spiral1", "Spiral1: a screw-like spiral about the z axis.", k_params,
                          make);
}

} // namespace

GLINT_PLUGIN(descriptor())
