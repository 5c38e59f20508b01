// Texture `wood`: POV-Ray's wood pattern (reference manual §3.4.7.1.30). Concentric cylinders about
// the z axis: r = √(x² + y²), triangle wave by default. The raw value is r, unwrapped: frequency
// and phase act on it so (measured at 200 points under frequency 1.5 and −0.7, within 6e-5;
// docs/povray-compat.md "Frequency"). The value is then mapped by the shared pattern modifiers
// (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class WoodTexture final : public PatternTexture {
  public:
    explicit WoodTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override { return std::sqrt(p.x * p.x + p.y * p.y); }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "triangle");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<WoodTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("wood", "Wood: rings about the z axis, triangle wave by default.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
