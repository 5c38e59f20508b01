// End-to-end renders checked numerically: silhouettes against the analytic disc, shading against
// the closed form, precision far from the origin, determinism across thread counts and tiles.
#include "../unit/test_scene.h"

#include "glint/geometry/analytic.h"
#include "reference_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace glint;

namespace {

RenderResult render_text(const std::string& yaml, int threads = 0, int tile = 32) {
    auto scene = test::render_scene(yaml);
    RenderOptions options;
    options.threads = threads;
    options.tile_size = tile;
    return render(*scene, options);
}

} // namespace

TEST(EndToEnd, SphereSilhouetteIsTheAnalyticDisc) {
    // Camera at the origin looking down -z at a sphere of radius 2 at distance 10: a pixel is
    // covered exactly when its centre ray is within asin(0.2) of the axis.
    const int n = 101;
    RenderResult r = render_text(R"(glint: 1
image: {resolution: [101, 101]}
camera: {position: [0, 0, 0], look_at: [0, 0, -1], fov: 30}
background: 1
shapes: [{type: sphere, center: [0, 0, -10], radius: 2}]
)");
    CameraDesc cam;
    cam.fov_degrees = 30;
    const test::ReferenceCamera camera(cam, n, n, Vec3d(0.0));
    const double half_angle = std::asin(0.2);
    int checked = 0, wrong = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const test::ReferenceRay ray = camera.ray(x + 0.5, y + 0.5);
            const double angle =
                std::acos(std::min(1.0, double(-ray.direction.z) / double(ray.direction.length())));
            if (std::fabs(angle - half_angle) < 1e-6) continue; // on the rim to float precision
            ++checked;
            const bool covered = angle < half_angle;
            const float v = r.film.pixel(x, y)[0];
            if (covered != (v == 0.0f)) ++wrong;
        }
    EXPECT_GT(checked, n * n - 10);
    EXPECT_EQ(wrong, 0);
}

TEST(EndToEnd, DiffuseShadingMatchesTheClosedForm) {
    // Orthographic view of a unit sphere, light far along +z, no falloff: pixel = k_dr·I·(N·L).
    const int n = 64;
    RenderResult r = render_text(R"(glint: 1
image: {resolution: [64, 64]}
camera: {type: orthographic, height: 2.5, position: [0, 0, 5], look_at: [0, 0, 0]}
materials: {m: {type: hall, color: [0.5, 0.25, 1.0]}}
shapes: [{type: sphere, center: [0, 0, 0], radius: 1, material: m}]
lights: [{type: point, position: [0, 0, 1000], intensity: [2, 2, 2]}]
)");
    int hits = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double px = 2.5 * ((x + 0.5) / n - 0.5), py = 2.5 * (0.5 - (y + 0.5) / n);
            const double rho2 = px * px + py * py;
            const Color c = r.film.pixel(x, y);
            if (rho2 >= 1.0) {
                EXPECT_EQ(c[0], 0.0f);
                continue;
            }
            ++hits;
            const Vec3d p(px, py, std::sqrt(1.0 - rho2));
            const double cos_theta = p.dot((Vec3d(0, 0, 1000) - p).normalized());
            EXPECT_NEAR(c[0], 0.5 * 2 * cos_theta, 2e-6) << x << "," << y;
            EXPECT_NEAR(c[1], 0.25 * 2 * cos_theta, 2e-6);
            EXPECT_NEAR(c[2], 1.0 * 2 * cos_theta, 2e-6);
        }
    EXPECT_GT(hits, 2000); // pi (2 / 2.5)^2 / 4 of the 64x64 pixels = 2059
}

namespace {

std::string far_scene(double offset) {
    const auto at = [&](double x, double y, double z) {
        return "[" + std::to_string(x + offset) + ", " + std::to_string(y + offset) + ", " +
               std::to_string(z + offset) + "]";
    };
    return "glint: 1\nimage: {resolution: [96, 64]}\n"
           "camera: {position: " +
           at(0, 2, 6) + ", look_at: " + at(0, 0.5, 0) +
           ", fov: 50}\n"
           "shapes:\n"
           "  - {type: plane, point: " +
           at(0, 0, 0) +
           ", normal: [0, 1, 0]}\n"
           "  - {type: sphere, center: " +
           at(0, 1, 0) +
           ", radius: 1}\n"
           "lights: [{type: point, position: " +
           at(3, 5, 2) + ", intensity: 1}]\n";
}

} // namespace

TEST(EndToEnd, SphereAndPlaneFarFromTheOriginHaveNoAcneOrHoles) {
    // The issue's acceptance case: the scene placed 1e4 from the origin. Every plane pixel that
    // the sphere does not shadow (tested analytically in double) must be lit with exactly the
    // closed-form value, and every shadowed one must be dark.
    const double offset = 1e4;
    RenderResult r = render_text(far_scene(offset));
    SceneDesc desc = test::scene_desc(far_scene(offset));
    const test::ReferenceCamera camera(desc.camera, 96, 64, desc.camera.position);
    const Vec3d origin = desc.camera.position;
    const Vec3d light = Vec3d(3, 5, 2) + Vec3d(offset);
    const Vec3d centre = Vec3d(0, 1, 0) + Vec3d(offset);
    int plane_pixels = 0, wrong = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x) {
            const test::ReferenceRay ray = camera.ray(x + 0.5, y + 0.5);
            const Vec3d d = ray.direction;
            const double t_sphere =
                test::reference_sphere_hit(origin, d, centre, 1.0, 0.0, INFINITY);
            const double t_plane =
                test::reference_plane_hit(origin, d, Vec3d(offset), Vec3d(0, 1, 0), 0.0, INFINITY);
            if (!std::isfinite(t_plane) || t_sphere < t_plane) continue;
            const Vec3d p = origin + d * t_plane;
            const Vec3d to_light = light - p;
            const double dist = to_light.length();
            const double t_block =
                test::reference_sphere_hit(p, to_light / dist, centre, 1.0, 0.0, dist);
            // Skip pixels whose shadow ray grazes the sphere to within float precision.
            const Vec3d f = p - centre;
            const Vec3d l = to_light / dist;
            const double miss_distance = (f - l * f.dot(l)).length() - 1.0;
            if (std::fabs(miss_distance) < 1e-3) continue;
            ++plane_pixels;
            const float v = r.film.pixel(x, y)[0];
            const double expected = std::isfinite(t_block) ? 0.0 : 0.8 * (to_light.y / dist);
            if (std::fabs(v - expected) > 1e-4) ++wrong;
        }
    EXPECT_GT(plane_pixels, 3000);
    EXPECT_EQ(wrong, 0);
    // And the image equals the same scene at the origin (camera-relative rendering).
    RenderResult at_origin = render_text(far_scene(0.0));
    double max_diff = 0;
    for (std::size_t i = 0; i < r.film.rgb.size(); ++i)
        max_diff = std::max(max_diff, double(std::fabs(r.film.rgb[i] - at_origin.film.rgb[i])));
    EXPECT_LT(max_diff, 1e-4);
}

TEST(EndToEnd, BitIdenticalForAnyThreadCountAndTileSize) {
    const std::string scene = R"(glint: 1
image: {resolution: [75, 41], spp: 9}
camera: {position: [0, 1, 4], look_at: [0, 0.5, 0]}
shapes:
  - {type: plane}
  - {type: sphere, center: [0, 1, 0], radius: 1}
  - {type: mesh, vertices: [[1, 0, 1], [2, 0, 1], [1.5, 1, 1]], triangles: [[0, 1, 2]]}
lights: [{type: point, position: [3, 5, 2], intensity: 1}]
)";
    RenderResult one = render_text(scene, 1, 32);
    RenderResult two = render_text(scene, 2, 32);
    RenderResult odd_tiles = render_text(scene, 2, 7);
    ASSERT_EQ(one.film.rgb.size(), two.film.rgb.size());
    EXPECT_EQ(std::memcmp(one.film.rgb.data(), two.film.rgb.data(), one.film.rgb.size() * 4), 0);
    EXPECT_EQ(std::memcmp(one.film.rgb.data(), odd_tiles.film.rgb.data(), one.film.rgb.size() * 4),
              0);
    EXPECT_EQ(one.stats.rays.camera, 75u * 41u * 9u);
    EXPECT_EQ(one.stats.rays.shadow, two.stats.rays.shadow);
}

TEST(EndToEnd, RenderPixelReproducesTheImage) {
    const std::string scene = R"(glint: 1
image: {resolution: [20, 10], spp: 4}
camera: {position: [0, 1, 4], look_at: [0, 0.5, 0]}
shapes: [{type: plane}, {type: sphere, center: [0, 1, 0], radius: 1}]
lights: [{type: point, position: [3, 5, 2], intensity: 1}]
)";
    auto rs = test::render_scene(scene);
    RenderResult full = render(*rs, RenderOptions{});
    RenderStats stats;
    const Color c = render_pixel(*rs, 13, 6, 0, stats);
    EXPECT_EQ(c, full.film.pixel(13, 6));
}

TEST(EndToEnd, WarnsWhenASphereIsBelowFloatResolutionFromTheCamera) {
    // numerics.md §7 case 7: r = 1e-4 at 1e6 from the camera is 1.6e-3 float ulps across.
    auto far = test::render_scene(R"(glint: 1
camera: {position: [0, 0, 0], look_at: [0, 0, -1]}
shapes: [{type: sphere, center: [0, 0, -1e6], radius: 1e-4}, {type: sphere, center: [0, 0, -10]}]
)");
    ASSERT_EQ(far->warnings.size(), 1u);
    EXPECT_EQ(far->warnings[0], "test.yaml:3:10: sphere of radius 0.000100 is below 1000 float "
                                "ulps of its distance from the camera; expect precision artefacts");
    // The same sphere with the camera beside it is fine: render space follows the camera.
    auto near = test::render_scene(R"(glint: 1
camera: {position: [0, 0, -999999.9], look_at: [0, 0, -1e6]}
shapes: [{type: sphere, center: [0, 0, -1e6], radius: 1e-4}]
)");
    EXPECT_TRUE(near->warnings.empty());
}
