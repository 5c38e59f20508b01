// Material `povray`: POV-Ray 3.7's pigment, finish and interior with POV-Ray's semantics
// (shared/reference povray-3.7.md §3–4), so that a scene written with it renders what POV-Ray
// renders. Parameter names and defaults are POV-Ray's keywords and defaults (ambient 0.1,
// diffuse 0.6, roughness 0.05, ior 1, fade_color black, ...). The material computes POV-Ray's
// local terms (§3.1) and scatters POV-Ray's bounce (§3.5) as lobes; docs/povray-compat.md lists
// where it differs from hall.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace {

using namespace glint;

struct Finish {
    float filter = 0.0f;   // f
    float transmit = 0.0f; // t
    Color ambient{0.1f};   // k_a (× the ambient light)
    Color emission{0.0f};
    float diffuse = 0.6f, brilliance = 1.0f;
    float phong = 0.0f, phong_size = 40.0f;
    float specular = 0.0f, roughness = 0.05f;
    float metallic = 0.0f; // highlight tint
    Color reflection_min{0.0f}, reflection_max{0.0f};
    float reflection_falloff = 1.0f;
    bool reflection_fresnel = false;
    float reflection_metallic = 0.0f;
    float reflection_exponent = 1.0f;
    bool conserve_energy = false;
};

// POV-Ray's interior (§4.4): fade instead of Beer–Lambert. It attenuates shadow rays along the
// way (only with fade_power > 0), and light refracted out at the far surface (fade()), never the
// camera or reflected rays inside.
class FadeInterior final : public Medium {
  public:
    FadeInterior(double ior, double fade_distance, double fade_power, const Color& fade_color)
        : Medium(ior), m_distance(fade_distance), m_power(fade_power), m_color(fade_color) {}

    Color attenuation(double distance, bool shadow_ray) const override {
        if (shadow_ray && m_power > 0.0) return fade(distance);
        return Color(1.0f);
    }

    // Fade over distance d: exponential for fade_power >= 1000, else Cf + (1 − Cf)/(1 +
    // (d/fd)^p); fade_distance within 1e-10 of 0 is off.
    Color fade(double d) const {
        if (!(std::fabs(m_distance) > 1e-10)) return Color(1.0f);
        Color out;
        for (int b = 0; b < Color::k_bands; ++b) {
            const double cf = m_color[b];
            out[b] = static_cast<float>(
                m_power >= 1000.0 ? std::exp(-(1.0 - cf) * d / m_distance)
                                  : cf + (1.0 - cf) / (1.0 + std::pow(d / m_distance, m_power)));
        }
        return out;
    }

  private:
    double m_distance, m_power;
    Color m_color;
};

// POV-Ray's metallic tint factor F_m(θ) (§3.1).
double metallic_fresnel(double theta) {
    const double x = 2.0 * theta / k_pi - 1.12;
    return std::clamp(0.014567225 / (x * x) - 0.011612903, 0.0, 1.0);
}

// 1 + m·(1 − F_m(θ))·(C − 1): highlights and reflections tinted by the pigment.
Color metallic_tint(float metallic, const Color& pigment, double cos_theta) {
    if (metallic == 0.0f) return Color(1.0f);
    const double f = metallic_fresnel(std::acos(std::clamp(cos_theta, -1.0, 1.0)));
    Color out;
    for (int b = 0; b < Color::k_bands; ++b)
        out[b] = static_cast<float>(1.0 + metallic * (1.0 - f) * (pigment[b] - 1.0));
    return out;
}

// POV-Ray's Fresnel (§3.3): n = n_t/n_i, c = cosθi, g = √(n² + c² − 1),
// F = ½ (g−c)²/(g+c)² [1 + (c(g+c) − 1)²/(c(g−c) + 1)²], 1 when n² + c² − 1 ≤ 0.
double reflection_fresnel(double c, double n) {
    const double g2 = n * n + c * c - 1.0;
    if (g2 <= 0.0) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

class PovrayMaterial final : public Material {
  public:
    PovrayMaterial(const Finish& finish, const FadeInterior& interior, TexturePtr pigment,
                   TexturePtr normal)
        : m_finish(finish), m_interior(interior), m_pigment(std::move(pigment)),
          m_normal(std::move(normal)) {}

    // Local terms with opacity α = 1 − f − t, Phong on the mirrored view ray and Blinn specular
    // (neither scaled by N·L or α) (§3.1); then the bounce (§3.5): reflectivity constant,
    // falloff or Fresnel with metallic tint and exponent; transmission F_t = f·C + t at every
    // crossing (× (1 − ρ) with conserve_energy), fade only on light refracted out, total
    // internal reflection as a 100 % mirror ray replacing reflection, an ior-1 continuation that
    // does not use up depth, and refraction only when the luminance of F_t passes the cut-off.
    Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const override {
        const Finish& pf = m_finish;
        const Color c = m_pigment->eval(hit.point.texture);
        const float alpha = 1.0f - pf.filter - pf.transmit;
        const Vec3d& d = hit.direction;
        // A normal pattern perturbs the normal that faces the ray for every term below: the
        // lights, the highlights, reflection and refraction (§3.4.6.2); offsets and the medium
        // stack keep the geometric one (the integrator's).
        const Vec3d nd = m_normal
                             ? m_normal->perturb(hit.point.texture, to_double(hit.point.normal))
                             : to_double(hit.point.normal);
        const Vec3f n = to_float(nd);
        const double cos_i = std::clamp(-d.dot(nd), 0.0, 1.0);
        const LocalTerms& terms = lights.terms();

        Color result;
        if (terms.ambient) result += c * pf.ambient * lights.ambient() * alpha;
        result += c * pf.emission * alpha;
        const Vec3f rv = to_float(reflect(d, nd)); // mirrored view ray
        for (std::size_t j = 0; j < lights.count(); ++j) {
            const LightSample& ls = lights.sample(j);
            const float cos_l = n.dot(ls.direction);
            if (cos_l < 1e-10f || ls.intensity.max_band() <= 0.0f) continue; // back-facing light
            const Color light_in = lights.arriving(j, LightQuery::Side::front);
            if (light_in.max_band() <= 0.0f) continue;
            if (terms.diffuse && pf.diffuse > 0.0f)
                // Brilliance 1 (the default) skips the pow: pow(x, 1) is x exactly.
                result += light_in * c *
                          (alpha * pf.diffuse *
                           (pf.brilliance == 1.0f ? cos_l : std::pow(cos_l, pf.brilliance)));
            // A shadowless (fill) light adds no phong or specular highlight (povray-3.7.md §2).
            if (!terms.highlights || ls.shadowless) continue;
            const Color tint = metallic_tint(pf.metallic, c, cos_l);
            if (pf.phong > 0.0f) {
                const float cos_r = rv.dot(ls.direction);
                if (cos_r > 0.0f && !(pf.phong_size >= 60.0f && cos_r <= 0.0008f))
                    result += light_in * tint * (pf.phong * std::pow(cos_r, pf.phong_size));
            }
            if (pf.specular > 0.0f) {
                const Vec3f h = (ls.direction - to_float(d)).normalized();
                const float cos_h = n.dot(h);
                if (cos_h > 0.0f)
                    result +=
                        light_in * tint * (pf.specular * std::pow(cos_h, 1.0f / pf.roughness));
            }
        }

        // Reflectivity ρ and the weight of its ray (§3.3).
        Color rho;
        if (pf.reflection_fresnel) {
            const float f =
                static_cast<float>(reflection_fresnel(cos_i, hit.crossing.relative_ior));
            rho = pf.reflection_max * f + pf.reflection_min * (1.0f - f);
        } else {
            // Falloff 1 (the default) skips the pow: pow(x, 1) is x exactly.
            const float k =
                static_cast<float>(pf.reflection_falloff == 1.0f
                                       ? 1.0 - cos_i
                                       : std::pow(1.0 - cos_i, double(pf.reflection_falloff)));
            rho = pf.reflection_max * k + pf.reflection_min * (1.0f - k);
        }
        rho = rho * metallic_tint(pf.reflection_metallic, c, cos_i);
        const float rho_weight = pf.reflection_fresnel ? rho.max_band()
                                                       : std::max(pf.reflection_max.max_band(),
                                                                  pf.reflection_min.max_band());

        // Transmission (§3.4, §3.5, §4), before reflection as POV-Ray adds them.
        Color ft = c * pf.filter + Color(pf.transmit);
        if (pf.conserve_energy)
            for (int b = 0; b < Color::k_bands; ++b) ft[b] *= std::min(1.0f, 1.0f - rho[b]);
        const float tau = std::fabs(0.297f * ft[0] + 0.589f * ft[1] + 0.114f * ft[2]);
        if (tau > hit.cutoff) {
            // Fade applies to what is refracted out of the object the ray was inside.
            const Color fade = hit.crossing.entering ? Color(1.0f) : fade_of_arriving(hit);
            const float importance = std::max({ft[0], ft[1], ft[2]});
            const double eta = 1.0 / hit.crossing.relative_ior; // Heckbert's η = n_i / n_t
            if (std::fabs(eta - 1.0) < 1e-10) {
                // ior 1: the ray continues straight on and does not use up depth (§4.2).
                lobes.add(
                    {d, fade * ft, importance, 1.0f, Lobe::Kind::transmission, true, false, -1});
            } else if (const std::optional<Vec3d> refracted =
                           refract(d, nd, hit.crossing.relative_ior)) {
                lobes.add({*refracted, fade * ft, importance, 1.0f, Lobe::Kind::transmission, true,
                           true, -1});
            } else {
                // Total internal reflection: the mirror ray at 100 %, not filtered by F_t, in
                // place of the reflection that follows.
                const int at = static_cast<int>(lobes.size());
                lobes.add({reflect(d, nd), fade, importance, 1.0f, Lobe::Kind::transmission, false,
                           true, static_cast<std::int8_t>(at + 1)});
            }
        }
        if (rho.max_band() > 0.0f) {
            const float power =
                pf.reflection_exponent != 1.0f ? 1.0f / pf.reflection_exponent : 1.0f;
            lobes.add(
                {reflect(d, nd), rho, rho_weight, power, Lobe::Kind::reflection, false, true, -1});
        }
        return result;
    }

    // POV-Ray: f·C + t at every crossing, no Fresnel; opaque without filter and transmit.
    Color shadow_filter(const SurfacePoint& point, const Crossing&) const override {
        if (m_finish.filter <= 0.0f && m_finish.transmit <= 0.0f) return Color(0.0f);
        return m_pigment->eval(point.texture) * m_finish.filter + Color(m_finish.transmit);
    }

    const Medium* interior() const override { return &m_interior; }
    // Every POV-Ray object has an interior; it transmits when its pigment has filter/transmit.
    bool transmits() const override { return m_finish.filter > 0.0f || m_finish.transmit > 0.0f; }
    bool uses_uv() const override {
        return m_pigment->uses_uv() || (m_normal && m_normal->uses_uv());
    }
    // What the diffuse term multiplies the light by (shade(): C·(1 − f − t)·k_d).
    Color albedo(const SurfacePoint& point) const override {
        return m_pigment->eval(point.texture) *
               ((1.0f - m_finish.filter - m_finish.transmit) * m_finish.diffuse);
    }

  private:
    // The fade of the interior the ray arrives from, over the distance it travelled there: a
    // POV-Ray interior fades, any other medium (or none) does not here.
    static Color fade_of_arriving(const ShadingHit& hit) {
        const auto* interior = dynamic_cast<const FadeInterior*>(hit.arriving_medium);
        return interior ? interior->fade(hit.arriving_distance) : Color(1.0f);
    }

    Finish m_finish;
    FadeInterior m_interior;
    TexturePtr m_pigment;
    TexturePtr m_normal; // nullptr: the normal is not perturbed
};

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
     "normal perturbation (POV-Ray normal { }): a pattern texture with its `amount`; none "
     "when not given",
     {},
     false,
     true,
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
     -1e6,
     1e6,
     "finish ambient k_a (× ambient light)",
     {},
     false,
     false},
    {"emission", ParamType::color, Color(0.0f), -1e6, 1e6, "finish emission", {}, false, false},
    {"diffuse", ParamType::number, 0.6, -1e6, 1e6, "finish diffuse k_d", {}, false, false},
    {"brilliance", ParamType::number, 1.0, 0.0, 1e6, "exponent on N·L", {}, false, false},
    {"phong",
     ParamType::number,
     0.0,
     -1e6,
     1e6,
     "Phong highlight on the mirrored view ray",
     {},
     false,
     false},
    {"phong_size", ParamType::number, 40.0, 0.0, 1e6, "Phong exponent", {}, false, false},
    {"specular",
     ParamType::number,
     0.0,
     -1e6,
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
    Finish f;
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
    const FadeInterior interior(p.number("ior"), p.number("fade_distance"), p.number("fade_power"),
                                p.color("fade_color"));
    return std::make_unique<PovrayMaterial>(f, interior, p.texture("pigment"),
                                            p.is_texture("normal") ? p.texture("normal") : nullptr);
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
