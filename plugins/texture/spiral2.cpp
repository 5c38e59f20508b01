// Texture `spiral2`: POV-Ray's spiral2 pattern (reference manual §3.4.7.1.26), a double spiral
// about the z axis with `arms` arms, triangle wave by default. The manual gives no formula;
// measured on POV-Ray 3.7 with `#debug` of `function { pigment { spiral2 N ramp_wave … } }`
// (2,160 points on the plane z = 0 and 400 random points in [-3, 3]³ for 1, 2 and 3 arms, 200
// for −2.5 and 300 for 2.5; every value within 1e-5, POV-Ray's float print):
//   v = T(r) + T(r + n·(θ/2π + 1/4) + z),  T(x) = 1 − |2·frac(x) − 1|,
// r = √(x² + y²), θ = atan2(y, x), n = the integer part of `arms` (2.5 renders as 2, −2.5 as −2).
// The second term is spiral1's screw (plugins/texture/spiral1.cpp) folded; adding the fold of r
// alone gives the second family of arms. v, in [0, 2], is the raw value: frequency and phase act
// on it unwrapped (frequency 1.5 and −0.7 at 200 points, within 2e-5; docs/povray-compat.md
// "Frequency"), and the wave form wraps it.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

// The unit triangle wave: 0 at integers, 1 half-way between.
double fold(double x) {
    const double f = x - std::floor(x);
    return 1.0 - std::fabs(2.0 * f - 1.0);
}

class Spiral2Texture final : public PatternTexture {
  public:
    explicit Spiral2Texture(const ParamValues& p)
        : PatternTexture(p), m_arms(std::trunc(p.number("arms"))) {}
    double value(const Vec3d& p) const override {
        constexpr double two_pi = 6.28318530717958647692;
        const double r = std::sqrt(p.x * p.x + p.y * p.y);
        const double screw = r + m_arms * (std::atan2(p.y, p.x) / two_pi + 0.25) + p.z;
        return fold(r) + fold(screw);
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
    return std::make_unique<Spiral2Texture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("spiral2", "Spiral2: a double spiral about the z axis.", k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
