// Texture `granite`: POV-Ray's granite pattern (reference manual §3.4.7.1.14). A 1/f fractal of the
// noise ("simple 1/f fractal noise"): Perlin's turbulence Σ 2^-i·|2·noise(2^i·4p) - 1| over 6
// octaves, clamped to [0, 1]; the factor 4 and the octave count are guesses, not measured
// (docs/povray-compat.md). The value is then mapped by the shared pattern modifiers
// (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

class GraniteTexture final : public PatternTexture {
  public:
    explicit GraniteTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        return std::min(1.0, turbulence_sum(p * 4.0, 6, 0.5, 2.0));
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<GraniteTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("granite",
                          "Granite: a 1/f fractal of the noise (Perlin's turbulence), in [0, 1].",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
