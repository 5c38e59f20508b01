// Texture `leopard`: POV-Ray's leopard pattern (reference manual §3.4.7.1.15). Regular spots: ((sin
// x + sin y + sin z) / 3)². The value is then mapped by the shared pattern modifiers
// (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class LeopardTexture final : public PatternTexture {
  public:
    explicit LeopardTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
        return s * s;
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<LeopardTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "leopard", "Leopard: a regular lattice of round spots, ((sin x + sin y + sin z)/3)^2.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
