// CSG at the edges of its numerics (docs/extremes.md "CSG"): coincident surfaces of two
// children, rays grazing the edge where two children meet, rays leaving a CSG surface, and a
// CSG far from the origin. Every test asserts values: closed forms, or the same scene at the
// origin.
#include "extremes.h"

#include "accel/csg_geometry.h"
#include "glint/geometry/csg.h"

#include <cstring>

using namespace glint;
using namespace glint::extremes;

namespace {

SolidShape sphere(const Vec3d& c, double r) {
    SolidShape s;
    s.kind = SolidKind::sphere;
    s.a = c;
    s.r0 = r;
    return s;
}

// A lens: unit spheres at x = ±0.6.
CsgTree lens() {
    CsgTree t;
    const auto a = t.add_leaf(sphere({-0.6, 0, 0}, 1), 1);
    const auto b = t.add_leaf(sphere({0.6, 0, 0}, 1), 2);
    t.add_node(CsgOp::intersection, {a, b});
    t.finish();
    return t;
}

// The lens's rim is the circle x = 0, y² + z² = 1 - 0.36 = 0.64.
constexpr double k_rim = 0.8;

} // namespace

TEST(CsgExtremes, CoincidentCutFacesShowTheKeptFace) {
    // A hemisphere (sphere ∩ y ≤ 0, red cut face) minus the half-space y ≥ 0 (green), whose
    // boundary is the cut face itself. The subtraction removes nothing, so from above every ray
    // that meets the disc |(x, z)| < 1 must see the red face at y = 0, never green, a hole or
    // speckle: coincident crossings are classified together (csg.h).
    const std::string yaml =
        "glint: 1\nimage: {resolution: [40, 40]}\n"
        "camera: {type: orthographic, position: [0, 3, 0], look_at: [0, 0, 0], up: [0, 0, -1], "
        "height: 2.4}\n"
        "integrator: {type: whitted, ambient: 1}\n"
        "materials:\n  red: {type: hall, color: [1, 0, 0]}\n"
        "  green: {type: hall, color: [0, 1, 0]}\n  blue: {type: hall, color: [0, 0, 1]}\n"
        "shapes:\n"
        "  - type: csg\n    operation: difference\n    children:\n"
        "      - type: csg\n        operation: intersection\n        children:\n"
        "          - {type: sphere, radius: 1, material: blue}\n"
        "          - {type: plane, normal: [0, 1, 0], material: red}\n"
        "      - {type: plane, normal: [0, -1, 0], material: green}\n";
    const RenderResult r = render_yaml(yaml);
    int inside = 0, red = 0, other = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const double px = ((x + 0.5) / 40.0 - 0.5) * 2.4, pz = ((y + 0.5) / 40.0 - 0.5) * 2.4;
            const double rr = px * px + pz * pz;
            if (rr > 0.98 || (rr > 0.9 && rr < 1.02)) continue; // keep off the rim
            const Color c = r.film.pixel(x, y);
            if (rr < 1.0) {
                ++inside;
                if (c[0] == 1.0f && c[1] == 0.0f && c[2] == 0.0f)
                    ++red;
                else
                    ++other;
            }
        }
    EXPECT_GT(inside, 700); // π·0.9 over 2.4²/40² per pixel: 785
    EXPECT_EQ(red, inside);
    EXPECT_EQ(other, 0);
}

TEST(CsgExtremes, RaysGrazingTheLensRimEnterAndLeaveOnce) {
    // 20,000 rays aimed within 1e-7 .. 1e-2 of the rim, from every side and at grazing angles.
    // Each ray that enters the lens must leave it again from the entry point as a secondary ray
    // leaves it (float, offset inwards, starting on that leaf), and both points must lie on the
    // lens: on one sphere to 1e-9 and inside the other.
    const CsgTree t = lens();
    int entered = 0, failures = 0;
    std::uint64_t seed = 12345;
    auto uniform = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) * 0x1.0p-53;
    };
    auto on_lens = [&](const Vec3d& p) {
        const double da = (p - Vec3d(-0.6, 0, 0)).length(), db = (p - Vec3d(0.6, 0, 0)).length();
        return (std::fabs(da - 1) < 1e-9 && db < 1 + 1e-9) ||
               (std::fabs(db - 1) < 1e-9 && da < 1 + 1e-9);
    };
    for (int i = 0; i < 20000; ++i) {
        const double phi = 2 * k_pi * uniform();
        const double miss = std::pow(10.0, -7.0 + 5.0 * uniform()) * (uniform() < 0.5 ? -1 : 1);
        const Vec3d rim(0, (k_rim + miss) * std::cos(phi), (k_rim + miss) * std::sin(phi));
        // Directions in the plane tangent to the rim circle, tilted by up to ±5° out of it.
        const Vec3d tangent(0, -std::sin(phi), std::cos(phi));
        const double a = 2 * k_pi * uniform(), tilt = (uniform() - 0.5) * 0.17;
        const Vec3d radial(0, std::cos(phi), std::sin(phi));
        const Vec3d d =
            (Vec3d(1, 0, 0) * std::cos(a) + tangent * std::sin(a) + radial * tilt).normalized();
        const Vec3d o = rim - d * 4.0;
        const auto in = t.intersect(o, d, 0.0, INFINITY);
        if (!in) continue;
        ++entered;
        const Vec3d p = o + d * in->t;
        // What a secondary ray starts from (ray.cpp offset_ray_origin): the float hit point moved
        // inwards by twice its error bound (4 float ulps of its largest coordinate, the CSG's
        // Hit::position_error), with the origin error the Embree callback allows.
        const double err = 4.0 * 0x1.0p-24 * max_abs_component(p);
        const Vec3d pf = to_double(to_float(p - in->normal * (2.0 * err)));
        const auto out = t.intersect(pf, d, 0.0, INFINITY, in->leaf, accel::csg_origin_error(pf));
        if (!on_lens(p) || !out || !on_lens(pf + d * out->t) || out->normal.dot(d) <= 0.0 ||
            in->normal.dot(d) >= 0.0) {
            ++failures;
            if (failures < 6)
                ADD_FAILURE() << "miss " << miss << " on " << on_lens(p) << " out " << bool(out)
                              << " t " << (out ? out->t : -1) << " on_out "
                              << (out ? on_lens(pf + d * out->t) : false) << " nd "
                              << (out ? out->normal.dot(d) : 0) << " in " << in->normal.dot(d)
                              << " leaf " << in->leaf << (out ? out->leaf : 9);
        }
    }
    EXPECT_GT(entered, 5000);
    EXPECT_EQ(failures, 0);
}

namespace {

// A glass lens (ior 1, so rays go straight on) absorbing by Beer–Lambert with σ = 0.5 per unit
// over a white background, seen edge-on through its rim, `offset` from the origin along every
// axis with the camera.
std::string absorbing_lens(double offset) {
    const auto at = [&](double x, double y, double z) {
        return vec(x + offset, y + offset, z + offset);
    };
    return "glint: 1\nimage: {resolution: [48, 48]}\nbackground: 1\n"
           "camera: {position: " +
           at(0.3, 0.2, 3) + ", look_at: " + at(0, 0, 0) +
           ", fov: 40}\n"
           "integrator: {type: whitted, max_depth: 8}\n"
           "materials:\n  glass: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, "
           "ior: 1, fade_distance: 2, fade_power: 1001, fade_color: 0}\n"
           "shapes:\n  - type: csg\n    operation: intersection\n    material: glass\n"
           "    transform: [{rotate: [0, 80, 0]}, {translate: " +
           at(0, 0, 0) +
           "}]\n    children:\n"
           "      - {type: sphere, center: [-0.6, 0, 0], radius: 1}\n"
           "      - {type: sphere, center: [0.6, 0, 0], radius: 1}\n";
}

} // namespace

TEST(CsgExtremes, AbsorbingLensNeverLeaksOrTrapsARay) {
    // Every ray crosses at most the lens's longest chord, its rim diameter 1.6: a pixel darker
    // than exp(-0.5·1.6) = 0.449 means a ray missed the exit (it would go on inside, to black);
    // one that enters must be darker than the background, since it travels inside.
    const RenderResult r = render_yaml(absorbing_lens(0.0));
    int dark = 0, too_dark = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const float v = r.film.pixel(x, y)[0];
            if (v < 0.999f) ++dark;
            if (v < std::exp(-0.5f * 1.6f) - 1e-4f) ++too_dark;
        }
    EXPECT_GT(dark, 400);
    EXPECT_EQ(too_dark, 0);
}

TEST(CsgExtremes, LensFarFromTheOriginRendersAsAtTheOrigin) {
    // Render space follows the camera, and the CSG is classified in double there: at 1e4 and
    // 1e6 from the origin the image equals the one at the origin (measured: max difference 0 at
    // 1e4 and 6e-8 at 1e6).
    const RenderResult origin = render_yaml(absorbing_lens(0.0));
    const RenderResult near = render_yaml(absorbing_lens(1e4));
    const RenderResult far = render_yaml(absorbing_lens(1e6));
    EXPECT_LT(max_abs_diff(origin.film, near.film), 1e-5);
    EXPECT_LT(max_abs_diff(origin.film, far.film), 1e-5);
}

namespace {

// An absorbing glass (ior 1.5) merge of a cube and a sphere through its corner, turned to show
// three faces, edges and corners, over a white background; the cube is a `box` or the same cube
// as a closed mesh of 12 triangles, `offset` from the origin with the camera.
std::string glass_cube(bool as_mesh, double offset) {
    const auto at = [&](double x, double y, double z) {
        return vec(x + offset, y + offset, z + offset);
    };
    const std::string cube =
        as_mesh ? "      - {type: mesh, vertices: [[-0.7, -0.7, -0.7], [0.7, -0.7, -0.7], [-0.7, "
                  "0.7, -0.7], [0.7, 0.7, -0.7], [-0.7, -0.7, 0.7], [0.7, -0.7, 0.7], [-0.7, 0.7, "
                  "0.7], [0.7, 0.7, 0.7]], triangles: [[0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, "
                  "5], [0, 1, 5], [0, 5, 4], [2, 6, 7], [2, 7, 3], [0, 2, 3], [0, 3, 1], [4, 5, "
                  "7], [4, 7, 6]]}\n"
                : "      - {type: box, corner1: [-0.7, -0.7, -0.7], corner2: [0.7, 0.7, 0.7]}\n";
    return "glint: 1\nimage: {resolution: [64, 64]}\nbackground: 1\n"
           "camera: {position: " +
           at(0.4, 0.9, 3.2) + ", look_at: " + at(0, 0, 0) +
           ", fov: 45}\n"
           "integrator: {type: whitted, max_depth: 10}\n"
           "materials:\n  glass: {type: povray, pigment: 1, transmit: 0.9, ambient: 0, diffuse: 0, "
           "phong: 0.5, ior: 1.5, fade_distance: 2, fade_power: 1001, fade_color: [0.2, 0.5, "
           "0.9]}\n"
           "shapes:\n  - type: csg\n    operation: merge\n    material: glass\n"
           "    transform: [{rotate: [25, 40, 0]}, {translate: " +
           at(0, 0, 0) + "}]\n    children:\n" + cube +
           "      - {type: sphere, center: [0.7, 0.7, 0.7], radius: 0.45}\n"
           "lights: [{type: point, position: " +
           at(3, 5, 4) + ", intensity: 1}]\n";
}

} // namespace

TEST(CsgExtremes, AGlassCubeMeshRendersAsTheGlassBox) {
    // Refraction, total internal reflection and Beer–Lambert fades through a cube seen across
    // its edges and corners, up to 10 bounces: the secondary rays leave the mesh's faces as they
    // leave the box's (the crossing nearest the origin taken as the surface left). Measured:
    // the images are identical (max difference 0) at the origin and 1e4 from it.
    for (const double offset : {0.0, 1e4}) {
        const RenderResult box = render_yaml(glass_cube(false, offset));
        const RenderResult mesh = render_yaml(glass_cube(true, offset));
        EXPECT_LT(max_abs_diff(box.film, mesh.film), 1e-5) << "offset " << offset;
        int glass = 0; // pixels seen through the glass (the background is white)
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) glass += box.film.pixel(x, y)[2] < 0.99f ? 1 : 0;
        EXPECT_GT(glass, 800) << "offset " << offset;
    }
}
