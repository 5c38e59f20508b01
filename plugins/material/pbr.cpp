// Material `pbr`: glTF 2.0's metallic-roughness model (glTF 2.0 specification, Appendix B),
// evaluated for point, spot and directional lights, with the scene reflected by a mirror ray.
//
//   f = (1 − E(N·V))·(1 − metallic)·base/π  +  F·D·V           per light, at H = (L + V)/|L + V|
//   F = F0 + (1 − F0)(1 − V·H)^5                                 Schlick (1994)
//   F0 = mix(((ior − 1)/(ior + 1))², base, metallic)
//   D = α²/(π((N·H)²(α² − 1) + 1)²),  α = roughness²            GGX / Trowbridge–Reitz
//   V = 1/(2(N·L·√((N·V)²(1 − α²) + α²) + N·V·√((N·L)²(1 − α²) + α²)))
//                                                                Smith height-correlated
//                                                                (Heitz, JCGT 3(2), 2014)
// glint's light intensity I gives a white Lambertian surface the value I·(N·L) (as in hall and
// POV-Ray, no 1/π), i.e. irradiance π·I·(N·L); the light returned is therefore π·f·I·(N·L), and
// a white dielectric diffuser under the same light matches hall's `color: 1`.
//
// The diffuse weight 1 − E(N·V), E the highlight lobe's directional albedo, replaces the
// specification's 1 − F(V·H), which returns up to 15 % more light than arrives at grazing views
// (measured by tests/unit/pbr_material_test.cpp); the ambient light is scattered like the
// diffuse term.
//
// Whitted tracing has no glossy reflection, so the scene is reflected by one mirror ray weighted
// by Schlick's F at N·V and by (1 − roughness)²: a polished surface mirrors its surroundings, a
// rough one shows only the blurred highlights of the lights (whose GGX lobe already holds that
// energy), and the environment's share of a rough lobe is dropped (darker than a path tracer,
// never brighter).
//
// Written against the material contract only (include/glint/render/material.h): no file of the
// integrator changed to add it.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

// The directional albedo of the GGX–Smith–Schlick highlight lobe seen from N·V = c, as
// E = F0·A + B (exact in this form, since Schlick's F is linear in F0), with A and B from
// Karis's analytic fit ("Physically Based Shading on Mobile", Unreal Engine blog, 2014; after
// Lazarov, "Getting More Physical in Call of Duty: Black Ops II", SIGGRAPH 2013 course).
Color highlight_albedo(const Color& f0, double c, double roughness) {
    const double r[4] = {roughness * -1.0 + 1.0, roughness * -0.0275 + 0.0425,
                         roughness * -0.572 + 1.04, roughness * 0.022 - 0.04};
    const double a004 = std::min(r[0] * r[0], std::exp2(-9.28 * c)) * r[0] + r[1];
    const double a = a004 * -1.04 + r[2], b = a004 * 1.04 + r[3];
    Color out;
    for (int band = 0; band < Color::k_bands; ++band)
        out[band] = static_cast<float>(std::clamp(f0[band] * a + b, 0.0, 1.0));
    return out;
}

// Schlick's Fresnel per band, F0 + (1 − F0)(1 − c)^5.
Color schlick(const Color& f0, double c) {
    const double m = std::pow(1.0 - std::clamp(c, 0.0, 1.0), 5.0);
    Color out;
    for (int b = 0; b < Color::k_bands; ++b) out[b] = static_cast<float>(f0[b] + (1.0 - f0[b]) * m);
    return out;
}

class PbrMaterial final : public Material {
  public:
    PbrMaterial(TexturePtr base, TexturePtr metallic_roughness, double metallic, double roughness,
                double ior, const Color& emission)
        : m_base(std::move(base)), m_metallic_roughness(std::move(metallic_roughness)),
          m_metallic(metallic), m_roughness(roughness),
          m_f0_dielectric(std::pow((ior - 1.0) / (ior + 1.0), 2.0)), m_emission(emission) {}

    Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const override {
        const SurfacePoint& p = hit.point;
        const Color base = m_base->eval(p.texture);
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
        Color f0;
        for (int b = 0; b < Color::k_bands; ++b)
            f0[b] = static_cast<float>(m_f0_dielectric + (base[b] - m_f0_dielectric) * metallic);
        // What the highlight lobe does not reflect is left to the diffuse term: its weight is
        // 1 − E(N·V), so the two never return more than arrives.
        // The fit undershoots the smooth lobe at grazing views, where the lobe's albedo tends to
        // Schlick's F(N·V): the larger of the two is kept.
        const Color fit = highlight_albedo(f0, n_v, roughness), f_v = schlick(f0, n_v);
        Color highlight;
        for (int b = 0; b < Color::k_bands; ++b) highlight[b] = std::max(fit[b], f_v[b]);
        Color diffuse_albedo;
        for (int b = 0; b < Color::k_bands; ++b)
            diffuse_albedo[b] =
                static_cast<float>(base[b] * (1.0 - metallic) * (1.0 - highlight[b]));
        const LocalTerms& terms = lights.terms();

        Color result = m_emission;
        if (terms.ambient) result += diffuse_albedo * lights.ambient();
        for (std::size_t j = 0; j < lights.count(); ++j) {
            const LightSample& ls = lights.sample(j);
            const Vec3d l = to_double(ls.direction);
            const double n_l = n.dot(l);
            if (n_l <= 0.0 || ls.intensity.max_band() <= 0.0f) continue;
            if (!terms.diffuse && !terms.highlights) continue;
            const Color light_in = lights.arriving(j, LightQuery::Side::front);
            if (light_in.max_band() <= 0.0f) continue;
            const Vec3d h = (l + v).normalized();
            const double n_h = std::max(n.dot(h), 0.0);
            const Color f = schlick(f0, v.dot(h));
            const double denom = n_h * n_h * (a2 - 1.0) + 1.0;
            const double d = a2 / (k_pi * denom * denom);
            const double vis = 0.5 / (n_l * std::sqrt(n_v * n_v * (1.0 - a2) + a2) +
                                      n_v * std::sqrt(n_l * n_l * (1.0 - a2) + a2));
            Color scattered;
            for (int b = 0; b < Color::k_bands; ++b) {
                // π·f·(N·L): the 1/π of the diffuse term cancels (see the header).
                const double diffuse = terms.diffuse ? diffuse_albedo[b] : 0.0;
                const double specular = terms.highlights ? k_pi * f[b] * d * vis : 0.0;
                scattered[b] = static_cast<float>((diffuse + specular) * n_l);
            }
            result += light_in * scattered;
        }

        const double gloss = (1.0 - roughness) * (1.0 - roughness);
        const Color mirror = schlick(f0, n_v) * static_cast<float>(gloss);
        if (mirror.max_band() > 0.0f)
            lobes.add({reflect(hit.direction, n), mirror, mirror.max_band(), 1.0f,
                       Lobe::Kind::reflection, false, true, -1});
        return result;
    }

    Color shadow_filter(const SurfacePoint&, const Crossing&) const override {
        return Color(0.0f); // opaque
    }
    bool uses_uv() const override { return m_base->uses_uv() || m_metallic_roughness->uses_uv(); }

  private:
    TexturePtr m_base, m_metallic_roughness;
    double m_metallic, m_roughness;
    double m_f0_dielectric; // ((ior − 1)/(ior + 1))²
    Color m_emission;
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
     true},
    {"ior",
     ParamType::number,
     1.5,
     1.0,
     1e3,
     "index of refraction of the dielectric part: F0 = ((ior − 1)/(ior + 1))² (KHR_materials_ior)",
     {},
     false},
    {"emission",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e18,
     "emitted light, linear RGB (glTF emissiveFactor × strength)",
     {},
     false},
};

std::unique_ptr<Material> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<PbrMaterial>(p.texture("base_color"), p.texture("metallic_roughness"),
                                         p.number("metallic"), p.number("roughness"),
                                         p.number("ior"), p.color("emission"));
}

PluginDescriptor descriptor() {
    return material_plugin(
        "pbr",
        "glTF 2.0 metallic-roughness: GGX highlights with Smith visibility and Schlick Fresnel "
        "from the lights, diffuse weighted by what the highlight leaves, a mirror ray fading "
        "with roughness.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
