// Texture `cylindrical`: POV-Ray's cylindrical pattern (reference manual §3.4.7.1.7, "Cylindrical
// Pattern"), a closed form: 1 - min(1, sqrt(x² + z²)). 1 at the origin, falling linearly to 0 one
// unit away and 0 beyond. The value is then mapped by the shared pattern modifiers
// (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

class CylindricalTexture final : public PatternTexture {
  public:
    explicit CylindricalTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        return 1.0 - std::min(1.0, std::hypot(p.x, p.z));
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<CylindricalTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("cylindrical",
                          "Cylindrical: 1 on the y axis, falling to 0 one unit from it.", k_params,
                          make);
}

} // namespace

GLINT_PLUGIN(descriptor())
