// Material `hall`: Hall's form of Whitted's illumination model (Hall & Greenberg, "A Testbed
// for Realistic Image Synthesis", IEEE CG&A 3(8), 1983), per band:
//
//   I = k_sr Σ_j I_j F(θ_h,j) (N·H_j)^n            specular reflection of lights
//     + k_st Σ_j I_j (1 − F(θ_j)) (T·L_j)^n'       specular transmission of lights
//     + k_dr F_dr Σ_j I_j (N·L_j)                  diffuse
//     + k_sr F(θ_R) I_R T^Δ                        mirror reflection of the scene (a lobe)
//     + k_st (1 − F(θ_T)) I_T T^Δ                  refraction through the surface (a lobe)
//     + k_dr F_dr I_a                              ambient
//
// with the Fresnel model selectable, Blinn's half vector H for the highlights, and presets for
// common materials. T^Δ is its interior's Beer–Lambert attenuation, applied by the integrator
// along every segment inside. A preset only supplies values for the parameters the scene did
// not write, so `{type: hall, preset: glass, ior: 1.33}` is water.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace {

using namespace glint;

// The inside: Beer–Lambert, T per unit distance raised to the distance, for every path.
class BeerLambertMedium final : public Medium {
  public:
    BeerLambertMedium(double ior, const Color& per_unit) : Medium(ior), m_per_unit(per_unit) {}
    Color attenuation(double distance, bool) const override {
        return transmittance_over(m_per_unit, distance);
    }

  private:
    Color m_per_unit;
};

struct HallCoefficients {
    float k_dr = 1.0f;
    float exponent = 50.0f;              // n, on N·H
    float transmission_exponent = 50.0f; // n', on T·L (T: the refracted view ray)
    Fresnel fresnel;                     // F; transmission uses 1 − F
};

// The textured coefficients are evaluated per hit; everything else is fixed at creation.
class HallMaterial final : public Material {
  public:
    HallMaterial(const HallCoefficients& k, double ior, const Color& transmittance,
                 TexturePtr color, TexturePtr specular, TexturePtr transmission, TexturePtr normal,
                 bool may_transmit)
        : m_k(k), m_interior(ior, transmittance), m_color(std::move(color)),
          m_specular(std::move(specular)), m_transmission(std::move(transmission)),
          m_normal(std::move(normal)), m_may_transmit(may_transmit) {}

    Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const override {
        const SurfacePoint& p = hit.point;
        const Color diffuse = m_color->eval(p.texture) * m_k.k_dr; // k_dr·F_dr
        const Color specular = m_specular->eval(p.texture);        // k_sr
        const Color transmission = transmission_at(p);             // k_st
        const Vec3d& d = hit.direction;
        // A normal pattern perturbs the normal every term below shades with (POV-Ray's normal
        // { }, reference manual §3.4.6.2); offsets and media keep the geometric one.
        const Vec3d nd =
            m_normal ? m_normal->perturb(p.texture, to_double(p.normal)) : to_double(p.normal);
        const Vec3f n = to_float(nd);
        const Vec3f& v = p.outgoing;
        const Crossing& in = hit.crossing;
        const double cos_i = std::clamp(-d.dot(nd), 0.0, 1.0);
        const Color f = fresnel_reflectance(m_k.fresnel, cos_i, in.relative_ior, in.outside_ior);
        const std::optional<Vec3d> refracted =
            transmission.max_band() > 0.0f ? refract(d, nd, in.relative_ior) : std::nullopt;
        const LocalTerms& terms = lights.terms();

        Color result;
        if (terms.ambient) result += diffuse * lights.ambient(); // k_dr·F_dr·I_a
        for (std::size_t j = 0; j < lights.count(); ++j) {
            const LightSample& ls = lights.sample(j);
            if (ls.intensity.is_black()) continue;
            const float cos_l = n.dot(ls.direction);
            const bool front = cos_l > 0.0f;
            const bool wants_front = front && (terms.diffuse || terms.highlights);
            // A shadowless (fill) light adds only diffuse light: no highlights either way.
            const bool wants_back =
                !front && refracted && terms.transmitted_highlights && !ls.shadowless;
            if (!wants_front && !wants_back) continue;
            // A light behind a transmitting surface is seen through it: its shadow ray leaves
            // on the far side.
            const Color light_in =
                lights.arriving(j, front ? LightQuery::Side::front : LightQuery::Side::back);
            if (light_in.is_black()) continue;
            if (front) {
                if (terms.diffuse) result += light_in * diffuse * cos_l;
                if (terms.highlights && !ls.shadowless && specular.max_band() > 0.0f) {
                    const Vec3f h = (ls.direction + v).normalized();
                    const float cos_h = std::max(0.0f, n.dot(h));
                    const Color fh = fresnel_reflectance(m_k.fresnel, ls.direction.dot(h),
                                                         in.relative_ior, in.outside_ior);
                    result += light_in * specular * fh * std::pow(cos_h, m_k.exponent);
                }
            } else {
                const float cos_t = std::max(0.0f, to_float(*refracted).dot(ls.direction));
                const Color ft =
                    fresnel_reflectance(m_k.fresnel, -cos_l, in.relative_ior, in.outside_ior);
                result += light_in * transmission * (Color(1.0f) + ft * -1.0f) *
                          std::pow(cos_t, m_k.transmission_exponent);
            }
        }

        const Color mirror = specular * f;
        if (mirror.max_band() > 0.0f)
            lobes.add({reflect(d, nd), mirror, mirror.max_band(), 1.0f, Lobe::Kind::reflection,
                       false, true, -1});
        const Color through = transmission * (Color(1.0f) + f * -1.0f);
        if (refracted && through.max_band() > 0.0f)
            lobes.add({*refracted, through, through.max_band(), 1.0f, Lobe::Kind::transmission,
                       true, true, -1});
        return result;
    }

    // A shadow ray keeps k_st·(1 − F) at each crossing (no refraction: it goes straight on).
    Color shadow_filter(const SurfacePoint& point, const Crossing& crossing) const override {
        const Color transmission = transmission_at(point);
        if (transmission.max_band() <= 0.0f) return Color(0.0f);
        const double cos_i = std::fabs(point.normal.dot(point.outgoing));
        const Color f =
            fresnel_reflectance(m_k.fresnel, cos_i, crossing.relative_ior, crossing.outside_ior);
        return transmission * (Color(1.0f) + f * -1.0f);
    }

    const Medium* interior() const override { return &m_interior; }
    bool transmits() const override { return m_may_transmit; }
    // k_dr·F_dr: what the diffuse and ambient terms multiply the light by (Hall's model).
    Color albedo(const SurfacePoint& p) const override {
        return m_color->eval(p.texture) * m_k.k_dr;
    }
    bool uses_uv() const override {
        return m_color->uses_uv() || m_specular->uses_uv() || m_transmission->uses_uv() ||
               (m_normal && m_normal->uses_uv());
    }
    bool uses_differentials() const override {
        return m_color->uses_differentials() || m_specular->uses_differentials() ||
               m_transmission->uses_differentials() || (m_normal && m_normal->uses_differentials());
    }

  private:
    Color transmission_at(const SurfacePoint& p) const {
        return m_may_transmit ? m_transmission->eval(p.texture) : Color(0.0f);
    }

    HallCoefficients m_k;
    BeerLambertMedium m_interior;
    TexturePtr m_color, m_specular, m_transmission;
    TexturePtr m_normal; // nullptr: the normal is not perturbed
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
    {"normal",
     ParamType::color,
     Color(0.0f),
     0,
     0,
     "normal perturbation (POV-Ray normal { }): a pattern texture with its `amount`; none "
     "when not given",
     {},
     false,
     true,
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
     false,
     false,
     false,
     true},
    {"k",
     ParamType::color,
     Color(3.0f),
     0.0,
     1e3,
     "conductor: imaginary part of the index per band",
     {},
     false,
     false,
     false,
     true},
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
    HallCoefficients k;
    k.k_dr = static_cast<float>(p.number("diffuse"));
    k.exponent = static_cast<float>(p.number("exponent"));
    k.transmission_exponent = static_cast<float>(p.number("transmission_exponent"));
    const std::string& model = p.string("fresnel");
    k.fresnel.model = model == "conductor"  ? FresnelModel::conductor
                      : model == "schlick"  ? FresnelModel::schlick
                      : model == "constant" ? FresnelModel::constant
                                            : FresnelModel::dielectric;
    k.fresnel.constant = p.color("reflectance");
    const Vec3d eta = p.color_precise("eta"), kappa = p.color_precise("k");
    k.fresnel.eta = {eta.x, eta.y, eta.z};
    k.fresnel.k = {kappa.x, kappa.y, kappa.z};
    // A textured transmission may transmit somewhere; a plain one only if it is above 0.
    const bool may_transmit =
        p.is_texture("transmission") || p.color("transmission").max_band() > 0.0f;
    return std::make_unique<HallMaterial>(
        k, p.number("ior"), p.color("transmittance"), p.texture("color"), p.texture("specular"),
        p.texture("transmission"), p.is_texture("normal") ? p.texture("normal") : nullptr,
        may_transmit);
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
