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
    std::uint32_t material = k_invalid_id; // the object whose inside this is; invalid = outside
    double ior = 1.0;
    Color transmittance{1.0f};
};

// The media a ray is inside, innermost last. Fixed capacity: deeper nesting than this is
// treated as leaving the outermost one (documented in docs/plugins.md).
class MediumStack {
  public:
    MediumStack() { m_items[0] = Medium{}; }
    const Medium& current() const { return m_items[m_size - 1]; }
    // The medium a ray is in after leaving `material` (the one below it on the stack).
    const Medium& outside_of(std::uint32_t material) const {
        for (std::size_t i = m_size; i-- > 1;)
            if (m_items[i].material == material) return i + 1 == m_size ? m_items[i - 1] : current();
        return current(); // leaving something we never entered: numerically tangent hits
    }
    MediumStack entered(const Medium& m) const {
        MediumStack s = *this;
        if (s.m_size < s.m_items.size()) s.m_items[s.m_size++] = m;
        return s;
    }
    MediumStack left(std::uint32_t material) const {
        MediumStack s = *this;
        for (std::size_t i = s.m_size; i-- > 1;) {
            if (s.m_items[i].material != material) continue;
            for (std::size_t j = i; j + 1 < s.m_size; ++j) s.m_items[j] = s.m_items[j + 1];
            --s.m_size;
            break;
        }
        return s;
    }

  private:
    std::array<Medium, 16> m_items;
    std::size_t m_size = 1;
};

struct Terms {
    bool highlights, transmitted_highlights, diffuse, reflection, refraction, ambient, shadows;
};

class WhittedIntegrator final : public Integrator {
  public:
    WhittedIntegrator(int max_depth, double adc_bailout, const Color& ambient, const Terms& terms)
        : m_max_depth(max_depth), m_bailout(static_cast<float>(adc_bailout)), m_ambient(ambient), m_terms(terms) {}

    Color radiance(const Ray& ray, const ShadingScene& scene,
                   RayCounters& counters) const override {
        return trace(ray, scene, counters, 0, 1.0f, MediumStack());
    }

  private:
    struct Interface {
        bool entering;
        double relative_ior; // n_t / n_i
        double outside_ior;  // n_i
        MediumStack beyond;  // the stack on the far side
    };

    static Interface interface_at(const Hit& hit, const Ray& ray, const SurfaceResponse& r,
                                  const MediumStack& media) {
        const bool entering = hit.geometric_normal.dot(ray.direction) < 0.0f;
        const double n_i = media.current().ior;
        if (entering) {
            const Medium inside{hit.material, r.ior, r.transmittance};
            return {true, r.ior / n_i, n_i, media.entered(inside)};
        }
        const double n_t = media.outside_of(hit.material).ior;
        return {false, n_t / n_i, n_i, media.left(hit.material)};
    }

    // Light arriving at `origin_hit` from a light sample, after shadowing.
    Color shadow_transmittance(const Hit& from, const LightSample& ls, const ShadingScene& scene,
                               RayCounters& counters, MediumStack media) const {
        Ray shadow;
        shadow.origin = offset_ray_origin(from, ls.direction);
        shadow.direction = ls.direction;
        // Stop just short of the light, relative to its distance (pbrt ShadowEpsilon).
        shadow.tfar = ls.distance * (1.0f - 1e-4f);
        shadow.origin_primitive = from.primitive;
        if (!scene.has_transmission) return scene.queries->occluded(shadow, counters) ? Color(0.0f) : Color(1.0f);

        Color s(1.0f);
        for (int crossing = 0; crossing < 64; ++crossing) {
            ++counters.shadow;
            const Hit h = scene.queries->intersect(shadow, counters);
            const double travelled = h.valid() ? h.t : shadow.tfar;
            s = s * transmittance_over(media.current().transmittance, travelled);
            if (!h.valid()) return s;
            const SurfaceResponse r = (*scene.materials)[h.material]->at(
                scene.surface_point(h, h.geometric_normal, -shadow.direction));
            if (r.transmission.max_band() <= 0.0f) return Color(0.0f); // opaque blocker
            const Interface in = interface_at(h, shadow, r, media);
            const double cos_i = std::fabs(h.geometric_normal.dot(shadow.direction));
            const Color f = fresnel_reflectance(r.fresnel, cos_i, in.relative_ior, in.outside_ior);
            s = s * r.transmission * (Color(1.0f) + f * -1.0f);
            if (s.max_band() <= 0.0f) return Color(0.0f);
            media = in.beyond;
            shadow.origin = offset_ray_origin(h, shadow.direction);
            shadow.origin_primitive = h.primitive;
            shadow.tfar = std::max(0.0f, shadow.tfar - h.t);
        }
        return s; // pathological stacks of surfaces: keep what is left
    }

    Color trace(const Ray& ray, const ShadingScene& scene, RayCounters& counters, int depth,
                float weight, const MediumStack& media) const {
        const Hit hit = scene.queries->intersect(ray, counters);
        // The segment just travelled lies in the current medium (T_r^Δ, T_t^Δ of the model).
        const Color along = transmittance_over(media.current().transmittance,
                                               hit.valid() ? double(hit.t) : INFINITY);
        if (!hit.valid()) return scene.background * along;

        const Vec3d d = to_double(ray.direction).normalized();
        Vec3f n = hit.geometric_normal;
        if (n.dot(ray.direction) > 0.0f) n = -n; // shade the side the ray arrives on
        const Vec3d nd = to_double(n);
        const Vec3f v = to_float(-d);
        const SurfaceResponse r = (*scene.materials)[hit.material]->at(scene.surface_point(hit, n, v));
        const Interface in = interface_at(hit, ray, r, media);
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
            const MediumStack& shadow_media = front ? media : in.beyond;
            const Color light_in = m_terms.shadows
                                       ? ls.intensity * shadow_transmittance(hit, ls, scene, counters, shadow_media)
                                       : ls.intensity;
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
                const Color ft = fresnel_reflectance(r.fresnel, -cos_l, in.relative_ior, in.outside_ior);
                result += light_in * r.transmission * (Color(1.0f) + ft * -1.0f) *
                          std::pow(cos_t, r.transmission_exponent);
            }
        }

        if (depth < m_max_depth) {
            const Color mirror = r.specular * f;
            if (m_terms.reflection && mirror.max_band() * weight > m_bailout) {
                Ray reflected;
                reflected.direction = to_float(reflect(d, nd));
                reflected.origin = offset_ray_origin(hit, reflected.direction);
                reflected.origin_primitive = hit.primitive;
                ++counters.secondary;
                result += mirror * trace(reflected, scene, counters, depth + 1,
                                         weight * mirror.max_band(), media);
            }
            const Color through = r.transmission * (Color(1.0f) + f * -1.0f);
            if (m_terms.refraction && refracted && through.max_band() * weight > m_bailout) {
                Ray t;
                t.direction = to_float(*refracted);
                t.origin = offset_ray_origin(hit, t.direction);
                t.origin_primitive = hit.primitive;
                ++counters.secondary;
                result += through * trace(t, scene, counters, depth + 1,
                                          weight * through.max_band(), in.beyond);
            }
        }
        return result * along;
    }

    int m_max_depth;
    float m_bailout;
    Color m_ambient;
    Terms m_terms;
};

const std::vector<ParamSpec> k_params = {
    {"max_depth", ParamType::integer, 5LL, 0, 256,
     "bounces of mirror/refracted rays; 0 = local shading only", {}, false},
    {"adc_bailout", ParamType::number, 1.0 / 255.0, 0.0, 1.0,
     "a secondary ray whose accumulated weight is below this is not traced (0 = off)", {}, false},
    {"ambient", ParamType::color, Color(0.0f), 0.0, 1e18, "I_a: ambient light, linear RGB", {}, false},
    {"highlights", ParamType::boolean, true, 0, 0, "term k_sr·Σ I_j F (N·H)^n", {}, false},
    {"transmitted_highlights", ParamType::boolean, true, 0, 0, "term k_st·Σ I_j (1−F) (T·L)^n'",
     {}, false},
    {"diffuse", ParamType::boolean, true, 0, 0, "term k_dr F_dr Σ I_j (N·L)", {}, false},
    {"reflection", ParamType::boolean, true, 0, 0, "term k_sr F I_R T^Δ (mirror rays)", {}, false},
    {"refraction", ParamType::boolean, true, 0, 0, "term k_st (1−F) I_T T^Δ (refracted rays)", {},
     false},
    {"ambient_term", ParamType::boolean, true, 0, 0, "term k_dr F_dr I_a", {}, false},
    {"shadows", ParamType::boolean, true, 0, 0, "trace shadow rays (off: every light is visible)",
     {}, false},
};

std::unique_ptr<Integrator> make(const ParamValues& p, const CreateContext&) {
    const Terms terms{p.boolean("highlights"), p.boolean("transmitted_highlights"),
                      p.boolean("diffuse"),    p.boolean("reflection"),
                      p.boolean("refraction"), p.boolean("ambient_term"),
                      p.boolean("shadows")};
    return std::make_unique<WhittedIntegrator>(static_cast<int>(p.integer("max_depth")),
                                               p.number("adc_bailout"), p.color("ambient"), terms);
}

PluginDescriptor descriptor() {
    PluginDescriptor d;
    d.kind = PluginKind::integrator;
    d.type = "whitted";
    d.doc = "Whitted ray tracing of Hall's model: shadow rays, mirror and refracted rays with a "
            "depth cap and adaptive cut-off, medium stack, Beer–Lambert attenuation; every term "
            "switchable.";
    d.params = &k_params;
    d.make_integrator = make;
    return d;
}

} // namespace

GLINT_PLUGIN(descriptor())
