// Texture `crackle`: POV-Ray's crackle pattern (reference manual §3.4.7.2.3), cellular noise over
// one feature point per unit cube: form·(d1, d2, d3) of the distances to the three nearest points
// in the given metric, with the offset as a fourth coordinate, or with `solid` one value per cell
// (glint/render/cellular.h). The value is clamped to [0, 1] (the manual: a value "too low or too
// high" is "saturated with the color at the low or high end of the color_map"). The points are
// glint's own hash, not POV-Ray's (docs/povray-compat.md "Patterns").
#include "glint/plugin/plugin_abi.h"
#include "glint/render/cellular.h"
#include "glint/render/pattern.h"

#include <algorithm>

namespace {

using namespace glint;

class CrackleTexture final : public PatternTexture {
  public:
    explicit CrackleTexture(const ParamValues& p) : PatternTexture(p) {
        m_form.form = p.vec3("form");
        m_form.metric = p.number("metric");
        m_form.offset = p.number("offset");
        m_form.solid = p.boolean("solid");
    }
    double value(const Vec3d& q) const override {
        return std::clamp(cellular_value(q, m_points, m_form), 0.0, 1.0);
    }

  private:
    CellularForm m_form;
    HashedFeaturePoints m_points;
};

const std::vector<ParamSpec> k_params = with_pattern_params(
    {{"form",
      ParamType::vec3,
      Vec3d(-1, 1, 0),
      -1e6,
      1e6,
      "the weights of the distances to the nearest, second and third nearest points",
      {},
      false,
      false},
     {"metric",
      ParamType::number,
      2.0,
      0.5,
      1e6,
      "the Minkowski exponent of the distance (2 Euclidean, 1 Manhattan)",
      {},
      false},
     {"offset",
      ParamType::number,
      0.0,
      -1e6,
      1e6,
      "the points' distance along a fourth axis (keeps distances above zero)",
      {},
      false},
     {"solid",
      ParamType::boolean,
      false,
      0,
      0,
      "one random value per cell (the nearest point's) instead of the distances",
      {},
      false}},
    "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<CrackleTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("crackle",
                          "Crackle: cellular noise (Voronoi cells of random points), in [0, 1].",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
