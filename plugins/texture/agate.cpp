// Texture `agate`: POV-Ray's agate pattern (reference manual §3.4.7.1.1: "a banded pattern
// similar to marble but it uses a specialized built-in turbulence function", its amount set by
// `agate_turb`). The manual gives no formula. Measured with POV-Ray 3.7.0.10 (+FE, 400 samples
// along z over 8 units): with agate_turb 0 the value is
//     v = (0.5 + 0.5·sin(2π·1.1·z))^0.77
// to half-float precision (max error 2.4e-4), constant in x and y; `agate` alone renders as
// agate_turb 1. The built-in turbulence is POV-Ray's own noise, which the manual does not give:
// glint shifts z by agate_turb times a signed 1/f sum of its noise over 6 octaves (a guess with
// agate's character and value distribution, not its values: chosen over Perlin's Σ|noise|, whose
// one-sided shift skewed the mean on the plane z = 0 to 0.67 where POV-Ray has 0.54, and over
// twice the amplitude, whose bands broke up; docs/povray-compat.md "Patterns").
// The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

// Σ_{i<6} 2^-i·(2·noise(2^i·p) − 1): a signed 1/f sum, so that bands move both ways.
double signed_fbm(const Vec3d& p) {
    double sum = 0.0, weight = 1.0, scale = 1.0;
    for (int i = 0; i < 6; ++i) {
        sum += weight * (2.0 * noise01(p * scale) - 1.0);
        weight *= 0.5;
        scale *= 2.0;
    }
    return sum;
}

class AgateTexture final : public PatternTexture {
  public:
    AgateTexture(const ParamValues& p) : PatternTexture(p), m_turb(p.number("agate_turb")) {}
    double value(const Vec3d& p) const override {
        constexpr double two_pi = 6.283185307179586;
        const double z = m_turb != 0.0 ? p.z + m_turb * signed_fbm(p) : p.z;
        return std::pow(0.5 + 0.5 * std::sin(two_pi * 1.1 * z), 0.77);
    }

  private:
    double m_turb;
};

const std::vector<ParamSpec> k_params =
    with_pattern_params({{"agate_turb",
                          ParamType::number,
                          1.0,
                          0.0,
                          1e6,
                          "the amount of agate's built-in turbulence (0: straight bands along z)",
                          {},
                          false,
                          false}},
                        "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<AgateTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("agate",
                          "Agate: bands along z, (0.5 + 0.5·sin(2π·1.1·z))^0.77, shifted by a "
                          "built-in turbulence of amount agate_turb.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
