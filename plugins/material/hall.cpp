// Material `hall`: every coefficient of Hall's form of Whitted's illumination model (see
// include/glint/render/material.h), with the Fresnel model selectable, and presets for common
// materials. A preset only supplies values for the parameters the scene did not write, so
// `{type: hall, preset: glass, ior: 1.33}` is water.
#include "glint/plugin/plugin_abi.h"

#include <map>

namespace {

using namespace glint;

// The textured coefficients are evaluated per hit; everything else is fixed at creation.
class HallMaterial final : public Material {
  public:
    HallMaterial(const SurfaceResponse& fixed, float k_dr, TexturePtr color, TexturePtr specular,
                 TexturePtr transmission, bool may_transmit)
        : m_fixed(fixed), m_k_dr(k_dr), m_color(std::move(color)), m_specular(std::move(specular)),
          m_transmission(std::move(transmission)), m_may_transmit(may_transmit) {}

    SurfaceResponse at(const SurfacePoint& point) const override {
        SurfaceResponse r = m_fixed;
        const Color diffuse = m_color->eval(point.texture) * m_k_dr;
        r.ambient = diffuse; // Hall's ambient term is k_dr·F_dr·I_a
        r.diffuse = diffuse;
        r.specular = m_specular->eval(point.texture);
        r.transmission = m_may_transmit ? m_transmission->eval(point.texture) : Color(0.0f);
        return r;
    }
    bool transmits() const override { return m_may_transmit; }

  private:
    SurfaceResponse m_fixed;
    float m_k_dr;
    TexturePtr m_color, m_specular, m_transmission;
    bool m_may_transmit;
};

const std::vector<ParamSpec> k_params = {
    {"preset",
     ParamType::string,
     std::string("matte"),
     0,
     0,
     "starting values: matte, plastic, mirror, glass, metal",
     {"matte", "plastic", "mirror", "glass", "metal"},
     false},
    {"color",
     ParamType::color,
     Color(0.8f),
     0.0,
     1.0,
     "F_dr: diffuse colour, linear RGB (or a texture)",
     {},
     false,
     true},
    {"diffuse", ParamType::number, 1.0, 0.0, 1.0, "k_dr: diffuse (and ambient) weight", {}, false},
    {"specular",
     ParamType::color,
     Color(0.0f),
     0.0,
     1.0,
     "k_sr: weight of light highlights and of the mirror ray (or a texture)",
     {},
     false,
     true},
    {"exponent", ParamType::number, 50.0, 0.0, 1e6, "n: highlight exponent on N·H", {}, false},
    {"transmission",
     ParamType::color,
     Color(0.0f),
     0.0,
     1.0,
     "k_st: weight of transmitted highlights and of the refracted ray (or a texture)",
     {},
     false,
     true},
    {"transmission_exponent",
     ParamType::number,
     50.0,
     0.0,
     1e6,
     "n': transmitted-highlight exponent on T·L",
     {},
     false},
    {"fresnel",
     ParamType::string,
     std::string("dielectric"),
     0,
     0,
     "F: dielectric (exact, real ior), conductor (complex ior per band), schlick, constant",
     {"dielectric", "conductor", "schlick", "constant"},
     false},
    {"ior",
     ParamType::number,
     1.5,
     1e-3,
     1e3,
     "index of refraction of the inside (dielectric, schlick; and for refraction)",
     {},
     false},
    {"eta",
     ParamType::color,
     Color(0.2f),
     1e-3,
     1e3,
     "conductor: real part of the index per band",
     {},
     false},
    {"k",
     ParamType::color,
     Color(3.0f),
     0.0,
     1e3,
     "conductor: imaginary part of the index per band",
     {},
     false},
    {"reflectance", ParamType::color, Color(1.0f), 0.0, 1.0, "constant: the value of F", {}, false},
    {"transmittance",
     ParamType::color,
     Color(1.0f),
     0.0,
     1.0,
     "T: fraction transmitted per unit distance inside (Beer–Lambert T^Δ); 1 = clear",
     {},
     false},
};

// Preset values: each overrides the schema default of a parameter the scene did not write.
const PresetTable k_presets = {
    {"matte", {}},
    {"plastic", {{"specular", Color(1.0f)}, {"exponent", 100.0}}},
    {"mirror",
     {{"diffuse", 0.0},
      {"specular", Color(1.0f)},
      {"fresnel", std::string("constant")},
      {"exponent", 1000.0}}},
    {"glass",
     {{"diffuse", 0.0},
      {"specular", Color(1.0f)},
      {"transmission", Color(1.0f)},
      {"exponent", 1000.0},
      {"transmission_exponent", 1000.0}}},
    {"metal",
     {{"diffuse", 0.0},
      {"specular", Color(1.0f)},
      {"fresnel", std::string("conductor")},
      {"exponent", 200.0}}},
};

// Validation has already applied the preset (k_presets) to the parameters.
std::unique_ptr<Material> make(const ParamValues& p, const CreateContext&) {
    SurfaceResponse r;
    r.specular_exponent = static_cast<float>(p.number("exponent"));
    r.transmission_exponent = static_cast<float>(p.number("transmission_exponent"));
    r.ior = p.number("ior");
    r.transmittance = p.color("transmittance");
    const std::string& model = p.string("fresnel");
    r.fresnel.model = model == "conductor"  ? FresnelModel::conductor
                      : model == "schlick"  ? FresnelModel::schlick
                      : model == "constant" ? FresnelModel::constant
                                            : FresnelModel::dielectric;
    r.fresnel.constant = p.color("reflectance");
    r.fresnel.eta = p.color("eta");
    r.fresnel.k = p.color("k");
    // A textured transmission may transmit somewhere; a plain one only if it is above 0.
    const bool may_transmit =
        p.is_texture("transmission") || p.color("transmission").max_band() > 0.0f;
    return std::make_unique<HallMaterial>(r, static_cast<float>(p.number("diffuse")),
                                          p.texture("color"), p.texture("specular"),
                                          p.texture("transmission"), may_transmit);
}

PluginDescriptor descriptor() {
    PluginDescriptor d = material_plugin(
        "hall",
        "Every coefficient of Hall's illumination model with a selectable Fresnel model; "
        "presets matte, plastic, mirror, glass, metal.",
        k_params, make);
    d.presets = &k_presets;
    return d;
}

} // namespace

GLINT_PLUGIN(descriptor())
