// Texture `marble`: POV-Ray's marble pattern (reference manual §3.4.7.1.16). Gradient x with a
// triangle wave. Its raw value is x itself, unwrapped: frequency and phase act on it so
// (measured at 200 points under frequency 1.5 and −0.7, within 4e-5; docs/povray-compat.md
// "Frequency"). The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class MarbleTexture final : public PatternTexture {
  public:
    explicit MarbleTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override { return p.x; }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "triangle");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<MarbleTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "marble", "Marble: bands along x, triangle wave by default (veins with turbulence).",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
