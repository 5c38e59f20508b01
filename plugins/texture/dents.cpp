// Texture `dents`: POV-Ray's dents pattern (reference manual §3.4.7.1.9), made for normals:
// "impressions ... like dents beaten into the surface with a hammer", about 1 unit apart. glint's
// formula (the manual gives none): the noise cubed picks out sparse dents,
//   s = noise01(q)³,   N' = N − amount · s · dnoise(q)        (normalised)
// and as a pigment v = s. glint's noise is not POV-Ray's (docs/povray-compat.md "Normals").
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

namespace {

using namespace glint;

class DentsTexture final : public PatternTexture {
  public:
    explicit DentsTexture(const ParamValues& p) : PatternTexture(p) {}
    double value(const Vec3d& q) const override {
        const double s = noise01(q);
        return s * s * s;
    }
    Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const override {
        const Vec3d t = turbulent(q);
        return n - dnoise(t) * (normal_params().amount * value(t));
    }
};

const std::vector<ParamSpec> k_params = with_pattern_params({}, "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<DentsTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("dents",
                          "Dents: sparse hammered dents about 1 unit apart; mainly a normal.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
