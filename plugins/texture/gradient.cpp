// Texture `gradient`: POV-Ray's gradient pattern (reference manual §3.4.7.1.13). The fraction of
// the distance along `direction` (normalised, as POV-Ray does: gradient <2, 0, 0> measured equal to
// gradient x): t = p·d, and its raw value, the one frequency and phase act on, is fmod(t, 1)
// for t ≥ 0 and t itself below 0 (measured at 200 points in [-3, 3]³ under frequency 1.5 and
// −0.7: the only rule of those tried that fits both, within 4e-5; docs/povray-compat.md
// "Frequency"). The value is then mapped by the shared pattern modifiers (glint/render/pattern.h).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class GradientTexture final : public PatternTexture {
  public:
    explicit GradientTexture(const ParamValues& p)
        : PatternTexture(p), m_direction(p.vec3("direction").normalized()) {}
    double value(const Vec3d& p) const override {
        const double t = p.dot(m_direction);
        return t >= 0.0 ? std::fmod(t, 1.0) : t;
    }

  private:
    Vec3d m_direction;
};

const std::vector<ParamSpec> k_params =
    with_pattern_params({{"direction",
                          ParamType::vec3,
                          Vec3d(1, 0, 0),
                          0,
                          1e15,
                          "the direction the colours blend along (its length does not matter)",
                          {},
                          true,
                          false}},
                        "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<GradientTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("gradient", "Gradient: bands along a direction, 0 to 1 per unit length.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
