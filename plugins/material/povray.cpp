// Material `povray`: POV-Ray 3.7's pigment, finish and interior with POV-Ray's semantics
// (shared/reference povray-3.7.md §3–4), so that a scene written with it renders what POV-Ray
// renders. Parameter names and defaults are POV-Ray's keywords and defaults (ambient 0.1,
// diffuse 0.6, roughness 0.05, ior 1, fade_color black, ...). The whitted integrator evaluates it
// with POV-Ray's bounce algorithm (§3.5); docs/povray-compat.md lists where it differs from hall.
#include "glint/plugin/plugin_abi.h"

namespace {

using namespace glint;

class PovrayMaterial final : public Material {
  public:
    PovrayMaterial(const SurfaceResponse& fixed, TexturePtr pigment)
        : m_fixed(fixed), m_pigment(std::move(pigment)) {}

    SurfaceResponse at(const SurfacePoint& point) const override {
        SurfaceResponse r = m_fixed;
        r.povray.pigment = m_pigment->eval(point.texture);
        return r;
    }
    // Every POV-Ray object has an interior; it transmits when its pigment has filter/transmit.
    bool transmits() const override {
        return m_fixed.povray.filter > 0.0f || m_fixed.povray.transmit > 0.0f;
    }

  private:
    SurfaceResponse m_fixed;
    TexturePtr m_pigment;
};

const std::vector<ParamSpec> k_params = {
    {"pigment",
     ParamType::color,
     Color(1.0f),
     0.0,
     1e6,
     "pigment colour C (or a texture)",
     {},
     false,
     true},
    {"filter",
     ParamType::number,
     0.0,
     0.0,
     1.0,
     "pigment filter f: transmits f·C",
     {},
     false,
     false},
    {"transmit",
     ParamType::number,
     0.0,
     0.0,
     1.0,
     "pigment transmit t: transmits t unfiltered",
     {},
     false,
     false},
    {"ambient",
     ParamType::color,
     Color(0.1f),
     0.0,
     1e6,
     "finish ambient k_a (× ambient light)",
     {},
     false,
     false},
    {"emission", ParamType::color, Color(0.0f), 0.0, 1e6, "finish emission", {}, false, false},
    {"diffuse", ParamType::number, 0.6, 0.0, 1e6, "finish diffuse k_d", {}, false, false},
    {"brilliance", ParamType::number, 1.0, 0.0, 1e6, "exponent on N·L", {}, false, false},
    {"phong",
     ParamType::number,
     0.0,
     0.0,
     1e6,
     "Phong highlight on the mirrored view ray",
     {},
     false,
     false},
    {"phong_size", ParamType::number, 40.0, 0.0, 1e6, "Phong exponent", {}, false, false},
    {"specular",
     ParamType::number,
     0.0,
     0.0,
     1e6,
     "Blinn highlight on the half vector",
     {},
     false,
     false},
    {"roughness",
     ParamType::number,
     0.05,
     1e-9,
     1e6,
     "specular exponent is 1/roughness",
     {},
     false,
     false},
    {"metallic",
     ParamType::number,
     0.0,
     0.0,
     1e6,
     "tint highlights by the pigment",
     {},
     false,
     false},
    {"reflection",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e6,
     "reflection (max); alone it is POV-Ray's constant `reflection r`",
     {},
     false,
     false},
    {"reflection_min",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e6,
     "reflection at normal incidence; defaults to `reflection`, or 0 with fresnel",
     {},
     false,
     false},
    {"reflection_falloff",
     ParamType::number,
     1.0,
     0.0,
     1e6,
     "exponent F of (1 − cosθ)^F between min and max",
     {},
     false,
     false},
    {"fresnel",
     ParamType::boolean,
     false,
     0,
     0,
     "reflection weighted by the exact Fresnel term",
     {},
     false,
     false},
    {"reflection_metallic",
     ParamType::number,
     0.0,
     0.0,
     1e6,
     "tint reflection by the pigment",
     {},
     false,
     false},
    {"reflection_exponent",
     ParamType::number,
     1.0,
     1e-6,
     1e6,
     "the reflected colour is raised to 1/exponent",
     {},
     false,
     false},
    {"conserve_energy",
     ParamType::boolean,
     false,
     0,
     0,
     "transmitted share multiplied by 1 − reflectivity",
     {},
     false,
     false},
    {"ior", ParamType::number, 1.0, 1e-3, 1e3, "interior index of refraction", {}, false, false},
    {"fade_distance",
     ParamType::number,
     0.0,
     0.0,
     1e15,
     "interior fade_distance (0: no fade)",
     {},
     false,
     false},
    {"fade_power",
     ParamType::number,
     0.0,
     0.0,
     1e6,
     "interior fade_power; >= 1000 is exponential (Beer–Lambert)",
     {},
     false,
     false},
    {"fade_color",
     ParamType::color,
     Color(0.0f),
     0.0,
     1.0,
     "interior fade_color",
     {},
     false,
     false},
};

std::unique_ptr<Material> make(const ParamValues& p, const CreateContext&) {
    SurfaceResponse r;
    r.is_povray = true;
    r.ior = p.number("ior");
    PovrayFinish& f = r.povray;
    f.filter = static_cast<float>(p.number("filter"));
    f.transmit = static_cast<float>(p.number("transmit"));
    f.ambient = p.color("ambient");
    f.emission = p.color("emission");
    f.diffuse = static_cast<float>(p.number("diffuse"));
    f.brilliance = static_cast<float>(p.number("brilliance"));
    f.phong = static_cast<float>(p.number("phong"));
    f.phong_size = static_cast<float>(p.number("phong_size"));
    f.specular = static_cast<float>(p.number("specular"));
    f.roughness = static_cast<float>(p.number("roughness"));
    f.metallic = static_cast<float>(p.number("metallic"));
    f.reflection_fresnel = p.boolean("fresnel");
    f.reflection_max = p.color("reflection");
    // POV-Ray: `reflection r` sets min = max = r; with `fresnel on` and one value, min is 0.
    f.reflection_min = p.given("reflection_min") ? p.color("reflection_min")
                       : f.reflection_fresnel    ? Color(0.0f)
                                                 : f.reflection_max;
    f.reflection_falloff = static_cast<float>(p.number("reflection_falloff"));
    f.reflection_metallic = static_cast<float>(p.number("reflection_metallic"));
    f.reflection_exponent = static_cast<float>(p.number("reflection_exponent"));
    f.conserve_energy = p.boolean("conserve_energy");
    f.fade_distance = p.number("fade_distance");
    f.fade_power = p.number("fade_power");
    f.fade_color = p.color("fade_color");
    return std::make_unique<PovrayMaterial>(r, p.texture("pigment"));
}

PluginDescriptor descriptor() {
    return material_plugin(
        "povray",
        "POV-Ray 3.7's pigment/finish/interior with POV-Ray's exact semantics, for "
        "pixel-level QA against POV-Ray (keywords and defaults as POV-Ray's).",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
