// Texture `radial`: POV-Ray's radial pattern (reference manual §3.4.7.1.22). The angle about the y
// axis in turns, 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z (measured: atan2(-z, x) / 2π wrapped
// into [0, 1)). The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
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
        const double t = std::atan2(-p.z, p.x) / two_pi;
        return t < 0.0 ? t + 1.0 : t;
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
