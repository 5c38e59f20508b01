// Texture `onion`: POV-Ray's onion pattern (reference manual §3.4.7.1.17). Concentric spheres:
// mod(|p|, 1). The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class OnionTexture final : public PatternTexture {
  public:
    explicit OnionTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        const double r = p.length();
        return r - std::floor(r);
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<OnionTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("onion", "Onion: concentric spheres about the origin, one unit apart.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
