// Texture `spiral1`: POV-Ray's spiral1 pattern (reference manual §3.4.7.1.25), a spiral winding
// about the z axis like a screw with `arms` arms, triangle wave by default. The manual gives no
// formula; measured on POV-Ray 3.7 (planes z = 0 and z = 0.3, 1 and 3 arms, ramp_wave, 40×40
// samples over [-2, 2]², residual RMSE 2.8e-5, the 16-bit output's rounding):
//   v = r + z + n·frac(θ/2π + 1/4),  r = √(x² + y²), θ = atan2(y, x),
// n the integer part of `arms` (measured: 2.5 renders as 2 and −2.5 as −2, 300 and 200 points).
// v is the raw value, unwrapped: frequency and phase act on it so, with the angle's cut at −y
// (measured at 200 points under frequency 1.5 and −0.7, within 1.1e-4; docs/povray-compat.md
// "Frequency"). POV-Ray's values run about 1e-5 per unit of r + z behind this; not reproduced.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class Spiral1Texture final : public PatternTexture {
  public:
    explicit Spiral1Texture(const ParamValues& p)
        : PatternTexture(p), m_arms(std::trunc(p.number("arms"))) {}
    double value(const Vec3d& p) const override {
        constexpr double two_pi = 6.28318530717958647692;
        const double r = std::sqrt(p.x * p.x + p.y * p.y);
        const double turn = std::atan2(p.y, p.x) / two_pi + 0.25; // 0 at -y, in [-0.25, 0.75]
        return r + p.z + m_arms * (turn < 0.0 ? turn + 1.0 : turn);
    }

  private:
    double m_arms;
};

const std::vector<ParamSpec> k_params =
    with_pattern_params({{"arms",
                          ParamType::number,
                          1.0,
                          -1e6,
                          1e6,
                          "number of arms; its integer part is used, as POV-Ray 3.7 does",
                          {},
                          false,
                          false}},
                        "triangle");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<Spiral1Texture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("spiral1", "Spiral1: a screw-like spiral about the z axis.", k_params,
                          make);
}

} // namespace

GLINT_PLUGIN(descriptor())
