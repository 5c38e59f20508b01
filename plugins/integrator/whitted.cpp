// Integrator `whitted`: Whitted's recursive ray tracer (CACM 23(6), 1980) evaluating Hall's
// illumination model (see include/glint/render/material.h) with
//  - one shadow ray per light; through transmitting surfaces it continues in a straight line,
//    multiplied at each crossing by k_st·(1 − F) and inside each medium by T^Δ (no refraction,
//    no caustics);
//  - mirror and refracted rays up to `max_depth` bounces, pruned by Hall & Greenberg's adaptive
//    tree depth control: a ray whose accumulated weight falls below `adc_bailout` is not traced
//    (POV-Ray's adc_bailout);
//  - a medium stack, so nested and touching dielectrics use the right relative index and the
//    attenuation T^Δ uses the distance travelled inside; total internal reflection sends the
//    transmitted share nowhere (F = 1 gives it to the mirror ray).
// Every term can be switched off, to see (and test) each one on its own.
#include "glint/plugin/plugin_abi.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace {

using namespace glint;

struct Medium {
    std::uint64_t object = ~std::uint64_t(0); // whose inside this is (Hit::object); ~0 = outside
    std::uint32_t material = k_invalid_id;
    double ior = 1.0;
    Color transmittance{1.0f};
    // A POV-Ray interior: fade instead of Beer–Lambert, applied where POV-Ray applies it.
    bool povray = false;
    double fade_distance = 0.0, fade_power = 0.0;
    Color fade_color{0.0f};
};

// POV-Ray's interior fade over distance d (povray-3.7.md §4.4): exponential for
// fade_power >= 1000, else Cf + (1 − Cf)/(1 + (d/fd)^p); fade_distance within 1e-10 of 0 is off.
Color povray_fade(const Medium& m, double d) {
    if (!(std::fabs(m.fade_distance) > 1e-10)) return Color(1.0f);
    Color out;
    for (int b = 0; b < Color::k_bands; ++b) {
        const double cf = m.fade_color[b];
        out[b] = static_cast<float>(
            m.fade_power >= 1000.0
                ? std::exp(-(1.0 - cf) * d / m.fade_distance)
                : cf + (1.0 - cf) / (1.0 + std::pow(d / m.fade_distance, m.fade_power)));
    }
    return out;
}

// Attenuation over a segment of length d inside `m`. Physical media attenuate every path;
// POV-Ray interiors attenuate only shadow rays (and only with fade_power > 0) here, and light
// refracted out at the far surface in trace_povray (§4.4).
Color segment_transmittance(const Medium& m, double d, bool shadow_ray) {
    if (!m.povray) return transmittance_over(m.transmittance, d);
    if (shadow_ray && m.fade_power > 0.0) return povray_fade(m, d);
    return Color(1.0f);
}

// POV-Ray's metallic tint factor F_m(θ) (povray-3.7.md §3.1).
double povray_metallic_fresnel(double theta) {
    const double x = 2.0 * theta / k_pi - 1.12;
    return std::clamp(0.014567225 / (x * x) - 0.011612903, 0.0, 1.0);
}

// 1 + m·(1 − F_m(θ))·(C − 1): highlights and reflections tinted by the pigment.
Color povray_tint(float metallic, const Color& pigment, double cos_theta) {
    if (metallic == 0.0f) return Color(1.0f);
    const double f = povray_metallic_fresnel(std::acos(std::clamp(cos_theta, -1.0, 1.0)));
    Color out;
    for (int b = 0; b < Color::k_bands; ++b)
        out[b] = static_cast<float>(1.0 + metallic * (1.0 - f) * (pigment[b] - 1.0));
    return out;
}

// POV-Ray's Fresnel (povray-3.7.md §3.3): n = n_t/n_i, c = cosθi, g = √(n² + c² − 1),
// F = ½ (g−c)²/(g+c)² [1 + (c(g+c) − 1)²/(c(g−c) + 1)²], 1 when n² + c² − 1 ≤ 0.
double povray_fresnel(double c, double n) {
    const double g2 = n * n + c * c - 1.0;
    if (g2 <= 0.0) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

// The media a ray is inside, innermost last. Fixed capacity: deeper nesting than this is
// treated as leaving the outermost one (documented in docs/plugins.md).
class MediumStack {
  public:
    MediumStack() { m_items[0] = Medium{}; }
    const Medium& current() const { return m_items[m_size - 1]; }
    bool contains(std::uint64_t object) const { return find(object, k_invalid_id) != 0; }
    // The medium a ray is in after leaving `object` (the one below it if it is innermost). A
    // solid left without having been entered (a slab written as two planes, whose second
    // half-space contains the camera) leaves the innermost medium of the same material.
    const Medium& outside_of(std::uint64_t object, std::uint32_t material) const {
        const std::size_t i = find(object, material);
        if (i == 0) return current();
        return i + 1 == m_size ? m_items[i - 1] : current();
    }
    MediumStack entered(const Medium& m) const {
        MediumStack s = *this;
        if (s.m_size < s.m_items.size()) s.m_items[s.m_size++] = m;
        return s;
    }
    MediumStack left(std::uint64_t object, std::uint32_t material) const {
        MediumStack s = *this;
        const std::size_t i = find(object, material);
        if (i == 0) return s;
        for (std::size_t j = i; j + 1 < s.m_size; ++j) s.m_items[j] = s.m_items[j + 1];
        --s.m_size;
        return s;
    }

  private:
    // Index of the innermost entry of `object`, else of `material` (k_invalid_id: none); 0 if
    // neither is on the stack (index 0 is the outside).
    std::size_t find(std::uint64_t object, std::uint32_t material) const {
        for (std::size_t i = m_size; i-- > 1;)
            if (m_items[i].object == object) return i;
        for (std::size_t i = m_size; i-- > 1;)
            if (material != k_invalid_id && m_items[i].material == material) return i;
        return 0;
    }

    std::array<Medium, 16> m_items;
    std::size_t m_size = 1;
};

struct Terms {
    bool highlights, transmitted_highlights, diffuse, reflection, refraction, ambient, shadows;
    // Off: every surface blocks shadow rays outright, glass included (one occlusion test per
    // light instead of the walk through the glass; quality knob, docs/speed-accuracy.md).
    bool transmissive_shadows;
};

class WhittedIntegrator final : public Integrator {
  public:
    WhittedIntegrator(int max_depth, double adc_bailout, const Color& ambient, const Terms& terms)
        : m_max_depth(max_depth), m_bailout(static_cast<float>(adc_bailout)), m_ambient(ambient),
          m_terms(terms) {}

    Color radiance(const Ray& ray, const ShadingScene& scene,
                   RayCounters& counters) const override {
        return trace(ray, scene, counters, 0, 1.0f, camera_media(ray, scene));
    }

  private:
    // The media of the solids that contain the camera (usually none), outermost first.
    static MediumStack camera_media(const Ray& ray, const ShadingScene& scene) {
        MediumStack media;
        for (const ContainingSolid& s : scene.camera_media) {
            Hit at;
            at.position = ray.origin;
            at.precise_position = to_double(ray.origin);
            at.object = s.object;
            const SurfaceResponse r = (*scene.materials)[s.material]->at(
                scene.surface_point(at, Vec3f(0, 1, 0), -ray.direction));
            media = media.entered(Medium{s.object, s.material, r.ior, r.transmittance, r.is_povray,
                                         r.povray.fade_distance, r.povray.fade_power,
                                         r.povray.fade_color});
        }
        return media;
    }

    // What a crossing means for the ray. The medium stack on the far side is built only when a
    // ray actually crosses (beyond()): most hits are opaque and never need it.
    struct Interface {
        bool entering;
        double relative_ior; // n_t / n_i
        double outside_ior;  // n_i
        const Hit* hit;
        const SurfaceResponse* response;
        const MediumStack* media;

        MediumStack beyond() const {
            if (!entering) return media->left(hit->object, hit->material);
            const SurfaceResponse& r = *response;
            return media->entered(Medium{hit->object, hit->material, r.ior, r.transmittance,
                                         r.is_povray, r.povray.fade_distance, r.povray.fade_power,
                                         r.povray.fade_color});
        }
    };

    // Analytic solids say by their outward normal whether the ray enters them; for meshes,
    // crossing an object the ray is not inside enters it and crossing one it is inside leaves it
    // (parity per object, POV-Ray's interior list), whatever the triangles' winding.
    static Interface interface_at(const Hit& hit, const Ray& ray, const SurfaceResponse& r,
                                  const MediumStack& media) {
        const bool entering = hit.oriented ? hit.geometric_normal.dot(ray.direction) < 0.0f
                                           : !media.contains(hit.object);
        const double n_i = media.current().ior;
        if (entering) return {true, r.ior / n_i, n_i, &hit, &r, &media};
        const double n_t = media.outside_of(hit.object, hit.material).ior;
        return {false, n_t / n_i, n_i, &hit, &r, &media};
    }

    // Light arriving at `origin_hit` from a light sample, after shadowing.
    Color shadow_transmittance(const Hit& from, const LightSample& ls, const ShadingScene& scene,
                               RayCounters& counters, const MediumStack& start) const {
        Ray shadow;
        shadow.origin = offset_ray_origin(from, ls.direction);
        shadow.direction = ls.direction;
        // Stop just short of the light, relative to its distance (pbrt ShadowEpsilon).
        shadow.tfar = ls.distance * (1.0f - 1e-4f);
        shadow.origin_primitive = from.primitive;
        // One any-hit test against the opaque surfaces settles most shadow rays; only a ray
        // that none of them blocks walks the transmitting surfaces on its way to the light.
        if (!scene.has_transmission || !m_terms.transmissive_shadows)
            return scene.queries->occluded(shadow, counters) ? Color(0.0f) : Color(1.0f);
        const SceneQueries::Occlusion probe = scene.queries->occluded_by_opaque(shadow, counters);
        if (probe.blocked) return Color(0.0f);
        if (!probe.met_transmissive)
            return segment_transmittance(start.current(), shadow.tfar, true);
        shadow.surfaces = SurfaceFilter::transmissive;

        Color s(1.0f);
        const MediumStack* media = &start; // copied only once the ray crosses a surface
        MediumStack crossed;
        for (int crossing = 0; crossing < 64; ++crossing) {
            ++counters.shadow;
            const Hit h = scene.queries->intersect(shadow, counters);
            const double travelled = h.valid() ? h.t : shadow.tfar;
            s = s * segment_transmittance(media->current(), travelled, true);
            if (!h.valid()) return s;
            const SurfaceResponse r = (*scene.materials)[h.material]->at(scene.surface_point(
                h, shading_normal_facing(h, shadow.direction), -shadow.direction));
            const Interface in = interface_at(h, shadow, r, *media);
            if (r.is_povray) {
                // POV-Ray: f·C + t at every crossing, no Fresnel; opaque without filter/transmit.
                const PovrayFinish& pf = r.povray;
                if (pf.filter <= 0.0f && pf.transmit <= 0.0f) return Color(0.0f);
                s = s * (pf.pigment * pf.filter + Color(pf.transmit));
            } else {
                if (r.transmission.max_band() <= 0.0f) return Color(0.0f); // opaque blocker
                const double cos_i = std::fabs(h.shading_normal.dot(shadow.direction));
                const Color f =
                    fresnel_reflectance(r.fresnel, cos_i, in.relative_ior, in.outside_ior);
                s = s * r.transmission * (Color(1.0f) + f * -1.0f);
            }
            if (s.max_band() <= 0.0f) return Color(0.0f);
            crossed = in.beyond();
            media = &crossed;
            shadow.origin = offset_ray_origin(h, shadow.direction);
            shadow.origin_primitive = h.primitive;
            shadow.tfar = std::max(0.0f, shadow.tfar - h.t);
        }
        return s; // pathological stacks of surfaces: keep what is left
    }

    // `continued`: POV-Ray ior-1 continuations so far along this chain of rays (they do not use
    // up depth, so they are bounded separately to bound the recursion; see k_max_continued).
    Color trace(const Ray& ray, const ShadingScene& scene, RayCounters& counters, int depth,
                float weight, const MediumStack& media, int continued = 0) const {
        const Hit hit = scene.queries->intersect(ray, counters);
        // The segment just travelled lies in the current medium (T_r^Δ, T_t^Δ of the model).
        const Color along =
            segment_transmittance(media.current(), hit.valid() ? double(hit.t) : INFINITY, false);
        if (!hit.valid()) return scene.background * along;

        const Vec3d d =
            (ray.has_precise ? ray.precise_direction : to_double(ray.direction)).normalized();
        const Vec3f n = shading_normal_facing(hit, ray.direction); // the side the ray arrives on
        const Vec3d nd = to_double(n);
        const Vec3f v = to_float(-d);
        const SurfaceResponse r =
            (*scene.materials)[hit.material]->at(scene.surface_point(hit, n, v));
        const Interface in = interface_at(hit, ray, r, media);
        if (r.is_povray)
            return along * trace_povray(ray, hit, r, in, d, n, scene, counters, depth, weight,
                                        media, continued);
        const double cos_i = std::clamp(-d.dot(nd), 0.0, 1.0);
        const Color f = fresnel_reflectance(r.fresnel, cos_i, in.relative_ior, in.outside_ior);
        const bool transmits = scene.has_transmission && r.transmission.max_band() > 0.0f;
        const std::optional<Vec3d> refracted =
            transmits ? refract(d, nd, in.relative_ior) : std::nullopt;

        Color result;
        if (m_terms.ambient) result += r.ambient * m_ambient;
        for (const auto& light : *scene.lights) {
            const LightSample ls = light->sample(hit.position);
            if (ls.intensity.max_band() <= 0.0f) continue;
            const float cos_l = n.dot(ls.direction);
            const bool front = cos_l > 0.0f;
            const bool wants_front = front && (m_terms.diffuse || m_terms.highlights);
            const bool wants_back = !front && refracted && m_terms.transmitted_highlights;
            if (!wants_front && !wants_back) continue;
            // The shadow ray leaves on the light's side: inside the object when the light is
            // behind a transmitting surface.
            Color light_in = ls.intensity;
            if (m_terms.shadows)
                light_in = light_in *
                           (front ? shadow_transmittance(hit, ls, scene, counters, media)
                                  : shadow_transmittance(hit, ls, scene, counters, in.beyond()));
            if (light_in.max_band() <= 0.0f) continue;
            if (front) {
                if (m_terms.diffuse) result += light_in * r.diffuse * cos_l;
                if (m_terms.highlights && r.specular.max_band() > 0.0f) {
                    const Vec3f h = (ls.direction + v).normalized();
                    const float cos_h = std::max(0.0f, n.dot(h));
                    const Color fh = fresnel_reflectance(r.fresnel, ls.direction.dot(h),
                                                         in.relative_ior, in.outside_ior);
                    result += light_in * r.specular * fh * std::pow(cos_h, r.specular_exponent);
                }
            } else {
                const float cos_t = std::max(0.0f, to_float(*refracted).dot(ls.direction));
                const Color ft =
                    fresnel_reflectance(r.fresnel, -cos_l, in.relative_ior, in.outside_ior);
                result += light_in * r.transmission * (Color(1.0f) + ft * -1.0f) *
                          std::pow(cos_t, r.transmission_exponent);
            }
        }

        if (depth < m_max_depth) {
            const Color mirror = r.specular * f;
            if (m_terms.reflection && mirror.max_band() * weight > m_bailout) {
                const Ray reflected = leaving_ray(hit, reflect(d, nd));
                ++counters.secondary;
                result += mirror * trace(reflected, scene, counters, depth + 1,
                                         weight * mirror.max_band(), media, continued);
            }
            const Color through = r.transmission * (Color(1.0f) + f * -1.0f);
            if (m_terms.refraction && refracted && through.max_band() * weight > m_bailout) {
                const Ray t = leaving_ray(hit, *refracted);
                ++counters.secondary;
                result += through * trace(t, scene, counters, depth + 1,
                                          weight * through.max_band(), in.beyond(), continued);
            }
        }
        return result * along;
    }

    // POV-Ray 3.7's bounce (povray-3.7.md §3.1 and §3.5) for a hit on a `povray` material:
    // local terms with opacity α = 1 − f − t, Phong on the mirrored view ray and Blinn specular
    // (neither scaled by N·L or α), reflectivity constant/falloff/Fresnel with metallic tint and
    // exponent, transmission F_t = f·C + t at every crossing (× (1 − ρ) with conserve_energy),
    // fade only on light refracted out, TIR as a 100 % mirror ray replacing reflection, ior-1
    // continuation that does not use up depth, and the adc rule on the luminance of F_t.
    Color trace_povray(const Ray& ray, const Hit& hit, const SurfaceResponse& r,
                       const Interface& in, const Vec3d& d, const Vec3f& n,
                       const ShadingScene& scene, RayCounters& counters, int depth, float weight,
                       const MediumStack& media, int continued) const {
        const PovrayFinish& pf = r.povray;
        const Color& c = pf.pigment;
        const float alpha = 1.0f - pf.filter - pf.transmit;
        const Vec3d nd = to_double(n);
        const double cos_i = std::clamp(-d.dot(nd), 0.0, 1.0);

        Color result;
        if (m_terms.ambient) result += c * pf.ambient * m_ambient * alpha;
        result += c * pf.emission * alpha;
        const Vec3f rv = to_float(reflect(d, nd)); // mirrored view ray
        for (const auto& light : *scene.lights) {
            const LightSample ls = light->sample(hit.position);
            const float cos_l = n.dot(ls.direction);
            if (cos_l < 1e-10f || ls.intensity.max_band() <= 0.0f) continue; // back-facing light
            const Color light_in =
                m_terms.shadows
                    ? ls.intensity * shadow_transmittance(hit, ls, scene, counters, media)
                    : ls.intensity;
            if (light_in.max_band() <= 0.0f) continue;
            if (m_terms.diffuse && pf.diffuse > 0.0f)
                result += light_in * c * (alpha * pf.diffuse * std::pow(cos_l, pf.brilliance));
            if (!m_terms.highlights) continue;
            const Color tint = povray_tint(pf.metallic, c, cos_l);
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

        // Reflectivity ρ (§3.3).
        Color rho;
        float rho_weight = 0.0f;
        if (pf.reflection_fresnel) {
            const float f = static_cast<float>(povray_fresnel(cos_i, in.relative_ior));
            rho = pf.reflection_max * f + pf.reflection_min * (1.0f - f);
        } else {
            const float k =
                static_cast<float>(std::pow(1.0 - cos_i, double(pf.reflection_falloff)));
            rho = pf.reflection_max * k + pf.reflection_min * (1.0f - k);
        }
        rho = rho * povray_tint(pf.reflection_metallic, c, cos_i);
        rho_weight = pf.reflection_fresnel
                         ? rho.max_band()
                         : std::max(pf.reflection_max.max_band(), pf.reflection_min.max_band());

        // Transmission (§3.4, §3.5, §4).
        Color ft = c * pf.filter + Color(pf.transmit);
        if (pf.conserve_energy)
            for (int b = 0; b < Color::k_bands; ++b) ft[b] *= std::min(1.0f, 1.0f - rho[b]);
        const float tau = std::fabs(0.297f * ft[0] + 0.589f * ft[1] + 0.114f * ft[2]);
        bool total_internal = false;
        if (m_terms.refraction && scene.has_transmission && tau > m_bailout) {
            // Fade applies to what is refracted out of the object the ray was inside.
            const Color fade = in.entering ? Color(1.0f) : povray_fade(media.current(), hit.t);
            const float child_weight = weight * std::max({ft[0], ft[1], ft[2]});
            const double eta = 1.0 / in.relative_ior; // Heckbert's η = n_i / n_t
            if (std::fabs(eta - 1.0) < 1e-10) {
                // ior 1: the ray continues straight on and does not use up depth (POV-Ray). The
                // recursion is still bounded: beyond k_max_continued crossings along one chain
                // the continuation is black, as POV-Ray's trace limits are (before, a ray
                // through ~5000 such surfaces overflowed a render thread's stack).
                if (continued < k_max_continued) {
                    const Ray t = leaving_ray(hit, ray.has_precise ? ray.precise_direction
                                                                   : to_double(ray.direction));
                    ++counters.secondary;
                    result +=
                        fade * ft *
                        trace(t, scene, counters, depth, child_weight, in.beyond(), continued + 1);
                }
            } else if (depth < m_max_depth && child_weight >= m_bailout) {
                const std::optional<Vec3d> refracted = refract(d, nd, in.relative_ior);
                total_internal = !refracted;
                const Ray t = leaving_ray(hit, refracted ? *refracted : reflect(d, nd));
                ++counters.secondary;
                const Color traced = trace(t, scene, counters, depth + 1, child_weight,
                                           refracted ? in.beyond() : media, continued);
                // TIR: the mirror ray at 100 %, not filtered by F_t.
                result += total_internal ? fade * traced : fade * ft * traced;
            }
        }
        if (m_terms.reflection && !total_internal && rho.max_band() > 0.0f && depth < m_max_depth &&
            weight * rho_weight >= m_bailout) {
            const Ray reflected = leaving_ray(hit, reflect(d, nd));
            ++counters.secondary;
            Color lr =
                trace(reflected, scene, counters, depth + 1, weight * rho_weight, media, continued);
            if (pf.reflection_exponent != 1.0f) {
                const float e = 1.0f / pf.reflection_exponent;
                for (int b = 0; b < Color::k_bands; ++b) lr[b] = std::pow(std::max(0.0f, lr[b]), e);
            }
            result += rho * lr;
        }
        return result;
    }

    // POV-Ray ior-1 continuations allowed along one chain of rays: with max_depth ≤ 256 this
    // keeps the recursion within 768 levels (2000 measured safe on a TBB worker's stack, 5000
    // not).
    static constexpr int k_max_continued = 512;

    int m_max_depth;
    float m_bailout;
    Color m_ambient;
    Terms m_terms;
};

const std::vector<ParamSpec> k_params = {
    {"max_depth",
     ParamType::integer,
     5LL,
     0,
     256,
     "bounces of mirror/refracted rays; 0 = local shading only",
     {},
     false},
    {"adc_bailout",
     ParamType::number,
     1.0 / 255.0,
     0.0,
     1.0,
     "a secondary ray whose accumulated weight is below this is not traced (0 = off)",
     {},
     false},
    {"ambient",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e18,
     "I_a: ambient light, linear RGB",
     {},
     false},
    {"highlights", ParamType::boolean, true, 0, 0, "term k_sr·Σ I_j F (N·H)^n", {}, false},
    {"transmitted_highlights",
     ParamType::boolean,
     true,
     0,
     0,
     "term k_st·Σ I_j (1−F) (T·L)^n'",
     {},
     false},
    {"diffuse", ParamType::boolean, true, 0, 0, "term k_dr F_dr Σ I_j (N·L)", {}, false},
    {"reflection", ParamType::boolean, true, 0, 0, "term k_sr F I_R T^Δ (mirror rays)", {}, false},
    {"refraction",
     ParamType::boolean,
     true,
     0,
     0,
     "term k_st (1−F) I_T T^Δ (refracted rays)",
     {},
     false},
    {"ambient_term", ParamType::boolean, true, 0, 0, "term k_dr F_dr I_a", {}, false},
    {"shadows",
     ParamType::boolean,
     true,
     0,
     0,
     "trace shadow rays (off: every light is visible)",
     {},
     false},
    {"transmissive_shadows",
     ParamType::boolean,
     true,
     0,
     0,
     "shadow rays pass through transmitting surfaces, attenuated (off: glass casts a full "
     "shadow, cheaper)",
     {},
     false},
};

std::unique_ptr<Integrator> make(const ParamValues& p, const CreateContext&) {
    const Terms terms{p.boolean("highlights"), p.boolean("transmitted_highlights"),
                      p.boolean("diffuse"),    p.boolean("reflection"),
                      p.boolean("refraction"), p.boolean("ambient_term"),
                      p.boolean("shadows"),    p.boolean("transmissive_shadows")};
    return std::make_unique<WhittedIntegrator>(static_cast<int>(p.integer("max_depth")),
                                               p.number("adc_bailout"), p.color("ambient"), terms);
}

PluginDescriptor descriptor() {
    return integrator_plugin(
        "whitted",
        "Whitted ray tracing of Hall's model: shadow rays, mirror and refracted rays with a "
        "depth cap and adaptive cut-off, medium stack, Beer–Lambert attenuation; every term "
        "switchable.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
