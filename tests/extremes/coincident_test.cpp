// Nearly coincident surfaces (numerics.md §2 "near-coincident shells", §7 case 10): two planes
// 1e-6 apart, a sphere resting on a plane, a sphere inside a shell 1e-6 thinner. The front
// surface must be the one the exact geometry puts first, whatever the order of the shapes, and
// identical on every run. Each shape has an ambient-only colour, so a pixel says what it hit.
#include "extremes.h"

#include "glint/geometry/analytic.h"
#include "reference_geometry.h"

#include <cstring>

using namespace glint;
using namespace glint::extremes;

namespace {

const std::string k_materials = "materials:\n"
                                "  red: {type: hall, color: [1, 0, 0]}\n"
                                "  green: {type: hall, color: [0, 1, 0]}\n"
                                "integrator: {type: whitted, ambient: 1}\n";

std::string two_planes(const std::string& camera, bool green_first) {
    const std::string red = "  - {type: plane, point: [0, 0, 0], material: red}\n";
    const std::string green = "  - {type: plane, point: [0, 1e-6, 0], material: green}\n";
    return "glint: 1\nimage: {resolution: [24, 16]}\ncamera: " + camera + "\n" + k_materials +
           "shapes:\n" + (green_first ? green + red : red + green);
}

int count_colour(const Film& f, int band) {
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) n += f.pixel(x, y)[band] == 1.0f;
    return n;
}

} // namespace

TEST(Coincident, PlanesOneMicronApartShowTheNearerOne) {
    // From above (y = 1, looking down at 45°, hits at t up to ~3): the upper, green plane. From
    // below: the red one. Both orders of the shapes list, bit-identical images.
    const std::string above = "{position: [0, 1, 0], look_at: [0, 0, -1], fov: 40}";
    const std::string below = "{position: [0, -1, 0], look_at: [0, 0, -1], fov: 40}";
    for (bool green_first : {false, true}) {
        const RenderResult a = render_yaml(two_planes(above, green_first));
        EXPECT_EQ(count_colour(a.film, 1), 24 * 16) << green_first;
        const RenderResult b = render_yaml(two_planes(below, green_first));
        EXPECT_EQ(count_colour(b.film, 0), 24 * 16) << green_first;
    }
    const RenderResult a1 = render_yaml(two_planes(above, false));
    const RenderResult a2 = render_yaml(two_planes(above, true));
    EXPECT_EQ(std::memcmp(a1.film.rgb.data(), a2.film.rgb.data(), a1.film.rgb.size() * 4), 0);
}

TEST(Coincident, PlanesOneMicronApartAtAGrazingAngleFarAway) {
    // The camera 1e4 from the origin and 1 above, looking 5.7° down with a 10° view: rays meet
    // the planes at t ≈ 6..60, where a float ulp of t is up to 4e-6, about the separation along
    // the ray, 1e-6/|d_y|; hits on analytic planes are chosen and recomputed in double.
    const std::string cam = "{position: [1e4, 1, 1e4], look_at: [1e4, 0.9, 9999], fov: 10}";
    const RenderResult a = render_yaml(two_planes(cam, false));
    const RenderResult b = render_yaml(two_planes(cam, true));
    // Every pixel whose centre ray points down sees the plane, and it is the green one.
    const SceneDesc desc = test::scene_desc(two_planes(cam, false));
    const test::ReferenceCamera camera(desc.camera, 24, 16, desc.camera.position);
    int down = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x) {
            if (camera.ray(x + 0.5, y + 0.5).direction.y >= 0) continue;
            ++down;
            test::expect_color(a.film.pixel(x, y), 0, 1, 0, 0);
            test::expect_color(b.film.pixel(x, y), 0, 1, 0, 0);
        }
    EXPECT_GT(down, 150);
}

TEST(Coincident, SphereRestingOnAPlaneMeetsItWhereTheGeometrySays) {
    // A unit sphere on y = 0 seen edge-on at its contact point: each pixel shows whichever the
    // double intersection puts first; pixels where the two are within 1e-6 of each other along
    // the ray (the contact point itself) are skipped.
    const std::string yaml = "glint: 1\nimage: {resolution: [32, 32]}\n"
                             "camera: {position: [0, 0.05, 4], look_at: [0, 0, 0], fov: 8}\n" +
                             k_materials +
                             "shapes:\n  - {type: plane, material: green}\n"
                             "  - {type: sphere, center: [0, 1, 0], radius: 1, material: red}\n";
    const RenderResult r = render_yaml(yaml);
    const SceneDesc desc = test::scene_desc(yaml);
    const test::ReferenceCamera camera(desc.camera, 32, 32, desc.camera.position);
    const Vec3d c = Vec3d(0, 1, 0) - desc.camera.position, q = Vec3d(0.0) - desc.camera.position;
    int red = 0, green = 0, sky = 0, skipped = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const test::ReferenceRay ray = camera.ray(x + 0.5, y + 0.5);
            const Vec3d o = ray.origin, d = ray.direction;
            const double ts = test::reference_sphere_hit(o, d, c, 1.0, 0, INFINITY);
            const double tp = test::reference_plane_hit(o, d, q, Vec3d(0, 1, 0), 0, INFINITY);
            if (std::isfinite(ts) && std::isfinite(tp) && std::fabs(ts - tp) < 1e-6) {
                ++skipped;
                continue;
            }
            const Color px = r.film.pixel(x, y);
            if (ts < tp) {
                ++red;
                test::expect_color(px, 1, 0, 0, 0);
            } else if (std::isfinite(tp)) {
                ++green;
                test::expect_color(px, 0, 1, 0, 0);
            } else {
                ++sky;
                test::expect_color(px, 0, 0, 0, 0);
            }
        }
    EXPECT_GT(red, 100);
    EXPECT_GT(green, 100);
    EXPECT_LE(skipped, 2);
}

namespace {

// Spheres of radius 1 and 1 − gap, the outer one clear glass of ior 1 (rays go straight
// through), the inner one opaque red, seen by an orthographic camera on the z axis at `camera_z`.
Film shell(double gap, double camera_z) {
    return render_yaml("glint: 1\nimage: {resolution: [32, 32]}\n"
                       "camera: {type: orthographic, height: 2.2, position: [0, 0, " +
                       num(camera_z) +
                       "], look_at: [0, 0, 0]}\n"
                       "materials:\n  red: {type: hall, color: [1, 0, 0]}\n"
                       "  clear: {type: hall, preset: glass, ior: 1}\n"
                       "integrator: {type: whitted, ambient: 1}\n"
                       "shapes:\n  - {type: sphere, radius: 1, material: clear}\n"
                       "  - {type: sphere, radius: " +
                       num(1.0 - gap) + ", material: red}\n")
        .film;
}

// Pixels whose ray meets the outer sphere away from its rim that do not show the inner one.
int leaks(const Film& f) {
    int n = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const double px = 2.2 * ((x + 0.5) / 32 - 0.5), py = 2.2 * (0.5 - (y + 0.5) / 32);
            if (px * px + py * py > 0.998) continue; // rim: grazing both spheres
            const Color c = f.pixel(x, y);
            n += !(c[0] == 1.0f && c[1] == 0.0f && c[2] == 0.0f);
        }
    return n;
}

} // namespace

TEST(Coincident, ThinGlassShellIsCrossedInOrder) {
    // numerics.md §2 "near-coincident shells": every ray through the outer sphere must reach
    // the inner one; none may skip it because its origin offset jumped the gap. The offset of a
    // ray leaving a sphere is its hit point's error bound, 2 float ulps of the hit's largest
    // render-space coordinate, plus one ulp of rounding away (src/accel/ray.cpp): the gap must be
    // larger than about 4 ulp(distance from the camera). Resolved: a 1e-5 gap seen from 4
    // (4 ulp(4) = 1.9e-6) and a 1e-6 gap seen from 0.5 (4 ulp(0.5) = 2.4e-7).
    EXPECT_EQ(leaks(shell(1e-5, 5.0)), 0);
    EXPECT_EQ(leaks(shell(1e-6, 1.5)), 0);
    // Not resolved (documented in docs/extremes.md, not asserted): a 1e-6 gap seen from 4.
}

TEST(Coincident, ShellOneMicronInsideAnotherIsHiddenFromACameraFarAway) {
    // issue 17: two opaque concentric spheres, radii 1 and 1 − 1e-6, seen from 100. Along every
    // ray through the inner disk the two hits are 1e-6 to 2e-5 apart in t, near a float ulp of
    // t (7.6e-6), so many round to the same float distance; the callbacks must
    // keep the nearer one in double, not the one Embree happens to visit last. Every pixel on
    // the spheres shows the outer, red one, in both orders of the shapes list.
    for (const bool inner_first : {false, true}) {
        const std::string outer = "  - {type: sphere, center: [0, 0, 0], radius: 1, "
                                  "material: red}\n";
        const std::string inner = "  - {type: sphere, center: [0, 0, 0], radius: 0.999999, "
                                  "material: green}\n";
        const Film f =
            render_yaml("glint: 1\nimage: {resolution: [32, 32]}\n"
                        "camera: {position: [0, 0, 100], look_at: [0, 0, 0], "
                        "fov: 1.3}\n" +
                        k_materials + "shapes:\n" + (inner_first ? inner + outer : outer + inner))
                .film;
        int red = 0, green = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                red += f.pixel(x, y)[0] == 1.0f;
                green += f.pixel(x, y)[1] > 0.0f;
            }
        EXPECT_EQ(green, 0) << "inner first " << inner_first;
        EXPECT_GT(red, 32 * 32 / 2) << "inner first " << inner_first;
    }
}
