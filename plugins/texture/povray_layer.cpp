// Texture `povray_layer`: one layer of a POV-Ray layered texture (reference manual "Layered
// Textures"), written as an entry of the `povray` material's `layers`. As a texture it is its
// pigment (eval) and its normal pattern (perturb, for this layer's own terms); its filter,
// transmit and finish parameters are read by the `povray` material, which composites the layers
// as measured against POV-Ray 3.7 (docs/povray-compat.md, "Layered textures"). The names and
// defaults are those of the `povray` material's pigment and finish.
#include "glint/render/povray_layer.h"
#include "glint/plugin/plugin_abi.h"

namespace {

using namespace glint;

class LayerTexture final : public PovrayLayer {
  public:
    LayerTexture(TexturePtr pigment, TexturePtr normal, TexturePtr filter_transmit)
        : m_pigment(std::move(pigment)), m_normal(std::move(normal)),
          m_filter_transmit(std::move(filter_transmit)) {}
    Color eval(const TextureContext& context) const override { return m_pigment->eval(context); }
    bool uses_uv() const override {
        return m_pigment->uses_uv() || (m_normal && m_normal->uses_uv()) ||
               (m_filter_transmit && m_filter_transmit->uses_uv());
    }
    bool filter_transmit(const TextureContext& context, float& filter,
                         float& transmit) const override {
        if (!m_filter_transmit) return false;
        const Color ft = m_filter_transmit->eval(context);
        filter = ft[0];
        transmit = ft[1];
        return true;
    }
    Vec3d perturb(const TextureContext& context, const Vec3d& n) const override {
        return m_normal ? m_normal->perturb(context, n) : n;
    }

  private:
    TexturePtr m_pigment;
    TexturePtr m_normal;          // nullptr: this layer does not perturb the normal
    TexturePtr m_filter_transmit; // nullptr: `filter` and `transmit` hold everywhere
};

ParamSpec number(const char* name, double def, double lo, double hi, const char* doc) {
    return {name, ParamType::number, def, lo, hi, doc, {}, false, false};
}
ParamSpec colour(const char* name, double def, double lo, double hi, const char* doc) {
    return {name, ParamType::color, Color(static_cast<float>(def)), lo, hi, doc, {}, false, false};
}
ParamSpec flag(const char* name, const char* doc) {
    return {name, ParamType::boolean, false, 0, 0, doc, {}, false, false};
}

const std::vector<ParamSpec> k_params = {
    {"pigment",
     ParamType::color,
     Color(1.0f),
     -1e6,
     1e6,
     "pigment colour C (or a texture)",
     {},
     false,
     true},
    {"normal",
     ParamType::color,
     Color(0.0f),
     0,
     0,
     "normal perturbation of this layer: a pattern texture with its `amount`; none when not "
     "given",
     {},
     false,
     true,
     true},
    {"filter_transmit",
     ParamType::color,
     Color(0.0f),
     0.0,
     1.0,
     "filter and transmit varying over the surface: a texture (or colour) whose red is f and "
     "green t; replaces `filter` and `transmit` when given",
     {},
     false,
     true,
     false,
     true},
    number("filter", 0.0, 0.0, 1.0, "pigment filter f: the layers below show through f·C"),
    number("transmit", 0.0, 0.0, 1.0, "pigment transmit t: the layers below show through t"),
    colour("ambient", 0.1, -1e6, 1e6, "finish ambient k_a (× ambient light)"),
    colour("emission", 0.0, -1e6, 1e6, "finish emission"),
    number("diffuse", 0.6, -1e6, 1e6, "finish diffuse k_d"),
    number("brilliance", 1.0, 0.0, 1e6, "exponent on N·L"),
    number("phong", 0.0, -1e6, 1e6, "Phong highlight on the mirrored view ray"),
    number("phong_size", 40.0, 0.0, 1e6, "Phong exponent"),
    number("specular", 0.0, -1e6, 1e6, "Blinn highlight on the half vector"),
    number("roughness", 0.05, 1e-9, 1e6, "specular exponent is 1/roughness"),
    number("metallic", 0.0, 0.0, 1e6, "tint highlights by the pigment"),
    colour("reflection", 0.0, 0.0, 1e6, "reflection (max); alone it is `reflection r`"),
    colour("reflection_min", 0.0, 0.0, 1e6,
           "reflection at normal incidence; defaults to `reflection`, or 0 with fresnel"),
    number("reflection_falloff", 1.0, 0.0, 1e6, "exponent F of (1 − cosθ)^F between min and max"),
    flag("fresnel", "reflection weighted by the exact Fresnel term"),
    number("reflection_metallic", 0.0, 0.0, 1e6, "tint reflection by the pigment"),
    flag("conserve_energy", "this layer's transmitted share multiplied by 1 − its reflectivity"),
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<LayerTexture>(
        p.texture("pigment"), p.is_texture("normal") ? p.texture("normal") : nullptr,
        p.given("filter_transmit") ? p.texture("filter_transmit") : nullptr);
}

PluginDescriptor descriptor() {
    return texture_plugin("povray_layer",
                          "One layer of a POV-Ray layered texture: a pigment with its "
                          "filter/transmit, finish and normal, for the povray material's "
                          "`layers` (as a colour it is its pigment).",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
