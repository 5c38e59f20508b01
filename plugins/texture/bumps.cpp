// Texture `bumps`: POV-Ray's bumps pattern (reference manual §3.4.7.1.5), made for normals:
// "a very smooth, random noise function ... rolling hills", about 1 unit apart. As a pigment it
// is bozo (noise01). As a normal (Perlin, "An Image Synthesizer", SIGGRAPH 1985, §"Bump
// mapping": N += DNoise(P)):
//   N' = N + amount · dnoise(q)
// then normalised; dnoise is glint's (Perlin's improved noise, 2002), not POV-Ray's, so the
// bumps sit elsewhere than POV-Ray's (docs/povray-compat.md "Normals").
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

namespace {

using namespace glint;

class BumpsTexture final : public PatternTexture {
  public:
    explicit BumpsTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& q) const override { return noise01(q); }
    Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const override {
        return n + dnoise(turbulent(q)) * normal_params().amount;
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<BumpsTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("bumps",
                          "Bumps: smooth noise bumps about 1 unit apart; as a normal, Perlin's "
                          "DNoise perturbation.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
