// Texture `wrinkles`: POV-Ray's wrinkles pattern (reference manual §3.4.7.1.31), made for normals:
// "a 1/f noise pattern similar to granite but the features ... are sharper". As a normal, the
// 1/f sum of Perlin's DNoise (Perlin 1985, §"Turbulence"), over 10 octaves:
//   N' = N + amount · Σ_{i<10} 2^-i · dnoise(2^i · q)          (normalised)
// and as a pigment the signed 1/f sum 0.5 + 0.5·Σ_{i<10} 2^-i·(2·noise01(2^i·q) − 1), clamped to
// [0, 1]: the manual says only "similar to normal wrinkles but ... not identical"; POV-Ray 3.7's
// pigment measured (10×10 units, 100×100 samples) min 0.066, max 0.933, mean 0.518, σ 0.148, and
// this sum on glint's noise 0.037 / 0.957 / 0.498 / 0.142 (Σ|·| as granite had mean 0.394, σ
// 0.172, min 0, max 1). glint's noise is not POV-Ray's (docs/povray-compat.md "Patterns").
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>

namespace {

using namespace glint;

constexpr int k_octaves = 10;

class WrinklesTexture final : public PatternTexture {
  public:
    explicit WrinklesTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& q) const override {
        double sum = 0.0, weight = 1.0, scale = 1.0;
        for (int i = 0; i < k_octaves; ++i, weight *= 0.5, scale *= 2.0)
            sum += weight * (2.0 * noise01(q * scale) - 1.0);
        return std::clamp(0.5 + 0.5 * sum, 0.0, 1.0);
    }
    Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const override {
        const Vec3d t = turbulent(q);
        Vec3d sum(0, 0, 0);
        double weight = 1.0, scale = 1.0;
        for (int i = 0; i < k_octaves; ++i, weight *= 0.5, scale *= 2.0)
            sum += dnoise(t * scale) * weight;
        return n + sum * normal_params().amount;
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<WrinklesTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("wrinkles",
                          "Wrinkles: sharp 1/f noise (crumpled foil, stucco); mainly a normal.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
