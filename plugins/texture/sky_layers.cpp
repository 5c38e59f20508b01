// Texture `sky_layers`: POV-Ray's sky_sphere with several pigments, or with one that filters or
// transmits (reference manual §3.4.3.4 "Sky Sphere": "the last pigment being at the top … If the
// upper layers contain filtering and/or transmitting components lower layers will shine
// through"; since 3.7 "to match the behavior of a corresponding layered-texture large regular
// sphere"). The manual gives no formula; measured with POV-Ray 3.7.0.10 (+FE, a uniform sky over
// background B = (0.1, 0.2, 0.3), docs/povray-compat.md "The atmosphere"): bottom first, starting
// from the background, each layer with colour C, filter f and transmit t gives
//     I = (1 − f − t)·C + (f·C + t)·I_below,
// the rule of the povray material's layers with every layer shaded as ambient 1, diffuse 0.
// Layers are `povray_layer` textures (their pigment, filter, transmit and filter_transmit; a
// finish means nothing in a sky and is rejected) or plain colours (opaque).
#include "glint/core/error.h"
#include "glint/plugin/plugin_abi.h"
#include "glint/render/povray_layer.h"

namespace {

using namespace glint;

struct SkyLayer {
    TexturePtr pigment;
    float filter = 0.0f, transmit = 0.0f;
    const PovrayLayer* varying = nullptr; // filter and transmit along a pattern, if set
};

class SkyLayersTexture final : public Texture {
  public:
    SkyLayersTexture(const Color& background, std::vector<SkyLayer> layers)
        : m_background(background), m_layers(std::move(layers)) {}
    Color eval(const TextureContext& context) const override {
        Color seen = m_background;
        for (const SkyLayer& layer : m_layers) {
            const Color c = layer.pigment->eval(context);
            float f = layer.filter, t = layer.transmit;
            if (layer.varying) layer.varying->filter_transmit(context, f, t);
            seen = c * (1.0f - f - t) + (c * f + Color(t)) * seen;
        }
        return seen;
    }
    bool uses_uv() const override {
        for (const SkyLayer& layer : m_layers)
            if (layer.pigment->uses_uv()) return true;
        return false;
    }
    bool uses_differentials() const override {
        for (const SkyLayer& layer : m_layers)
            if (layer.pigment->uses_differentials()) return true;
        return false;
    }

  private:
    Color m_background;
    std::vector<SkyLayer> m_layers;
};

const std::vector<ParamSpec> k_params = {
    {"background",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e6,
     "what the bottom layer lets through: the scene's background colour, linear RGB",
     {},
     false,
     false},
    {"layers",
     ParamType::color_map,
     ColorMap{},
     0.0,
     1e6,
     "the sky's pigments, bottom first: entries [0, {type: povray_layer, pigment, filter, "
     "transmit}] (the value is unused) or [0, colour] (opaque)",
     {},
     false,
     true},
};

// The povray_layer parameters a sky reads; its finish parameters have no meaning here.
bool sky_reads(const std::string& name) {
    return name == "pigment" || name == "filter" || name == "transmit" || name == "filter_transmit";
}

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    std::vector<SkyLayer> layers;
    for (const ColorMapEntry& e : p.color_map("layers")) {
        if (!e.desc) {
            layers.push_back({std::make_shared<ConstantTexture>(e.color)});
            continue;
        }
        if (e.desc->type != "povray_layer")
            throw Error(ErrorKind::scene, e.desc->loc,
                        "layers: texture type \"" + e.desc->type +
                            "\" is not a sky layer (expected povray_layer or a colour)");
        for (const auto& [name, value] : e.desc->params.values())
            if (e.desc->params.given(name) && !sky_reads(name))
                throw Error(ErrorKind::scene, e.desc->loc,
                            "layers: povray_layer parameter \"" + name +
                                "\" has no meaning in a sky (expected pigment, filter, transmit "
                                "or filter_transmit)");
        const auto* varying = e.desc->params.given("filter_transmit")
                                  ? dynamic_cast<const PovrayLayer*>(e.texture.get())
                                  : nullptr;
        layers.push_back({e.texture, static_cast<float>(e.desc->params.number("filter")),
                          static_cast<float>(e.desc->params.number("transmit")), varying});
    }
    if (layers.empty())
        throw Error(ErrorKind::scene, "layers: empty (expected at least one layer)");
    return std::make_unique<SkyLayersTexture>(p.color("background"), std::move(layers));
}

PluginDescriptor descriptor() {
    return texture_plugin("sky_layers",
                          "POV-Ray's layered sky_sphere: pigments composited bottom first over "
                          "the background by their filter and transmit.",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
