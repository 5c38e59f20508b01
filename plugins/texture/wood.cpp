// Texture `wood`: POV-Ray's wood pattern (reference manual §3.4.7.1.30). Concentric cylinders about
// the z axis: r - ⌊r⌋ with r = √(x² + y²), triangle wave by default. The value is then mapped by
// the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class WoodTexture final : public PatternTexture {
  public:
    explicit WoodTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        const double r = std::sqrt(p.x * p.x + p.y * p.y);
        return r - std::floor(r);
    }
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
