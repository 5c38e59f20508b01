// Material `pbr`: glTF 2.0's metallic-roughness model (glTF 2.0 specification, Appendix B),
// evaluated for point, spot and directional lights, with the scene reflected by a mirror ray.
//
//   f = f_diffuse + F·D·V                                        per light, at H = (L + V)/|L + V|
//   F = F0 + (F90 − F0)(1 − V·H)^5                               Schlick (1994)
//   F0 = mix(F0_d, base, metallic),  F90 = mix(s, 1, metallic)
//   F0_d = min(((ior − 1)/(ior + 1))²·specular_color, 1)·s     KHR_materials_specular
//                                                                ("Implementation"), s = specular
//   D = α²/(π((N·H)²(α² − 1) + 1)²),  α = roughness²            GGX / Trowbridge–Reitz
//   V = 1/(2(N·L·√((N·V)²(1 − α²) + α²) + N·V·√((N·L)²(1 − α²) + α²)))
//                                                                Smith height-correlated
//                                                                (Heitz, JCGT 3(2), 2014)
// glint's light intensity I gives a white Lambertian surface the value I·(N·L) (as in hall and
// POV-Ray, no 1/π), i.e. irradiance π·I·(N·L); the light returned is therefore π·f·I·(N·L), and
// a white dielectric with `specular: 0` (no lobe) under the same light matches hall's `color: 1`.
//
// The diffuse term is what the dielectric's highlight lobe leaves, coupled in both directions
// (Kelemen & Szirmay-Kalos, "A Microfacet Based Coupled Specular-Matte BRDF Model with
// Importance Sampling", Eurographics 2001 short papers; Kulla & Conty, "Revisiting Physically
// Based Shading at Imageworks", SIGGRAPH 2017 course):
//
//   f_diffuse = (1 − metallic)·base/π · (1 − E_d(N·L))(1 − E_d(N·V)) / (1 − Ē_d)
//
// E_d(μ) the directional albedo of the dielectric lobe (F0_d, s) and Ē_d = 2∫E_d(μ)μ dμ its
// cosine-weighted mean. It is reciprocal, and for white base a fixed light returns E_d(N·L)
// from the lobe plus (1 − E_d(N·L)) from the diffuse term (∫(1 − E_d(μ_v))cos/π dω = 1 − Ē_d):
// exactly what arrives. The specification's 1 − F(V·H), and the one-sided 1 − E(N·V) used
// before, return more than arrives on a white dielectric of roughness 0.3 (1.149 seen at 75°,
// resp. 1.155 of a light arriving at 85°; the quadratures of tests/unit/pbr_material_test.cpp).
// The metal lobe has no diffuse term beneath it: mixing by metalness keeps each side within what
// arrives. The ambient light is scattered like the diffuse term (its cosine-weighted integral
// over light directions, (1 − E_d(N·V))).
//
// Whitted tracing has no glossy reflection, so the scene is reflected by one mirror ray weighted
// by Schlick's F at N·V and by (1 − roughness)²: a polished surface mirrors its surroundings, a
// rough one shows only the blurred highlights of the lights (whose GGX lobe already holds that
// energy), and the environment's share of a rough lobe is dropped (darker than a path tracer,
// never brighter).
//
// Alpha (glTF 2.0 §3.9.4 "Alpha Coverage"): the coverage c is `alpha` (band 0) for alpha_mode
// blend, 1 or 0 by `alpha_cutoff` for mask, 1 for opaque. The surface returns c times its
// response and lets 1 − c through unchanged and unbent, by a straight transmission lobe that
// uses no depth and by its shadow filter 1 − c: blend is transmission without refraction,
// mask a cut-out that casts no shadow where it is cut.
//
// Written against the material contract only (include/glint/render/material.h): no file of the
// integrator changed to add it.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace {

using namespace glint;

// The split-sum terms of the GGX–Smith–Schlick highlight lobe seen from N·V = c: its directional
// albedo is E = F0·A + F90·B (exact in this form, since Schlick's F is linear in F0 and F90),
// with A and B from Karis's analytic fit ("Physically Based Shading on Mobile", Unreal Engine
// blog, 2014; after Lazarov, "Getting More Physical in Call of Duty: Black Ops II", SIGGRAPH
// 2013 course).
struct SplitSum {
    double a, b;
};
SplitSum split_sum(double c, double roughness) {
    const double r[4] = {roughness * -1.0 + 1.0, roughness * -0.0275 + 0.0425,
                         roughness * -0.572 + 1.04, roughness * 0.022 - 0.04};
    const double a004 = std::min(r[0] * r[0], std::exp2(-9.28 * c)) * r[0] + r[1];
    return {a004 * -1.04 + r[2], a004 * 1.04 + r[3]};
}

// Schlick's Fresnel, F0 + (F90 − F0)(1 − c)^5.
double schlick(double f0, double f90, double c) {
    return f0 + (f90 - f0) * std::pow(1.0 - std::clamp(c, 0.0, 1.0), 5.0);
}

// The lobe's albedo from the fit, per band. The fit undershoots the smooth lobe at grazing
// views, where the lobe's albedo tends to Schlick's F(N·V): the larger of the two is kept (so
// the diffuse term beneath errs dark).
double lobe_albedo(double f0, double f90, double c, double roughness) {
    const SplitSum ab = split_sum(c, roughness);
    return std::clamp(std::max(f0 * ab.a + f90 * ab.b, schlick(f0, f90, c)), 0.0, 1.0);
}

// Ē(r) = 2∫₀¹ E(μ)·μ dμ at roughness steps of 1/k_steps, by the midpoint rule in μ; looked up
// linearly in roughness (E is smooth in roughness, the error is far below the fit's own).
class MeanAlbedo {
  public:
    static constexpr int k_steps = 32;
    MeanAlbedo() = default;
    MeanAlbedo(double f0, double f90) {
        constexpr int n = 256;
        for (int i = 0; i <= k_steps; ++i) {
            const double roughness = double(i) / k_steps;
            double sum = 0.0;
            for (int j = 0; j < n; ++j) {
                const double mu = (j + 0.5) / n;
                sum += lobe_albedo(f0, f90, mu, roughness) * mu;
            }
            m_table[static_cast<std::size_t>(i)] = 2.0 * sum / n;
        }
    }
    double operator()(double roughness) const {
        const double x = std::clamp(roughness, 0.0, 1.0) * k_steps;
        const int i = std::min(static_cast<int>(x), k_steps - 1);
        const double t = x - i;
        return m_table[static_cast<std::size_t>(i)] * (1.0 - t) +
               m_table[static_cast<std::size_t>(i + 1)] * t;
    }

  private:
    std::array<double, k_steps + 1> m_table{};
};

class PbrMaterial final : public Material {
  public:
    enum class AlphaMode { opaque, mask, blend };

    PbrMaterial(TexturePtr base, TexturePtr metallic_roughness, double metallic, double roughness,
                double ior, double specular, const Color& specular_color, TexturePtr emission,
                TexturePtr alpha, AlphaMode alpha_mode, double alpha_cutoff)
        : m_base(std::move(base)), m_metallic_roughness(std::move(metallic_roughness)),
          m_metallic(metallic), m_roughness(roughness), m_f90_dielectric(specular),
          m_emission(std::move(emission)), m_alpha(std::move(alpha)), m_alpha_mode(alpha_mode),
          m_alpha_cutoff(alpha_cutoff) {
        const double f0_ior = std::pow((ior - 1.0) / (ior + 1.0), 2.0);
        for (int b = 0; b < Color::k_bands; ++b) {
            m_f0_dielectric[b] = std::min(f0_ior * specular_color[b], 1.0) * specular;
            m_mean[static_cast<std::size_t>(b)] = MeanAlbedo(m_f0_dielectric[b], specular);
        }
    }

    Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const override {
        const float c = coverage(hit.point);
        if (c < 1.0f)
            lobes.add({hit.direction, Color(1.0f - c), 1.0f - c, 1.0f, Lobe::Kind::transmission,
                       false, false, -1});
        if (c <= 0.0f) return Color(0.0f);
        return shade_surface(hit, lights, lobes, c);
    }

    Color shadow_filter(const SurfacePoint& p, const Crossing&) const override {
        return Color(1.0f - coverage(p)); // opaque where covered
    }
    bool transmits() const override { return m_alpha_mode != AlphaMode::opaque; }
    // The diffuse colour of glTF's metallic-roughness model, c_diff = base·(1 − metallic)
    // (glTF 2.0 Appendix B.3.5), times the coverage.
    Color albedo(const SurfacePoint& p) const override {
        const Color base = m_base->eval(p.texture) * p.vertex_color;
        const double metallic =
            std::clamp(m_metallic * m_metallic_roughness->eval(p.texture)[2], 0.0, 1.0);
        return base * static_cast<float>((1.0 - metallic) * coverage(p));
    }
    bool uses_uv() const override {
        return m_base->uses_uv() || m_metallic_roughness->uses_uv() || m_emission->uses_uv() ||
               (m_alpha_mode != AlphaMode::opaque && m_alpha->uses_uv());
    }
    bool uses_differentials() const override {
        return m_base->uses_differentials() || m_metallic_roughness->uses_differentials() ||
               m_emission->uses_differentials() ||
               (m_alpha_mode != AlphaMode::opaque && m_alpha->uses_differentials());
    }

  private:
    float coverage(const SurfacePoint& p) const {
        if (m_alpha_mode == AlphaMode::opaque) return 1.0f;
        const float a = m_alpha->eval(p.texture)[0];
        if (m_alpha_mode == AlphaMode::mask) return a >= m_alpha_cutoff ? 1.0f : 0.0f;
        return std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 1.0f;
    }

    // The covered surface's response, × `c`; its mirror lobe too.
    Color shade_surface(const ShadingHit& hit, LightQuery& lights, Lobes& lobes, float c) const {
        const SurfacePoint& p = hit.point;
        // glTF 2.0 §3.7.2.1: COLOR_0 multiplies the base colour.
        const Color base = m_base->eval(p.texture) * p.vertex_color;
        // glTF: roughness in the green channel, metalness in the blue one, times the factors.
        const Color mr = m_metallic_roughness->eval(p.texture);
        const double metallic = std::clamp(m_metallic * mr[2], 0.0, 1.0);
        const double roughness = std::clamp(m_roughness * mr[1], 0.0, 1.0);
        // α below 1e-3 turns D into a spike no float holds; the mirror ray carries that case.
        const double alpha = std::max(roughness * roughness, 1e-3);
        const double a2 = alpha * alpha;
        const Vec3d n = to_double(p.normal);
        const Vec3d v = to_double(p.outgoing);
        const double n_v = std::max(n.dot(v), 1e-6);
        double f0[Color::k_bands], f90[Color::k_bands];
        // diffuse_v = (1 − metallic)·base·(1 − E_d(N·V)): the ambient weight, and the view's
        // half of the coupled diffuse term, which adds (1 − E_d(N·L))/(1 − Ē_d) per light.
        double diffuse_v[Color::k_bands], mean_left[Color::k_bands];
        for (int b = 0; b < Color::k_bands; ++b) {
            f0[b] = m_f0_dielectric[b] + (base[b] - m_f0_dielectric[b]) * metallic;
            f90[b] = m_f90_dielectric + (1.0 - m_f90_dielectric) * metallic;
            const double e_v = lobe_albedo(m_f0_dielectric[b], m_f90_dielectric, n_v, roughness);
            diffuse_v[b] = base[b] * (1.0 - metallic) * (1.0 - e_v);
            mean_left[b] = 1.0 - m_mean[static_cast<std::size_t>(b)](roughness);
        }
        const LocalTerms& terms = lights.terms();

        Color result = m_emission->eval(p.texture);
        if (terms.ambient) {
            Color ambient;
            for (int b = 0; b < Color::k_bands; ++b) ambient[b] = static_cast<float>(diffuse_v[b]);
            result += ambient * lights.ambient();
        }
        for (std::size_t j = 0; j < lights.count(); ++j) {
            const LightSample& ls = lights.sample(j);
            const Vec3d l = to_double(ls.direction);
            const double n_l = n.dot(l);
            if (n_l <= 0.0 || ls.intensity.is_black()) continue;
            if (!terms.diffuse && !terms.highlights) continue;
            const Color light_in = lights.arriving(j, LightQuery::Side::front);
            if (light_in.is_black()) continue;
            const Vec3d h = (l + v).normalized();
            const double n_h = std::max(n.dot(h), 0.0);
            const double v_h = v.dot(h);
            const double denom = n_h * n_h * (a2 - 1.0) + 1.0;
            const double d = a2 / (k_pi * denom * denom);
            const double vis = 0.5 / (n_l * std::sqrt(n_v * n_v * (1.0 - a2) + a2) +
                                      n_v * std::sqrt(n_l * n_l * (1.0 - a2) + a2));
            Color scattered;
            for (int b = 0; b < Color::k_bands; ++b) {
                // π·f·(N·L): the 1/π of the diffuse term cancels (see the header).
                double diffuse = 0.0;
                if (terms.diffuse && diffuse_v[b] > 0.0 && mean_left[b] > 1e-9) {
                    const double e_l =
                        lobe_albedo(m_f0_dielectric[b], m_f90_dielectric, n_l, roughness);
                    diffuse = diffuse_v[b] * (1.0 - e_l) / mean_left[b];
                }
                // A shadowless (fill) light lights only the diffuse term.
                const double specular = terms.highlights && !ls.shadowless
                                            ? k_pi * schlick(f0[b], f90[b], v_h) * d * vis
                                            : 0.0;
                scattered[b] = static_cast<float>((diffuse + specular) * n_l);
            }
            result += light_in * scattered;
        }

        const double gloss = (1.0 - roughness) * (1.0 - roughness);
        Color mirror;
        for (int b = 0; b < Color::k_bands; ++b)
            mirror[b] = static_cast<float>(schlick(f0[b], f90[b], n_v) * gloss * c);
        if (mirror.max_band() > 0.0f)
            lobes.add({reflect(hit.direction, n), mirror, mirror.max_band(), 1.0f,
                       Lobe::Kind::reflection, false, true, -1});
        return result * c;
    }

    TexturePtr m_base, m_metallic_roughness;
    double m_metallic, m_roughness;
    double m_f0_dielectric[Color::k_bands];        // F0_d per band (see the header)
    double m_f90_dielectric;                       // s
    std::array<MeanAlbedo, Color::k_bands> m_mean; // Ē_d per band
    TexturePtr m_emission;
    TexturePtr m_alpha;
    AlphaMode m_alpha_mode;
    double m_alpha_cutoff;
};

const std::vector<ParamSpec> k_params = {
    {"base_color",
     ParamType::color,
     Color(1.0f),
     0.0,
     1.0,
     "base colour: diffuse albedo of dielectrics, F0 of metals, linear RGB (or a texture)",
     {},
     false,
     true},
    {"metallic",
     ParamType::number,
     1.0,
     0.0,
     1.0,
     "metalness factor (glTF metallicFactor; × the texture's blue channel)",
     {},
     false},
    {"roughness",
     ParamType::number,
     1.0,
     0.0,
     1.0,
     "perceptual roughness factor, α = roughness² (glTF roughnessFactor; × the texture's green "
     "channel)",
     {},
     false},
    {"metallic_roughness",
     ParamType::color,
     Color(1.0f),
     0.0,
     1.0,
     "glTF metallicRoughnessTexture: green = roughness, blue = metalness (or a plain colour)",
     {},
     false,
     true,
     false,
     true},
    {"ior",
     ParamType::number,
     1.5,
     1.0,
     1e3,
     "index of refraction of the dielectric part: F0 = ((ior − 1)/(ior + 1))² (KHR_materials_ior)",
     {},
     false},
    {"specular",
     ParamType::number,
     1.0,
     0.0,
     1.0,
     "dielectric specular factor: F0_d and F90 scale (KHR_materials_specular specularFactor)",
     {},
     false},
    {"specular_color",
     ParamType::color,
     Color(1.0f),
     0.0,
     1e3,
     "dielectric F0 colour: F0_d = min(F0·this, 1) (KHR_materials_specular specularColorFactor)",
     {},
     false},
    {"emission",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e18,
     "emitted light, linear RGB (glTF emissiveFactor × emissiveTexture × strength; or a texture)",
     {},
     false,
     true},
    {"alpha",
     ParamType::color,
     Color(1.0f),
     0.0,
     1.0,
     "coverage in the first band (glTF baseColorFactor alpha × the texture's alpha; or a texture)",
     {},
     false,
     true,
     false,
     true},
    {"alpha_mode",
     ParamType::string,
     std::string("opaque"),
     0,
     0,
     "opaque; mask: covered where alpha >= alpha_cutoff, else cut out; blend: alpha lets 1 − "
     "alpha through unbent (glTF alphaMode)",
     {"opaque", "mask", "blend"},
     false,
     false},
    {"alpha_cutoff",
     ParamType::number,
     0.5,
     0.0,
     1.0,
     "alpha_mode mask: the coverage threshold (glTF alphaCutoff)",
     {},
     false},
};

PbrMaterial::AlphaMode alpha_mode(const std::string& name) {
    return name == "mask"    ? PbrMaterial::AlphaMode::mask
           : name == "blend" ? PbrMaterial::AlphaMode::blend
                             : PbrMaterial::AlphaMode::opaque;
}

std::unique_ptr<Material> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<PbrMaterial>(
        p.texture("base_color"), p.texture("metallic_roughness"), p.number("metallic"),
        p.number("roughness"), p.number("ior"), p.number("specular"), p.color("specular_color"),
        p.texture("emission"), p.texture("alpha"), alpha_mode(p.string("alpha_mode")),
        p.number("alpha_cutoff"));
}

PluginDescriptor descriptor() {
    return material_plugin(
        "pbr",
        "glTF 2.0 metallic-roughness: GGX highlights with Smith visibility and Schlick Fresnel "
        "from the lights, a coupled diffuse term taking what the highlight leaves, a mirror ray "
        "fading with roughness.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
