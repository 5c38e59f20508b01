// The built-in placeholder shading: enough to render a lit scene before the shading plugins
// (plugins/) land, and written against exactly the interfaces those plugins implement.
#include "glint/plugin/registry.h"

#include <cmath>

namespace glint {

namespace {

class DiffuseMaterial final : public Material {
  public:
    explicit DiffuseMaterial(const Color& color) : m_color(color) {}
    SurfaceResponse at(const SurfacePoint&) const override {
        SurfaceResponse r;
        r.ambient = m_color;
        r.diffuse = m_color;
        return r;
    }

  private:
    Color m_color;
};

// Direct lighting: background where nothing is hit; otherwise Σ_j I_j·k_dr·(N·L_j) over the
// lights that are not shadowed (the diffuse term of Whitted/Hall with one shadow ray per light).
class DirectIntegrator final : public Integrator {
  public:
    explicit DirectIntegrator(bool shadows) : m_shadows(shadows) {}

    Color radiance(const Ray& ray, const ShadingScene& scene,
                   RayCounters& counters) const override {
        const Hit hit = scene.queries->intersect(ray, counters);
        if (!hit.valid()) return scene.background;

        const Vec3f n = shading_normal_facing(hit, ray.direction); // the side the ray arrives on
        const SurfacePoint point = scene.surface_point(hit, n, -ray.direction.normalized());
        const SurfaceResponse response = (*scene.materials)[hit.material]->at(point);

        Color sum;
        for (const auto& light : *scene.lights) {
            const LightSample ls = light->sample(hit.position);
            const float cos_theta = n.dot(ls.direction);
            if (cos_theta <= 0.0f) continue;
            if (m_shadows) {
                Ray shadow;
                shadow.origin = offset_ray_origin(hit, ls.direction);
                shadow.direction = ls.direction;
                // Stop just short of the light, relative to its distance (pbrt ShadowEpsilon).
                shadow.tfar = ls.distance * (1.0f - 1e-4f);
                shadow.origin_primitive = hit.primitive;
                if (scene.queries->occluded(shadow, counters)) continue;
            }
            sum += ls.intensity * response.diffuse * cos_theta;
        }
        return sum;
    }

  private:
    bool m_shadows;
};

} // namespace

void register_builtins(PluginRegistry& registry) {
    PluginInfo diffuse;
    diffuse.kind = PluginKind::material;
    diffuse.type = "diffuse";
    diffuse.doc = "Placeholder Lambertian material (replaced by the shading plugins).";
    diffuse.params = {{"color",
                       ParamType::color,
                       Color(0.8f),
                       0.0,
                       1e6,
                       "diffuse reflectance k_dr·F_dr, linear RGB",
                       {},
                       false}};
    diffuse.make_material = [](const ParamValues& p, const CreateContext&) {
        return std::make_unique<DiffuseMaterial>(p.color("color"));
    };
    registry.add(std::move(diffuse));

    PluginInfo direct;
    direct.kind = PluginKind::integrator;
    direct.type = "direct";
    direct.doc = "Placeholder direct lighting: N·L from every light, hard shadows, background.";
    direct.params = {
        {"shadows", ParamType::boolean, true, 0, 0, "trace one shadow ray per light", {}, false}};
    direct.make_integrator = [](const ParamValues& p, const CreateContext&) {
        return std::make_unique<DirectIntegrator>(p.boolean("shadows"));
    };
    registry.add(std::move(direct));
}

} // namespace glint
