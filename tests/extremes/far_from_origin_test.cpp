// numerics.md §7 cases 7–9: a scene 1e4 and 1e6 from the origin renders like the same scene at
// the origin, because render space follows the camera (render_scene.h). The origin render is
// checked against the closed form (no acne, no holes), the far renders against it.
#include "extremes.h"

#include "glint/geometry/analytic.h"
#include "reference_geometry.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// A diffuse plane, a diffuse sphere standing on it, a mirror sphere and a point light, all
// shifted by `offset` along every axis. 96×64 pixels, 1 sample at each pixel centre.
std::string scene_at(double offset) {
    const auto at = [&](double x, double y, double z) {
        return vec(x + offset, y + offset, z + offset);
    };
    return "glint: 1\nimage: {resolution: [96, 64]}\n"
           "camera: {position: " +
           at(0, 2, 6) + ", look_at: " + at(0, 0.5, 0) +
           ", fov: 50}\n"
           "materials: {mirror: {type: hall, preset: mirror, reflectance: 0.8}}\n"
           "shapes:\n"
           "  - {type: plane, point: " +
           at(0, 0, 0) +
           ", normal: [0, 1, 0]}\n"
           "  - {type: sphere, center: " +
           at(0, 1, 0) +
           ", radius: 1}\n"
           "  - {type: sphere, center: " +
           at(-2.2, 0.7, -0.5) +
           ", radius: 0.7, material: mirror}\n"
           "lights: [{type: point, position: " +
           at(3, 5, 2) + ", intensity: 1}]\n";
}

} // namespace

TEST(FarFromOrigin, SceneAtTheOriginHasNoAcneOrHolesOnThePlane) {
    // Every plane pixel seen directly, not shadowed by either sphere (tested in double), must be
    // lit with exactly the closed form k_dr·C·I·(N·L) = 0.8·(L_y); every shadowed one black.
    const RenderResult r = render_yaml(scene_at(0.0));
    const SceneDesc desc = test::scene_desc(scene_at(0.0));
    const test::ReferenceCamera camera(desc.camera, 96, 64, Vec3d(0.0));
    const Vec3d light(3, 5, 2), c1(0, 1, 0), c2(-2.2, 0.7, -0.5);
    int lit = 0, dark = 0, wrong = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x) {
            const test::ReferenceRay ray = camera.ray(x + 0.5, y + 0.5);
            const Vec3d o = ray.origin, d = ray.direction;
            const double tp =
                test::reference_plane_hit(o, d, Vec3d(0.0), Vec3d(0, 1, 0), 0, INFINITY);
            const double ts = std::min(test::reference_sphere_hit(o, d, c1, 1.0, 0, INFINITY),
                                       test::reference_sphere_hit(o, d, c2, 0.7, 0, INFINITY));
            if (!std::isfinite(tp) || ts < tp + 1e-6) continue; // not a direct plane pixel
            const Vec3d p = o + d * tp;
            const Vec3d l = (light - p).normalized();
            const double dist = (light - p).length();
            // Skip shadow rays that graze a sphere to within 1e-4 (float precision of the ray).
            const auto graze = [&](const Vec3d& c, double rad) {
                const Vec3d f = p - c;
                return std::fabs((f - l * f.dot(l)).length() - rad) < 1e-4;
            };
            if (graze(c1, 1.0) || graze(c2, 0.7)) continue;
            const bool shadowed =
                std::isfinite(test::reference_sphere_hit(p, l, c1, 1.0, 0, dist)) ||
                std::isfinite(test::reference_sphere_hit(p, l, c2, 0.7, 0, dist));
            const double expected = shadowed ? 0.0 : 0.8 * l.y;
            (shadowed ? dark : lit)++;
            if (std::fabs(r.film.pixel(x, y)[0] - expected) > 2e-6) ++wrong;
        }
    EXPECT_GT(lit, 2000);
    EXPECT_GT(dark, 50);
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(nonfinite_values(r.film), 0u);
}

TEST(FarFromOrigin, At1e4TheImageEqualsTheSceneAtTheOrigin) {
    // Tolerance 1e-5 absolute per channel: render-space positions differ from the origin scene
    // by the double rounding of (x + 1e4) − 1e4, ≤ 1e-12.
    const RenderResult origin = render_yaml(scene_at(0.0));
    const RenderResult far = render_yaml(scene_at(1e4));
    EXPECT_LE(max_abs_diff(origin.film, far.film), 1e-5);
    EXPECT_EQ(origin.stats.rays.secondary, far.stats.rays.secondary);
    EXPECT_EQ(origin.stats.rays.shadow, far.stats.rays.shadow);
}

TEST(FarFromOrigin, At1e6TheImageEqualsTheSceneAtTheOrigin) {
    // In world-space float a unit sphere at 1e6 is 16 ulps across (ulp = 0.0625); rendered
    // relative to the camera it is the same scene to the double rounding of (x + 1e6) − 1e6,
    // ≤ 1.2e-10. Tolerance 1e-5 absolute per channel.
    const RenderResult origin = render_yaml(scene_at(0.0));
    const RenderResult far = render_yaml(scene_at(1e6));
    EXPECT_LE(max_abs_diff(origin.film, far.film), 1e-5);
    EXPECT_EQ(origin.stats.rays.secondary, far.stats.rays.secondary);
    EXPECT_EQ(origin.stats.rays.shadow, far.stats.rays.shadow);
    EXPECT_EQ(nonfinite_values(far.film), 0u);
}
