// Texture `radial`: POV-Ray's radial pattern (reference manual §3.4.7.1.22). The angle about the y
// axis in turns, 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z (measured: atan2(-z, x) / 2π wrapped
// into [0, 1)). The raw value, the one frequency and phase act on, runs from 0.25 just past -z
// round to 1.25 at -z (measured at 200 points under frequency 1.5 and −0.7: a cut at -z and
// values [0.25, 1.25) fit within 1e-5, a cut at +x fits no frequency but 1; docs/povray-compat.md
// "Frequency"). The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class RadialTexture final : public PatternTexture {
  public:
    explicit RadialTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        constexpr double two_pi = 6.28318530717958647692;
        if (p.x == 0.0 && p.z == 0.0) return 0.0; // on the axis: POV-Ray's value is not measured
        const double t = std::atan2(-p.z, p.x) / two_pi - 0.25; // 0 at -z, in [-0.75, 0.25]
        return (t < 0.0 ? t + 1.0 : t) + 0.25;
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<RadialTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("radial", "Radial: the angle about the y axis, one turn from 0 to 1.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
