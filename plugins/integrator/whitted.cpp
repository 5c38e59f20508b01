// Integrator `whitted`: Whitted's recursive ray tracer (CACM 23(6), 1980) over the material
// contract (include/glint/render/material.h): at each hit the material returns its local
// response, computed with the light queries this integrator answers, and the rays it scatters;
// this integrator traces those rays and owns
//  - one shadow ray per light and side, on request; through transmitting surfaces it continues
//    in a straight line, multiplied at each crossing by the surface's shadow filter and inside
//    each medium by the medium's attenuation (no refraction, no caustics);
//  - the recursion: scattered rays up to `max_depth` bounces (continuations that do not use up
//    depth are bounded separately), pruned by Hall & Greenberg's adaptive tree depth control
//    (IEEE CG&A 3(8), 1983): a ray whose accumulated weight falls below `adc_bailout` is not
//    traced;
//  - a medium stack, so nested and touching media give the right relative index and every
//    segment is attenuated by the medium it lies in.
// Every term can be switched off, to see (and test) each one on its own.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/ray_differential.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace {

using namespace glint;

// One entry of the medium stack: the inside of `object`, described by its material's interior.
// No default member initialisers: MediumStack leaves its unused entries uninitialised, so a copy
// costs only the live ones.
struct MediumEntry {
    std::uint64_t object;   // whose inside this is (Hit::object); ~0 = outside
    std::uint32_t material; // k_invalid_id for the outside
    const Medium* interior; // nullptr: index 1, clear (the outside)

    double ior() const { return interior ? interior->ior() : 1.0; }
    Color attenuation(double distance, bool shadow_ray) const {
        return interior ? interior->attenuation(distance, shadow_ray) : Color(1.0f);
    }
};

// The media a ray is inside, innermost last. Fixed capacity: deeper nesting than this is
// treated as leaving the outermost one (documented in docs/plugins.md).
class MediumStack {
  public:
    MediumStack() { m_items[0] = MediumEntry{~std::uint64_t(0), k_invalid_id, nullptr}; }
    // Copies only the live entries: stacks are copied at every crossing and rarely hold more
    // than two of their sixteen (issue 15: the full copies were measurable in the render).
    MediumStack(const MediumStack& o) : m_size(o.m_size) {
        std::copy_n(o.m_items.begin(), m_size, m_items.begin());
    }
    MediumStack& operator=(const MediumStack& o) {
        m_size = o.m_size;
        std::copy_n(o.m_items.begin(), m_size, m_items.begin());
        return *this;
    }
    const MediumEntry& current() const { return m_items[m_size - 1]; }
    bool contains(std::uint64_t object) const { return find(object, k_invalid_id) != 0; }
    // The medium a ray is in after leaving `object` (the one below it if it is innermost). A
    // solid left without having been entered (a slab written as two planes, whose second
    // half-space contains the camera) leaves the innermost medium of the same material.
    const MediumEntry& outside_of(std::uint64_t object, std::uint32_t material) const {
        const std::size_t i = find(object, material);
        if (i == 0) return current();
        return i + 1 == m_size ? m_items[i - 1] : current();
    }
    MediumStack entered(const MediumEntry& m) const {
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

    std::array<MediumEntry, 16> m_items;
    std::size_t m_size = 1;
};

struct Terms {
    LocalTerms local;
    bool reflection, refraction, shadows;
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
        return trace(ray, scene, counters, 0, 1.0f, camera_media(scene));
    }

    // Without `terms` this is radiance() exactly (the same intersect, then the same shading
    // code): a render that asks for no Hall-term AOV pays nothing for them.
    Color camera_radiance(const Ray& ray, const ShadingScene& scene, RayCounters& counters,
                          bool& hit, HallTerms* terms) const override {
        const Hit h = scene.queries->intersect(ray, counters);
        hit = h.valid();
        if (!terms) return shade<false>(ray, h, scene, counters, 0, 1.0f, camera_media(scene));
        return shade<true>(ray, h, scene, counters, 0, 1.0f, camera_media(scene), 0, terms);
    }

  private:
    // The media of the solids that contain the camera (usually none), outermost first.
    static MediumStack camera_media(const ShadingScene& scene) {
        MediumStack media;
        for (const ContainingSolid& s : scene.camera_media)
            media = media.entered(
                MediumEntry{s.object, s.material, (*scene.materials)[s.material]->interior()});
        return media;
    }

    // What a crossing means for the ray. The medium stack on the far side is built only when a
    // ray actually crosses (beyond()): most hits are opaque and never need it.
    struct Interface {
        Crossing crossing;
        const Hit* hit;
        const Medium* interior; // of the hit object's material
        const MediumStack* media;

        MediumStack beyond() const {
            if (!crossing.entering) return media->left(hit->object, hit->material);
            return media->entered(MediumEntry{hit->object, hit->material, interior});
        }
    };

    // Analytic solids say by their outward normal whether the ray enters them; for meshes,
    // crossing an object the ray is not inside enters it and crossing one it is inside leaves it
    // (parity per object, as an interior list does), whatever the triangles' winding.
    static Interface interface_at(const Hit& hit, const Ray& ray, const Medium* interior,
                                  const MediumStack& media) {
        const bool entering = hit.oriented ? hit.geometric_normal.dot(ray.direction) < 0.0f
                                           : !media.contains(hit.object);
        const double n_i = media.current().ior();
        if (entering) {
            const double n_t = interior ? interior->ior() : 1.0;
            return {Crossing{true, n_t / n_i, n_i}, &hit, interior, &media};
        }
        const double n_t = media.outside_of(hit.object, hit.material).ior();
        return {Crossing{false, n_t / n_i, n_i}, &hit, interior, &media};
    }

    // Light arriving at `from` from a light sample, after shadowing: the fraction that passes.
    Color shadow_transmittance(const Hit& from, const LightSample& ls, const ShadingScene& scene,
                               RayCounters& counters, const MediumStack& start) const {
        Ray shadow;
        shadow.origin = offset_ray_origin(from, ls.direction);
        shadow.direction = ls.direction;
        // Stop just short of the light, relative to its distance (pbrt ShadowEpsilon).
        shadow.tfar = ls.distance * (1.0f - 1e-4f);
        shadow.origin_primitive = from.primitive;
        shadow.ray_class = RayClass::shadow; // no_shadow objects let it pass
        // One any-hit test against the opaque surfaces settles most shadow rays; only a ray
        // that none of them blocks walks the transmitting surfaces on its way to the light.
        if (!scene.has_transmission || !m_terms.transmissive_shadows)
            return scene.queries->occluded(shadow, counters) ? Color(0.0f) : Color(1.0f);
        const SceneQueries::Occlusion probe = scene.queries->occluded_by_opaque(shadow, counters);
        if (probe.blocked) return Color(0.0f);
        if (!probe.met_transmissive) return start.current().attenuation(shadow.tfar, true);
        shadow.surfaces = SurfaceFilter::transmissive;

        Color s(1.0f);
        const MediumStack* media = &start; // copied only once the ray crosses a surface
        MediumStack crossed;
        for (int crossing = 0; crossing < 64; ++crossing) {
            ++counters.shadow;
            const Hit h = scene.queries->intersect(shadow, counters);
            const double travelled = h.valid() ? h.t : shadow.tfar;
            s = s * media->current().attenuation(travelled, true);
            if (!h.valid()) return s;
            const Material& material = *(*scene.materials)[h.material];
            const Interface in = interface_at(h, shadow, material.interior(), *media);
            const Color filter = material.shadow_filter(
                scene.surface_point(h, shading_normal_facing(h, shadow.direction),
                                    -shadow.direction),
                in.crossing);
            if (filter.max_band() <= 0.0f) return Color(0.0f); // an opaque blocker
            s = s * filter;
            if (s.max_band() <= 0.0f) return Color(0.0f);
            crossed = in.beyond();
            media = &crossed;
            shadow.origin = offset_ray_origin(h, shadow.direction);
            shadow.origin_primitive = h.primitive;
            shadow.tfar = std::max(0.0f, shadow.tfar - h.t);
        }
        return s; // pathological stacks of surfaces: keep what is left
    }

    // The light-query service for one hit: samples and shadow rays on demand, cached for the
    // first k_cached lights (a material asking twice, e.g. per texture layer, traces once).
    class HitLights final : public LightQuery {
      public:
        HitLights(const WhittedIntegrator& integrator, const ShadingScene& scene, const Hit& hit,
                  const Interface& in, const MediumStack& media, RayCounters& counters)
            : m_integrator(integrator), m_scene(scene), m_hit(hit), m_in(in), m_media(media),
              m_counters(counters) {}

        std::size_t count() const override { return m_scene.lights->size(); }
        const LightSample& sample(std::size_t j) override {
            if (j >= k_cached) {
                m_uncached = sample_light(j);
                return m_uncached;
            }
            if (!(m_sampled & (1u << j))) {
                m_samples[j] = sample_light(j);
                m_sampled |= 1u << j;
            }
            return m_samples[j];
        }
        Color arriving(std::size_t j, Side side) override {
            const LightSample& ls = sample(j);
            // A shadowless (fill) light is never shadowed (Light::shadowless).
            if (!m_integrator.m_terms.shadows || ls.shadowless) return ls.intensity;
            const bool back = side == Side::back;
            const bool cached = j < k_cached;
            const std::uint32_t bit = cached ? 1u << (j + (back ? k_cached : 0)) : 0u;
            if (cached && (m_shadowed & bit)) return m_arriving[back][j];
            // The shadow ray leaves on the light's side: inside the object when the light is
            // behind a transmitting surface the ray enters.
            const Color light_in =
                ls.intensity *
                (back ? m_integrator.shadow_transmittance(m_hit, ls, m_scene, m_counters,
                                                          m_in.beyond())
                      : m_integrator.shadow_transmittance(m_hit, ls, m_scene, m_counters, m_media));
            if (cached) {
                m_arriving[back][j] = light_in;
                m_shadowed |= bit;
            }
            return light_in;
        }
        const Color& ambient() const override { return m_integrator.m_ambient; }
        const LocalTerms& terms() const override { return *m_local; }
        // The terms the material is asked for from here on (the Hall-term AOVs ask for one at
        // a time; the answers stay cached, so no shadow ray is traced twice).
        void set_terms(const LocalTerms* terms) { m_local = terms; }

      private:
        LightSample sample_light(std::size_t j) const {
            const Light& light = *(*m_scene.lights)[j];
            LightSample s = light.sample(m_hit.position);
            s.shadowless = light.shadowless();
            return s;
        }

        static constexpr std::size_t k_cached = 8;
        const WhittedIntegrator& m_integrator;
        const ShadingScene& m_scene;
        const Hit& m_hit;
        const Interface& m_in;
        const MediumStack& m_media;
        RayCounters& m_counters;
        const LocalTerms* m_local = &m_integrator.m_terms.local;
        std::uint32_t m_sampled = 0, m_shadowed = 0; // which cache entries are filled
        // Left uninitialised (a union member is constructed only when written): an entry is
        // read only after its bit above is set, and zeroing the 8 samples and 16 colours at
        // every hit cost as much as a shadow query's set-up (issue 15).
        union {
            std::array<LightSample, k_cached> m_samples;
        };
        union {
            LightSample m_uncached;
        };
        union {
            std::array<std::array<Color, k_cached>, 2> m_arriving;
        };
    };

    // `continued`: continuations (lobes that do not use up depth) so far along this chain of
    // rays; bounded separately to bound the recursion (see k_max_continued).
    Color trace(const Ray& ray, const ShadingScene& scene, RayCounters& counters, int depth,
                float weight, const MediumStack& media, int continued = 0) const {
        return shade<false>(ray, scene.queries->intersect(ray, counters), scene, counters, depth,
                            weight, media, continued);
    }

    // The radiance along `ray`, which found `hit`. With Split, `split` also receives it by Hall
    // term (docs/aovs.md): the local response asked one term at a time (it is linear in them:
    // the material contract), each lobe's radiance by the lobe's kind, and the fog's own light;
    // every part is attenuated and fogged as the whole is.
    template <bool Split>
    Color shade(const Ray& ray, const Hit& hit, const ShadingScene& scene, RayCounters& counters,
                int depth, float weight, const MediumStack& media, int continued = 0,
                HallTerms* split = nullptr) const {
        // The segment just travelled lies in the current medium.
        const Color along =
            media.current().attenuation(hit.valid() ? double(hit.t) : INFINITY, false);
        const auto direction = [&ray] {
            return (ray.has_precise ? ray.precise_direction : to_double(ray.direction))
                .normalized();
        };
        if (!hit.valid()) {
            const Color seen =
                fogged((scene.sky ? scene.miss(direction()) : scene.background) * along, ray, hit,
                       scene, media);
            if constexpr (Split) {
                split->fill(Color(0.0f));
                (*split)[static_cast<std::size_t>(HallTerm::background)] = seen;
            }
            return seen;
        }

        const Vec3d d = direction();
        const Vec3f n = shading_normal_facing(hit, ray.direction); // the side the ray arrives on
        const Material& material = *(*scene.materials)[hit.material];
        const Interface in = interface_at(hit, ray, material.interior(), media);
        ShadingHit shading{scene.surface_point(hit, n, to_float(-d)),
                           d,
                           in.crossing,
                           media.current().interior,
                           double(hit.t),
                           m_bailout};
        // The pixel footprint here, for filtering textures (only when the scene has one that
        // does: the camera gave this ray differentials then).
        SurfaceDifferential at;
        if (ray.differential) {
            at = transfer(*ray.differential, d, double(hit.t), to_double(hit.geometric_normal));
            TextureContext& tc = shading.point.texture;
            tc.dpdx = at.dpdx;
            tc.dpdy = at.dpdy;
            const UvDifferential uv = uv_differential(at, to_double(hit.dpdu), to_double(hit.dpdv));
            tc.dudx = uv.dudx;
            tc.dvdx = uv.dvdx;
            tc.dudy = uv.dudy;
            tc.dvdy = uv.dvdy;
        }
        HitLights lights(*this, scene, hit, in, media, counters);
        Lobes lobes;
        Color result = material.shade(shading, lights, lobes);
        [[maybe_unused]] HallTerms parts;
        if constexpr (Split) {
            parts.fill(Color(0.0f));
            const LocalTerms& on = m_terms.local;
            const std::array<LocalTerms, 4> one = {
                LocalTerms{on.ambient, false, false, false},
                LocalTerms{false, on.diffuse, false, false},
                LocalTerms{false, false, on.highlights, false},
                LocalTerms{false, false, false, on.transmitted_highlights}};
            // With every term off, what is left is the surface's own light (emission), which a
            // material adds whatever the switches; each term on its own is the response with it
            // alone on, less that.
            const LocalTerms none{false, false, false, false};
            Lobes ignored;
            lights.set_terms(&none);
            const Color own = material.shade(shading, lights, ignored);
            parts[static_cast<std::size_t>(HallTerm::emission)] = own;
            // HallTerm's first four are the local terms, in LocalTerms' order.
            for (std::size_t k = 0; k < one.size(); ++k) {
                lights.set_terms(&one[k]);
                Lobes more;
                parts[k] = material.shade(shading, lights, more) + own * -1.0f;
            }
            lights.set_terms(&on);
        }

        std::uint32_t dropped = 0; // lobes replaced by one traced before them
        for (std::size_t i = 0; i < lobes.size(); ++i) {
            const Lobe& lobe = lobes[i];
            if (dropped & (1u << i)) continue;
            if (!(lobe.kind == Lobe::Kind::reflection ? m_terms.reflection : m_terms.refraction))
                continue;
            if (lobe.uses_depth ? depth >= m_max_depth : continued >= k_max_continued) continue;
            const float child_weight = weight * lobe.importance;
            if (!(child_weight >= m_bailout && child_weight > 0.0f)) continue;
            Ray next = leaving_ray(hit, lobe.direction);
            // Mirror and refracted rays carry the differentials on (Igehy §3.3), with the
            // surface taken as flat (dN = 0, docs/speed-accuracy.md "Filtered textures").
            RayDifferential child;
            if (ray.differential) {
                child = scattered(at, *ray.differential, d, lobe.direction, to_double(n),
                                  1.0 / in.crossing.relative_ior);
                next.differential = &child;
            }
            // A reflected ray is a reflection ray from here on; one passing through the surface
            // keeps the class of the ray it continues (core/visibility.h).
            next.ray_class =
                lobe.kind == Lobe::Kind::reflection ? RayClass::reflection : ray.ray_class;
            ++counters.secondary;
            std::optional<MediumStack> crossed; // the stack is copied only for a crossing
            if (lobe.crosses) crossed = in.beyond();
            Color traced =
                trace(next, scene, counters, lobe.uses_depth ? depth + 1 : depth, child_weight,
                      crossed ? *crossed : media, lobe.uses_depth ? continued : continued + 1);
            if (lobe.radiance_power != 1.0f)
                for (int b = 0; b < Color::k_bands; ++b)
                    traced[b] = std::pow(std::max(0.0f, traced[b]), lobe.radiance_power);
            result += lobe.weight * traced;
            if constexpr (Split)
                parts[static_cast<std::size_t>(lobe.kind == Lobe::Kind::reflection
                                                   ? HallTerm::mirror
                                                   : HallTerm::refraction)] += lobe.weight * traced;
            if (lobe.replaces >= 0 && lobe.replaces < 32) dropped |= 1u << lobe.replaces;
        }
        if constexpr (Split) {
            // Fog is affine in the light it covers (Fog::apply): fogged(c) − fogged(0) is what
            // reaches the camera of c, and fogged(0) is the fog's own light.
            const Color fog_light = fogged(Color(0.0f), ray, hit, scene, media);
            for (std::size_t k = 0; k + 1 < k_hall_term_count; ++k)
                (*split)[k] = fogged(parts[k] * along, ray, hit, scene, media) + fog_light * -1.0f;
            (*split)[static_cast<std::size_t>(HallTerm::background)] = fog_light;
        }
        return fogged(result * along, ray, hit, scene, media);
    }

    // The fog of the scene over the segment just travelled, if it lies outside every object
    // (POV-Ray's fog does not reach inside solid objects: reference manual §3.4.3.3).
    static Color fogged(const Color& c, const Ray& ray, const Hit& hit, const ShadingScene& scene,
                        const MediumStack& media) {
        if (!scene.fog || media.current().interior) return c;
        const Vec3d d = to_double(ray.direction);
        const double length = d.length();
        const double travelled = hit.valid() ? double(hit.t) * length : INFINITY;
        return scene.fog->apply(
            c, scene.fog->kept(to_double(ray.origin) + scene.render_origin, d / length, travelled));
    }

    // Continuations allowed along one chain of rays: with max_depth ≤ 256 this keeps the
    // recursion within 768 levels (2000 measured safe on a TBB worker's stack, 5000 not).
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
    {"highlights",
     ParamType::boolean,
     true,
     0,
     0,
     "local term: highlights of the lights (hall: k_sr·Σ I_j F (N·H)^n)",
     {},
     false},
    {"transmitted_highlights",
     ParamType::boolean,
     true,
     0,
     0,
     "local term: highlights of lights seen through the surface (hall: k_st·Σ I_j (1−F) (T·L)^n')",
     {},
     false},
    {"diffuse",
     ParamType::boolean,
     true,
     0,
     0,
     "local term: diffuse light from the lights (hall: k_dr F_dr Σ I_j (N·L))",
     {},
     false},
    {"reflection",
     ParamType::boolean,
     true,
     0,
     0,
     "trace reflection lobes (hall: k_sr F I_R T^Δ, mirror rays)",
     {},
     false},
    {"refraction",
     ParamType::boolean,
     true,
     0,
     0,
     "trace transmission lobes (hall: k_st (1−F) I_T T^Δ, refracted rays)",
     {},
     false},
    {"ambient_term",
     ParamType::boolean,
     true,
     0,
     0,
     "local term: ambient light (hall: k_dr F_dr I_a)",
     {},
     false},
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
    const LocalTerms local{p.boolean("ambient_term"), p.boolean("diffuse"), p.boolean("highlights"),
                           p.boolean("transmitted_highlights")};
    const Terms terms{local, p.boolean("reflection"), p.boolean("refraction"), p.boolean("shadows"),
                      p.boolean("transmissive_shadows")};
    return std::make_unique<WhittedIntegrator>(static_cast<int>(p.integer("max_depth")),
                                               p.number("adc_bailout"), p.color("ambient"), terms);
}

PluginDescriptor descriptor() {
    return integrator_plugin(
        "whitted",
        "Whitted ray tracing over the material contract: shadow rays on request, the "
        "materials' scattered rays with a depth cap and adaptive cut-off, medium stack with "
        "per-segment attenuation; every term "
        "switchable.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
