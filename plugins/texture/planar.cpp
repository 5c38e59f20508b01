// Texture `planar`: POV-Ray's planar pattern (reference manual §3.4.7.1.20, "Planar Pattern"), a
// closed form: 1 - min(1, |y|). 1 at the origin, falling linearly to 0 one unit away and 0 beyond.
// The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

class PlanarTexture final : public PatternTexture {
  public:
    explicit PlanarTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override { return 1.0 - std::min(1.0, std::abs(p.y)); }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<PlanarTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("planar",
                          "Planar: 1 on the x-z plane, falling to 0 one unit above and below.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
