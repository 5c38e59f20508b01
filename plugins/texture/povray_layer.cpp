// Texture `povray_layer`: one POV-Ray texture, a layer of a layered texture (reference manual
// "Layered Textures") as an entry of the `povray` material's `layers`, or an entry of its
// `texture_map` ("Texture Maps"), which the material shades as a whole texture. As a texture it is
// its pigment (eval) and its normal pattern (perturb, for this layer's own terms); its filter,
// transmit and finish parameters are read by the `povray` material, which composites the layers
// as measured against POV-Ray 3.7 (docs/povray-compat.md, "Layered textures"). The names and
// defaults are those of the `povray` material's pigment and finish.
#include "glint/render/povray_layer.h"
#include "glint/plugin/plugin_abi.h"
#include "glint/render/povray_surface_params.h"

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
    bool uses_differentials() const override {
        return m_pigment->uses_differentials() || (m_normal && m_normal->uses_differentials()) ||
               (m_filter_transmit && m_filter_transmit->uses_differentials());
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

// The pigment and finish of the `povray` material, with its names and defaults (one table for
// both: glint/render/povray_surface_params.h).
const std::vector<ParamSpec> k_params = povray_surface_params(PovraySurfaceOf::layer);

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<LayerTexture>(
        p.texture("pigment"), p.is_texture("normal") ? p.texture("normal") : nullptr,
        p.given("filter_transmit") ? p.texture("filter_transmit") : nullptr);
}

PluginDescriptor descriptor() {
    return texture_plugin("povray_layer",
                          "One POV-Ray texture: a pigment with its filter/transmit, finish and "
                          "normal, for the povray material's `layers` (a layer) and "
                          "`texture_map` (an entry); as a colour it is its pigment.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
