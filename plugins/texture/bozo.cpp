// Texture `bozo`: POV-Ray's bozo pattern (reference manual §3.4.7.1.3, also spotted and bumps as a
// pigment). Smooth noise in [0, 1]: glint's noise01 (Perlin's improved noise; POV-Ray's own noise
// differs, docs/povray-compat.md). The value is then mapped by the shared pattern modifiers
// (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class BozoTexture final : public PatternTexture {
  public:
    explicit BozoTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override { return noise01(p); }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<BozoTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "bozo", "Bozo (spotted, bumps): smooth 3D noise in [0, 1], Perlin's improved noise.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
