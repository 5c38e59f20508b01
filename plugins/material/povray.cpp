// Material `povray`: POV-Ray 3.7's pigment, finish and interior with POV-Ray's semantics
// (shared/reference povray-3.7.md §3–4), so that a scene written with it renders what POV-Ray
// renders. Parameter names and defaults are POV-Ray's keywords and defaults (ambient 0.1,
// diffuse 0.6, roughness 0.05, ior 1, fade_color black, ...). The material computes POV-Ray's
// local terms (§3.1) and scatters POV-Ray's bounce (§3.5) as lobes; docs/povray-compat.md lists
// where it differs from hall.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/fresnel.h"
#include "glint/render/pattern.h"
#include "glint/render/povray_layer.h"
#include "glint/render/povray_surface_params.h"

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
    bool legacy_filter = false; // POV-Ray 3.6's opacity (opacity() below)
    // POV-Ray's double_illuminate object modifier (reference §3.4.5.5.9): lights behind the
    // surface light it too (local_terms()).
    bool double_illuminate = false;
};

// The opacity α of the local terms (ambient, emission, diffuse; not the highlights): 1 − f − t
// (POV-Ray 3.7), or under POV-Ray 3.6 rules 1 − t − f·max(r, g, b) of the pigment colour C.
// Measured with POV-Ray 3.7 under #version 3.6 and 3.7: a filtering polygon in ambient light
// over backgrounds of 4 colours, C and (f, t) varied (docs/povray-compat.md "Filter under
// #version 3.6"); f·C·behind + t·behind is the same in both.
[[gnu::always_inline]] inline float opacity(const Finish& pf, const Color& c) {
    if (!pf.legacy_filter) return 1.0f - pf.filter - pf.transmit;
    return 1.0f - pf.transmit - pf.filter * std::max({c[0], c[1], c[2]});
}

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
// Inlined: it is asked per light and hit, and with metallic 0 (the default) returns at once.
[[gnu::always_inline]] inline Color metallic_tint(float metallic, const Color& pigment,
                                                  double cos_theta) {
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

// The reflectivity ρ at cosθ_i (§3.3) and the importance of its ray.
struct Reflectivity {
    Color rho;
    float weight = 0.0f;
};

// Inlined (as they were before layers) so that a material without layers costs what it did.
[[gnu::always_inline]] inline Reflectivity reflectivity(const Finish& pf, const Color& c,
                                                        double cos_i, double relative_ior) {
    Reflectivity r;
    if (pf.reflection_fresnel) {
        const float f = static_cast<float>(reflection_fresnel(cos_i, relative_ior));
        r.rho = pf.reflection_max * f + pf.reflection_min * (1.0f - f);
    } else {
        // Falloff 1 (the default) skips the pow: pow(x, 1) is x exactly.
        const float k = static_cast<float>(
            pf.reflection_falloff == 1.0f ? 1.0 - cos_i
                                          : std::pow(1.0 - cos_i, double(pf.reflection_falloff)));
        r.rho = pf.reflection_max * k + pf.reflection_min * (1.0f - k);
    }
    r.rho = r.rho * metallic_tint(pf.reflection_metallic, c, cos_i);
    r.weight = pf.reflection_fresnel
                   ? r.rho.max_band()
                   : std::max(pf.reflection_max.max_band(), pf.reflection_min.max_band());
    return r;
}

// The mirror direction about the perturbed normal n, kept above the raw surface (normal raw,
// both facing the ray), as POV-Ray 3.7 does (reference §3.3 notes a fix-up; its rule is not in
// the manual, so it was measured): when d mirrored about n points below the raw surface, it is
// mirrored back up about the raw surface if it still leaves the perturbed one, and otherwise the
// ray is mirrored about the raw normal alone. Measured on textures/patterns/gradient.pov at
// 160×120 against POV-Ray (pixels over 1e-3): no fix-up 20.6 %, always about the raw normal
// 12.0 %, always mirrored back up 0.77 %, this rule 0.010 % (docs/povray-compat.md).
[[gnu::always_inline]] inline Vec3d povray_reflect(const Vec3d& d, const Vec3d& n,
                                                   const Vec3d& raw) {
    const Vec3d r = reflect(d, n);
    const double below = r.dot(raw);
    if (below >= 0.0) return r;
    if (r.dot(n) < 0.0) return reflect(d, raw);
    return r - raw * (2.0 * below);
}

// Local terms with opacity α (opacity()), Phong on the mirrored view ray and Blinn specular
// (neither scaled by N·L or α) (§3.1), for pigment colour c and shading normal nd.
[[gnu::always_inline]] inline Color local_terms(const Finish& pf, const Color& c, const Vec3d& d,
                                                const Vec3d& nd, LightQuery& lights) {
    const float alpha = opacity(pf, c);
    const Vec3f n = to_float(nd);
    const LocalTerms& terms = lights.terms();
    Color result;
    if (terms.ambient) result += c * pf.ambient * lights.ambient() * alpha;
    result += c * pf.emission * alpha;
    const Vec3f rv = to_float(reflect(d, nd)); // mirrored view ray
    for (std::size_t j = 0; j < lights.count(); ++j) {
        const LightSample& ls = lights.sample(j);
        float cos_l = n.dot(ls.direction);
        // A light behind the surface lights it only under double_illuminate, through the
        // surface, with |N·L| for the diffuse term; the highlights are computed as for any
        // light (measured with POV-Ray 3.7 on a disc lit from behind: diffuse 0.6·C·|N·L|, a
        // Blinn highlight where N·H > 0, no Phong one since the mirrored view ray leaves on
        // the viewer's side).
        const bool behind = cos_l < 1e-10f;
        if ((behind && !pf.double_illuminate) || ls.intensity.is_black()) continue;
        if (behind) cos_l = std::max(0.0f, -cos_l);
        const Color light_in =
            lights.arriving(j, behind ? LightQuery::Side::back : LightQuery::Side::front);
        if (light_in.is_black()) continue;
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
                result += light_in * tint * (pf.specular * std::pow(cos_h, 1.0f / pf.roughness));
        }
    }
    return result;
}

// The light a layer transmits to what lies below it, f·C + t (§3.4; × (1 − ρ) with
// conserve_energy).
[[gnu::always_inline]] inline Color layer_transmittance(const Finish& pf, const Color& c,
                                                        const Color& rho) {
    Color ft = c * pf.filter + Color(pf.transmit);
    if (pf.conserve_energy)
        for (int b = 0; b < Color::k_bands; ++b) ft[b] *= std::min(1.0f, 1.0f - rho[b]);
    return ft;
}

// A texture layer above the base (POV-Ray's layered texture, reference manual "Layered
// Textures"): its finish, and its `povray_layer` texture, which gives its pigment and perturbs
// the normal for its own terms with its own normal pattern.
struct Layer {
    Finish finish;
    TexturePtr texture;
    const PovrayLayer* varying = nullptr; // its filter/transmit, if they vary (else nullptr)
};

// The finish at a point where a texture gives the filter and transmit (red and green): `f`
// with those, made in `scratch`; else `f` itself (and nothing is made).
const Finish& with_filter_transmit(const Finish& f, const Texture* ft, const TextureContext& at,
                                   std::optional<Finish>& scratch) {
    if (!ft) return f;
    const Color v = ft->eval(at);
    scratch.emplace(f);
    scratch->filter = v[0];
    scratch->transmit = v[1];
    return *scratch;
}
const Finish& layer_finish(const Layer& layer, const TextureContext& at,
                           std::optional<Finish>& scratch) {
    float filter = 0.0f, transmit = 0.0f;
    if (!layer.varying || !layer.varying->filter_transmit(at, filter, transmit))
        return layer.finish;
    scratch.emplace(layer.finish);
    scratch->filter = filter;
    scratch->transmit = transmit;
    return *scratch;
}

// One POV-Ray texture: the pigment, its filter and transmit, the finish, the normal pattern and
// the layers stacked on it. A material is one of them, or a texture_map of several.
struct Surface {
    Finish finish;
    TexturePtr pigment;
    TexturePtr normal;          // nullptr: the normal is not perturbed
    TexturePtr filter_transmit; // nullptr: `filter` and `transmit` hold everywhere
    // A texture_map entry's filter and transmit, when they vary (its povray_layer texture)
    const PovrayLayer* varying = nullptr;
    std::vector<Layer> layers;

    // The finish at a point: with the filter and transmit there when they vary (made in
    // `scratch`), else `finish` itself.
    const Finish& finish_at(const TextureContext& at, std::optional<Finish>& scratch) const {
        // layer_finish()'s rule, written out: through a shared helper GCC inlines differently,
        // 0.1 % more instructions on scenes/qa/shadows_filter.yaml and glass_tir.yaml.
        if (varying) {
            float filter = 0.0f, transmit = 0.0f;
            varying->filter_transmit(at, filter, transmit);
            scratch.emplace(finish);
            scratch->filter = filter;
            scratch->transmit = transmit;
            return *scratch;
        }
        return with_filter_transmit(finish, filter_transmit.get(), at, scratch);
    }

    // Whether every layer may transmit (one whose filter/transmit vary is taken to).
    bool all_transmit() const {
        const auto transmits = [](const Finish& f) { return f.filter > 0.0f || f.transmit > 0.0f; };
        return (filter_transmit || varying || transmits(finish)) &&
               std::all_of(layers.begin(), layers.end(),
                           [&](const Layer& l) { return l.varying || transmits(l.finish); });
    }
    bool uses_uv() const {
        if (pigment->uses_uv() || (normal && normal->uses_uv()) ||
            (filter_transmit && filter_transmit->uses_uv()))
            return true;
        return std::any_of(layers.begin(), layers.end(),
                           [](const Layer& l) { return l.texture->uses_uv(); });
    }
    // Shaded by the layered code: kept, not derived per hit (settle(), once the parts are in
    // place).
    bool layered = false;
    void settle() { layered = !layers.empty() || filter_transmit != nullptr || varying != nullptr; }
};

// The entries of a texture_map that a point blends (POV-Ray's texture_map: each entry's texture
// is shaded whole and the results are blended with the colour map's weights, measured below).
struct MapPoint {
    const Surface* first;
    const Surface* second; // nullptr: `first` alone
    float t;               // the weight of `second`
};

class PovrayMaterial final : public Material {
  public:
    // `map_values` holds the texture_map's entry values (its colour map), `map` their textures.
    PovrayMaterial(Surface surface, const FadeInterior& interior, TexturePtr selector,
                   ColorMap map_values, std::vector<Surface> map)
        : m_surface(std::move(surface)), m_interior(interior), m_selector(std::move(selector)),
          m_map_values(std::move(map_values)), m_map(std::move(map)) {}

    // Local terms (§3.1), then the bounce (§3.5): reflectivity constant, falloff or Fresnel with
    // metallic tint and exponent; transmission F_t = f·C + t at every crossing (× (1 − ρ) with
    // conserve_energy), fade only on light refracted out, total internal reflection as a 100 %
    // mirror ray replacing reflection, an ior-1 continuation that does not use up depth, and
    // refraction only when the luminance of F_t passes the cut-off.
    // Every path ends in a tail call, so that the common one (no footprint, no texture_map)
    // sets up no frame (measured with callgrind on scenes/qa/checker.yaml: otherwise 13 to 16
    // instructions more a hit than before texture maps).
    Color shade(const ShadingHit& hit, LightQuery& lights, Lobes& lobes) const override {
        const TextureContext& t = hit.point.texture;
        if (t.dudx != 0.0f || t.dvdx != 0.0f || t.dudy != 0.0f || t.dvdy != 0.0f ||
            t.dpdx != Vec3d(0.0) || t.dpdy != Vec3d(0.0)) [[unlikely]]
            return shade_at_point(hit, lights, lobes);
        if (m_selector) [[unlikely]]
            return shade_map(hit, lights, lobes);
        // shade_surface() written out: through it GCC no longer tail-calls (checked with
        // objdump), which cost 13 instructions a hit.
        if (m_surface.layered) return shade_with<true>(m_surface, hit, lights, lobes);
        return shade_with<false>(m_surface, hit, lights, lobes);
    }

    // POV-Ray 3.7 samples pigments at the intersection point (its anti-aliasing is
    // supersampling), and QA compares this material with it pixel for pixel: its textures never
    // see the footprint other materials of the scene asked for.
    [[gnu::noinline]] Color shade_at_point(const ShadingHit& hit, LightQuery& lights,
                                           Lobes& lobes) const {
        const TextureContext& t = hit.point.texture;
        ShadingHit point = hit;
        point.point.texture = TextureContext{t.position, t.u, t.v};
        return shade(point, lights, lobes);
    }

    // A texture_map: the two entries' textures shaded whole, their light and their lobes
    // weighted 1 − t and t (POV-Ray 3.7, measured: a plane under gradient x between a matte and
    // a shiny reflecting texture renders as (1 − x)·first + x·second within its half-float
    // output, 4e-4; docs/povray-compat.md "Texture maps"). Each entry scatters at most two
    // lobes, so the two fit the four of a hit. The lights and their shadow rays are the hit's
    // (LightQuery caches them), asked once for both. Out of line, so that shade() without a
    // texture_map stays what it was (measured with callgrind on scenes/qa/checker.yaml: inline, 29
    // more instructions a hit).
    [[gnu::noinline]] Color shade_map(const ShadingHit& hit, LightQuery& lights,
                                      Lobes& lobes) const {
        const MapPoint m = map_point(hit.point.texture);
        if (!m.second) return shade_surface(*m.first, hit, lights, lobes);
        Lobes first, second;
        const Color a = shade_surface(*m.first, hit, lights, first);
        const Color b = shade_surface(*m.second, hit, lights, second);
        add_weighted(lobes, first, 1.0f - m.t);
        add_weighted(lobes, second, m.t);
        return a * (1.0f - m.t) + b * m.t;
    }

    // POV-Ray: f·C + t at every crossing, no Fresnel, the product over the layers (measured,
    // docs/povray-compat.md); opaque without filter and transmit. Under a texture_map, the
    // entries' filters blended by the map's weights.
    Color shadow_filter(const SurfacePoint& point, const Crossing&) const override {
        if (!m_transmits) return Color(0.0f);
        if (!m_selector) return surface_filter(m_surface, point);
        const MapPoint m = map_point(point.texture);
        if (!m.second) return surface_filter(*m.first, point);
        return surface_filter(*m.first, point) * (1.0f - m.t) +
               surface_filter(*m.second, point) * m.t;
    }

    const Medium* interior() const override { return &m_interior; }
    // Every POV-Ray object has an interior; it transmits when the pigments of all its layers
    // have filter/transmit (under a texture_map, those of any entry).
    bool transmits() const override { return m_transmits; }
    bool uses_uv() const override {
        if (!m_selector) return m_surface.uses_uv();
        return m_selector->uses_uv() || std::any_of(m_map.begin(), m_map.end(),
                                                    [](const Surface& s) { return s.uses_uv(); });
    }
    // uses_differentials() stays false: the textures of this material are point-sampled, as
    // POV-Ray's are (shade()).
    // What the diffuse term multiplies the light by (shade(): C·(1 − f − t)·k_d), through the
    // layers as shade() composes them, and blended as a texture_map blends.
    Color albedo(const SurfacePoint& point) const override {
        if (!m_selector) return surface_albedo(m_surface, point);
        const MapPoint m = map_point(point.texture);
        if (!m.second) return surface_albedo(*m.first, point);
        return surface_albedo(*m.first, point) * (1.0f - m.t) +
               surface_albedo(*m.second, point) * m.t;
    }

  private:
    // The fade of the interior the ray arrives from, over the distance it travelled there: a
    // POV-Ray interior fades, any other medium (or none) does not here.
    static Color fade_of_arriving(const ShadingHit& hit) {
        const auto* interior = dynamic_cast<const FadeInterior*>(hit.arriving_medium);
        return interior ? interior->fade(hit.arriving_distance) : Color(1.0f);
    }

    // Two instantiations, so that a single texture runs no code of the layered one.
    Color shade_surface(const Surface& s, const ShadingHit& hit, LightQuery& lights,
                        Lobes& lobes) const {
        if (s.layered) return shade_with<true>(s, hit, lights, lobes);
        return shade_with<false>(s, hit, lights, lobes);
    }

    template <bool Layered>
    Color shade_with(const Surface& s, const ShadingHit& hit, LightQuery& lights,
                     Lobes& lobes) const {
        std::optional<Finish> scratch;
        const Finish& pf = Layered ? s.finish_at(hit.point.texture, scratch) : s.finish;
        const Color c = s.pigment->eval(hit.point.texture);
        const Vec3d& d = hit.direction;
        // POV-Ray turns the object's own normal (for a smooth triangle the interpolated one)
        // to face the ray, N·d ≤ 0 (povray-3.7.md §3.0). The integrator turns the shading
        // normal to the side of the geometric one the ray arrives on, which differs only where
        // an interpolated normal faces away from the ray (silhouettes of smooth meshes):
        // measured on objects/chesmsh.pov, docs/povray-compat.md "Smooth triangles".
        Vec3d raw = to_double(hit.point.normal);
        if (raw.dot(d) > 0.0) raw = -raw;
        // A normal pattern perturbs the normal that faces the ray for every term below: the
        // lights, the highlights, reflection and refraction (§3.4.6.2); offsets and the medium
        // stack keep the geometric one (the integrator's).
        const Vec3d nd = s.normal ? s.normal->perturb(hit.point.texture, raw) : raw;
        const double cos_i = std::clamp(-d.dot(nd), 0.0, 1.0);

        Color result = local_terms(pf, c, d, nd, lights);
        Reflectivity r = reflectivity(pf, c, cos_i, hit.crossing.relative_ior);
        Color ft = layer_transmittance(pf, c, r.rho);
        // Layers, bottom to top, as measured against POV-Ray 3.7 (docs/povray-compat.md,
        // "Layered textures"): each layer is shaded with its own pigment and finish, and what
        // lies below shows through its f·C + t: I = I_layer + (f·C + t)·I_below. The reflections
        // of all layers add up unattenuated by the layers above; the light transmitted through
        // the surface is filtered by every layer.
        if constexpr (Layered) {
            for (const Layer& layer : s.layers) {
                std::optional<Finish> layer_scratch;
                const Finish& lf = layer_finish(layer, hit.point.texture, layer_scratch);
                const Color lc = layer.texture->eval(hit.point.texture);
                const Vec3d ln = layer.texture->perturb(hit.point.texture, raw);
                const Reflectivity lr = reflectivity(lf, lc, std::clamp(-d.dot(ln), 0.0, 1.0),
                                                     hit.crossing.relative_ior);
                const Color lt = layer_transmittance(lf, lc, lr.rho);
                result = local_terms(lf, lc, d, ln, lights) + lt * result;
                r.rho += lr.rho;
                r.weight += lr.weight;
                ft = ft * lt;
            }
        }
        const float tau = std::fabs(0.297f * ft[0] + 0.589f * ft[1] + 0.114f * ft[2]);

        // Transmission (§3.4, §3.5, §4), before reflection as POV-Ray adds them.
        if (tau > hit.cutoff) {
            // Fade applies to what is refracted out of the object the ray was inside.
            const Color fade = hit.crossing.entering ? Color(1.0f) : fade_of_arriving(hit);
            // The magnitude: a negative transmit (f·C + t < 0) still sends the ray, and what it
            // brings back is subtracted (transmitfx.pov's inverting disc, rgb 0.5 transmit -1:
            // 1 − behind).
            const float importance =
                std::max({std::fabs(ft[0]), std::fabs(ft[1]), std::fabs(ft[2])});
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
                // place of the reflection that follows (kept above the raw surface by the same
                // rule as reflection; not measured separately).
                const int at = static_cast<int>(lobes.size());
                lobes.add({povray_reflect(d, nd, raw), fade, importance, 1.0f,
                           Lobe::Kind::transmission, false, true,
                           static_cast<std::int8_t>(at + 1)});
            }
        }
        if (r.rho.max_band() > 0.0f) {
            const float power =
                pf.reflection_exponent != 1.0f ? 1.0f / pf.reflection_exponent : 1.0f;
            lobes.add({povray_reflect(d, nd, raw), r.rho, r.weight, power, Lobe::Kind::reflection,
                       false, true, -1});
        }
        return result;
    }

    // The shadow filter of one texture (inlined: shadow rays ask it at every crossing).
    [[gnu::always_inline]] static Color surface_filter(const Surface& s,
                                                       const SurfacePoint& point) {
        std::optional<Finish> scratch;
        const Finish& pf = s.finish_at(point.texture, scratch);
        Color out = s.pigment->eval(point.texture) * pf.filter + Color(pf.transmit);
        for (const Layer& layer : s.layers) {
            std::optional<Finish> layer_scratch;
            const Finish& lf = layer_finish(layer, point.texture, layer_scratch);
            out = out * (layer.texture->eval(point.texture) * lf.filter + Color(lf.transmit));
        }
        return out;
    }

    // The albedo of one texture.
    static Color surface_albedo(const Surface& s, const SurfacePoint& point) {
        std::optional<Finish> scratch;
        const Finish& pf = s.finish_at(point.texture, scratch);
        const Color c = s.pigment->eval(point.texture);
        Color out = c * (opacity(pf, c) * pf.diffuse);
        for (const Layer& layer : s.layers) {
            std::optional<Finish> layer_scratch;
            const Finish& lf = layer_finish(layer, point.texture, layer_scratch);
            const Color lc = layer.texture->eval(point.texture);
            out = lc * ((1.0f - lf.filter - lf.transmit) * lf.diffuse) +
                  (lc * lf.filter + Color(lf.transmit)) * out;
        }
        return out;
    }

    // The texture_map's entries at a point, by the colour map rule on the selector's value.
    MapPoint map_point(const TextureContext& at) const {
        const MapBlend b = color_map_blend(m_map_values, m_selector->select_value(at));
        if (b.first == b.second || b.t <= 0.0) return {&m_map[b.first], nullptr, 0.0f};
        if (b.t >= 1.0) return {&m_map[b.second], nullptr, 0.0f};
        return {&m_map[b.first], &m_map[b.second], static_cast<float>(b.t)};
    }

    // An entry's lobes into the hit's, their weight scaled by the entry's share; `replaces`
    // indices move with the lobes. The importance is the entry's own: POV-Ray's adaptive depth
    // control does not see the share (measured on tests/data/pov/texture_map.pov's glass
    // sphere at 160×120: scaled by the share, 0.46 % of pixels over 1e-3 where the share of a
    // ray crosses the cut-off; unscaled, none).
    static void add_weighted(Lobes& out, const Lobes& entry, float share) {
        const int offset = static_cast<int>(out.size());
        for (std::size_t i = 0; i < entry.size(); ++i) {
            Lobe l = entry[i];
            l.weight = l.weight * share;
            if (l.replaces >= 0) l.replaces = static_cast<std::int8_t>(l.replaces + offset);
            out.add(l);
        }
    }

    bool any_transmits() const {
        if (!m_selector) return m_surface.all_transmit();
        return std::any_of(m_map.begin(), m_map.end(),
                           [](const Surface& s) { return s.all_transmit(); });
    }

    Surface m_surface; // the texture, when there is no texture_map
    FadeInterior m_interior;
    TexturePtr m_selector; // the texture_map's pattern (nullptr: none)
    ColorMap m_map_values; // the texture_map's entries, whose values color_map_blend reads
    std::vector<Surface> m_map;
    bool m_transmits = any_transmits();
};

// The shared pigment and finish (glint/render/povray_surface_params.h), then what only the
// material has: the reflection exponent, the interior and the layers.
const std::vector<ParamSpec> k_params = [] {
    std::vector<ParamSpec> params = povray_surface_params(PovraySurfaceOf::material);
    const std::vector<ParamSpec> own = {
        {"double_illuminate",
         ParamType::boolean,
         false,
         0,
         0,
         "lights behind the surface light it too (POV-Ray's double_illuminate): diffuse with "
         "|N·L|, the light arriving through the surface",
         {},
         false,
         false},
        {"legacy_filter",
         ParamType::boolean,
         false,
         0,
         0,
         "POV-Ray 3.6's filter (a scene of #version 3.6 or earlier): the local terms' opacity is "
         "1 − t − f·max(r, g, b) of the pigment instead of 1 − f − t",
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
        {"ior",
         ParamType::number,
         1.0,
         1e-3,
         1e3,
         "interior index of refraction",
         {},
         false,
         false},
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
        {"texture_pattern",
         ParamType::color,
         Color(0.0f),
         0,
         0,
         "POV-Ray's texture_map: the pattern texture whose value picks the entries of "
         "`texture_map` (its own colour map is not used), or a checker, hexagon or brick, whose "
         "values are 0 and 1 on the cells of color1 and color2 (a hexagon: 0, 0.5 and 1); none "
         "when not given",
         {},
         false,
         true,
         true},
        {"texture_map",
         ParamType::color_map,
         ColorMap{},
         0.0,
         1e6,
         "POV-Ray's texture_map: whole textures [value, {type: povray_layer, ...}] (or [value, "
         "colour]) picked and blended by `texture_pattern`'s value as a colour map is; replaces "
         "the material's pigment, finish, normal and layers",
         {},
         false,
         true},
        {"layers",
         ParamType::color_map,
         ColorMap{},
         0.0,
         1e6,
         "texture layers on top of this one, bottom first (POV-Ray's layered texture): entries "
         "[0, {type: povray_layer, ...}] (the value is unused) or [0, colour]",
         {},
         false,
         true},
    };
    params.insert(params.end(), own.begin(), own.end());
    return params;
}();

// The pigment's filter and transmit and the finish, from the parameters of the material or of
// a `povray_layer` texture (the same names).
Finish finish_of(const ParamValues& p) {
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
    // A layer has none: the base's exponent applies to the reflections of all layers.
    if (p.values().count("reflection_exponent"))
        f.reflection_exponent = static_cast<float>(p.number("reflection_exponent"));
    f.conserve_energy = p.boolean("conserve_energy");
    // A layer has none: the importer reports layered textures under 3.6 filter rules.
    if (p.values().count("legacy_filter")) f.legacy_filter = p.boolean("legacy_filter");
    if (p.values().count("double_illuminate")) f.double_illuminate = p.boolean("double_illuminate");
    return f;
}

// The povray_layer texture (or colour) of a `layers` or `texture_map` entry; `what` names the
// parameter in errors.
const PovrayLayer* layer_of(const ColorMapEntry& e, const char* what) {
    if (e.desc->type != "povray_layer")
        throw Error(ErrorKind::scene, e.desc->loc,
                    std::string(what) + ": texture type \"" + e.desc->type +
                        "\" is not a POV-Ray texture (expected povray_layer or a colour)");
    // The layer's filter/transmit texture, if it has one (the povray_layer plugin's class).
    return e.desc->params.given("filter_transmit")
               ? dynamic_cast<const PovrayLayer*>(e.texture.get())
               : nullptr;
}

// A texture_map entry as a whole texture: its pigment, filter/transmit, finish and normal (a
// plain colour: that pigment with POV-Ray's default finish).
Surface entry_surface(const ColorMapEntry& e, const Finish& base) {
    Surface s;
    if (!e.desc) {
        s.pigment = std::make_shared<ConstantTexture>(e.color);
    } else {
        const PovrayLayer* varying = layer_of(e, "texture_map");
        s.finish = finish_of(e.desc->params);
        s.pigment = e.texture;
        // The entry's normal is still a description here (its povray_layer texture is built).
        if (std::holds_alternative<TextureDescPtr>(e.desc->params.value("normal")))
            s.normal = e.texture;
        s.varying = varying;
    }
    s.settle();
    // What belongs to the object, not to its texture, holds for every entry.
    s.finish.double_illuminate = base.double_illuminate;
    s.finish.reflection_exponent = base.reflection_exponent;
    s.finish.legacy_filter = base.legacy_filter;
    return s;
}

std::unique_ptr<Material> make(const ParamValues& p, const CreateContext&) {
    Surface surface;
    for (const ColorMapEntry& e : p.color_map("layers")) {
        // A plain colour is a layer of that pigment with POV-Ray's default finish.
        if (!e.desc) {
            surface.layers.push_back({Finish{}, std::make_shared<ConstantTexture>(e.color)});
            continue;
        }
        const PovrayLayer* varying = layer_of(e, "layers");
        surface.layers.push_back({finish_of(e.desc->params), e.texture, varying});
    }
    // double_illuminate belongs to the object: every layer of its texture has it.
    surface.finish = finish_of(p);
    for (Layer& l : surface.layers) l.finish.double_illuminate = surface.finish.double_illuminate;
    surface.pigment = p.texture("pigment");
    if (p.is_texture("normal")) surface.normal = p.texture("normal");
    if (p.given("filter_transmit")) surface.filter_transmit = p.texture("filter_transmit");
    surface.settle();
    const FadeInterior interior(p.number("ior"), p.number("fade_distance"), p.number("fade_power"),
                                p.color("fade_color"));

    // A texture_map replaces the texture: its entries are whole textures.
    const ColorMap& map = p.color_map("texture_map");
    const bool has_pattern = p.is_texture("texture_pattern");
    if (map.empty() && !has_pattern)
        return std::make_unique<PovrayMaterial>(std::move(surface), interior, nullptr, ColorMap{},
                                                std::vector<Surface>{});
    if (map.empty())
        throw Error(ErrorKind::scene,
                    "texture_pattern needs a texture_map (the textures it picks)");
    if (!has_pattern)
        throw Error(ErrorKind::scene,
                    "texture_map needs a texture_pattern (what picks its entries)");
    const TexturePtr selector = p.texture("texture_pattern");
    if (!selector->selects())
        throw Error(ErrorKind::scene, "texture_pattern: expected a pattern texture (gradient, "
                                      "wood, bozo, ...) or checker, hexagon or brick");
    for (const ParamSpec& spec : povray_surface_params(PovraySurfaceOf::material))
        if (p.given(spec.name))
            throw Error(ErrorKind::scene, "texture_map replaces the material's pigment, finish and "
                                          "normal; give \"" +
                                              spec.name + "\" in its entries");
    if (p.given("layers"))
        throw Error(ErrorKind::scene,
                    "texture_map and layers cannot both be given (layer the entries' textures)");
    std::vector<Surface> entries;
    for (const ColorMapEntry& e : map) entries.push_back(entry_surface(e, surface.finish));
    return std::make_unique<PovrayMaterial>(Surface{}, interior, selector, map, std::move(entries));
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
