// Texture `average`: POV-Ray's average "pattern" (reference manual §3.4.7.4.1): every entry of
// the map is evaluated and the colours are weighted, "The weight values are multiplied by the
// resulting color. They are then divided by the total of the weights":
//   C = Σ wᵢ·Cᵢ / Σ wᵢ
// with wᵢ the entries' values. Only the ratios of the weights matter, so the SDL reader scales
// POV-Ray's weights (any positive numbers) into [0, 1] and sorts the entries, which leaves the
// average as it is and keeps glint's colour-map rules (values in [0, 1], non-decreasing). Like
// POV-Ray's, its `transform` moves its entries: they are evaluated at inverse(transform)·p (the
// reader leaves it the identity and gives each entry the whole transform instead).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

namespace {

using namespace glint;

class AverageTexture final : public Texture {
  public:
    explicit AverageTexture(const ParamValues& p)
        : m_map(p.color_map("color_map")), m_inverse(p.transform("transform").inverse()),
          m_identity(p.transform("transform") == Mat4d()) {
        for (const ColorMapEntry& e : m_map) m_total += e.value;
    }
    Color eval(const TextureContext& context) const override {
        // All weights zero: POV-Ray divides by zero; glint gives black.
        if (m_total <= 0.0) return Color(0.0f);
        TextureContext at = context;
        if (!m_identity) at.position = transform_point(m_inverse, context.position);
        Color sum(0.0f);
        for (const ColorMapEntry& e : m_map) {
            if (e.value == 0.0) continue; // a zero weight contributes nothing
            const Color c = e.texture ? e.texture->eval(at) : e.color;
            sum += c * static_cast<float>(e.value / m_total);
        }
        return sum;
    }
    bool uses_uv() const override { return color_map_uses_uv(m_map); }

  private:
    ColorMap m_map;
    Mat4d m_inverse;
    bool m_identity = true;
    double m_total = 0.0;
};

ColorMap two_halves() {
    ColorMap m = black_to_white();
    m[0].value = 1.0;
    return m;
}

const std::vector<ParamSpec> k_params = {
    texture_transform_param(),
    {"color_map",
     ParamType::color_map,
     two_halves(),
     0,
     1e6,
     "the entries [weight, colour or texture] to average, weighted by weight / Σ weights",
     {},
     false,
     false},
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<AverageTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("average",
                          "Average: the weighted mean of the colours or textures of its map.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
