// Texture `boxed`: POV-Ray's boxed pattern (reference manual §3.4.7.1.2, "Boxed Pattern"), a closed
// form: 1 - min(1, max(|x|, |y|, |z|)). 1 at the origin, falling linearly to 0 one unit away and 0
// beyond. The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

class BoxedTexture final : public PatternTexture {
  public:
    explicit BoxedTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& p) const override {
        return 1.0 - std::min(1.0, std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<BoxedTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "boxed", "Boxed: 1 at the origin, falling to 0 on the faces of the cube from -1 to 1.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
