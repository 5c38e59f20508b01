// Texture `spherical`: POV-Ray's spherical pattern (reference manual §3.4.7.1.24, "Spherical
// Pattern"), a closed form: 1 - min(1, |p|). 1 at the origin, falling linearly to 0 one unit away
// and 0 beyond. The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

class SphericalTexture final : public PatternTexture {
  public:
    explicit SphericalTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override { return 1.0 - std::min(1.0, p.length()); }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<SphericalTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("spherical",
                          "Spherical: 1 at the origin, falling to 0 on the unit sphere.", k_params,
                          make);
}

} // namespace

GLINT_PLUGIN(descriptor())
