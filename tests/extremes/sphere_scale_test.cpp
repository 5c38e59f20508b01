// numerics.md §7 cases 1, 2 and 7: spheres of radius 1e-4 and 1e6 seen from near and far, and
// a camera inside a sphere. Each pixel centre is intersected in double (the Ray Tracing Gems
// ch. 7 formulas of src/geometry/analytic.cpp, validated by tests/unit/analytic_test.cpp against
// the closed form), then: coverage must match the closed form (perpendicular distance of the
// centre ray below r) exactly, skipping pixels whose ray passes within 1e-6·r of the rim, and
// the diffuse shading k_dr·C·I·max(0, N·L) must match to 2e-6 (float
// output; measured worst 1.7e-7).
#include "extremes.h"

#include "glint/geometry/analytic.h"
#include "reference_geometry.h"

using namespace glint;
using namespace glint::extremes;

namespace {

struct SphereView {
    Vec3d camera, look_at;
    double fov = 40;
    Vec3d centre;
    double radius = 1;
    Vec3d light;
};

struct Outcome {
    int covered = 0, empty = 0, wrong_coverage = 0, wrong_shade = 0, skipped = 0;
    double worst_shade = 0.0;
};

Outcome check(const SphereView& v, int n = 48) {
    const std::string yaml =
        "glint: 1\nimage: {resolution: [" + std::to_string(n) + ", " + std::to_string(n) +
        "]}\ncamera: {position: " + vec(v.camera.x, v.camera.y, v.camera.z) +
        ", look_at: " + vec(v.look_at.x, v.look_at.y, v.look_at.z) + ", fov: " + num(v.fov) +
        "}\nmaterials: {m: {type: hall, color: [0.9, 0.5, 0.25]}}\n"
        "shapes: [{type: sphere, center: " +
        vec(v.centre.x, v.centre.y, v.centre.z) + ", radius: " + num(v.radius) +
        ", material: m}]\nlights: [{type: point, position: " +
        vec(v.light.x, v.light.y, v.light.z) + "}]\n";
    const RenderResult r = render_yaml(yaml);
    EXPECT_EQ(nonfinite_values(r.film), 0u);
    const SceneDesc desc = test::scene_desc(yaml);
    const test::ReferenceCamera camera(desc.camera, n, n, desc.camera.position);
    const Vec3d c = desc.shapes[0].center - desc.camera.position;
    const Vec3d light = v.light - desc.camera.position;
    const double rad = desc.shapes[0].radius;
    Outcome out;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const test::ReferenceRay ray = camera.ray(x + 0.5, y + 0.5);
            const Vec3d o = ray.origin, d = ray.direction;
            const Vec3d f = o - c;
            const double perp = (f - d * f.dot(d)).length();
            if (std::fabs(perp - rad) < 1e-6 * rad) {
                ++out.skipped;
                continue;
            }
            // Closed-form coverage: the centre ray meets the sphere iff its perpendicular
            // distance from the centre is below r (for a camera outside, iff the angle to the
            // centre is below asin(r/D), the projected radius); inside, always.
            const bool covers = perp < rad && (f.length() < rad || f.dot(d) < 0.0);
            const double t = test::reference_sphere_hit(o, d, c, rad, 0.0, INFINITY);
            EXPECT_EQ(covers, std::isfinite(t)) << x << "," << y; // the reference agrees
            const Color px = r.film.pixel(x, y);
            if (!covers) {
                ++out.empty;
                if (px[0] != 0.0f) ++out.wrong_coverage;
                continue;
            }
            ++out.covered;
            const Vec3d p = o + d * t;
            Vec3d nrm = (p - c) / rad;
            if (nrm.dot(d) > 0) nrm = -nrm; // the side the ray arrives on
            const double cos_l = std::max(0.0, nrm.dot((light - p).normalized()));
            const double expected[3] = {0.9 * cos_l, 0.5 * cos_l, 0.25 * cos_l};
            if (cos_l > 0.0 && px[0] == 0.0f && expected[0] > 1e-3) ++out.wrong_coverage;
            for (int b = 0; b < 3; ++b) {
                const double e = std::fabs(px[b] - expected[b]);
                out.worst_shade = std::max(out.worst_shade, e);
                if (e > 2e-6) ++out.wrong_shade;
            }
        }
    return out;
}

void expect_exact(const Outcome& o, int min_covered, int min_empty) {
    EXPECT_GE(o.covered, min_covered);
    EXPECT_GE(o.empty, min_empty);
    EXPECT_EQ(o.wrong_coverage, 0);
    EXPECT_EQ(o.wrong_shade, 0) << "worst |Δ| " << o.worst_shade;
    EXPECT_LE(o.skipped, 4);
}

} // namespace

TEST(SphereScale, TinySphereSeenFromNear) {
    // r = 1e-4 at distance 1e-3: half-angle asin(0.1) = 5.74° in a 20° view.
    SphereView v{{0, 0, 1e-3}, {0, 0, 0}, 20, {0, 0, 0}, 1e-4, {5e-4, 5e-4, 1e-3}};
    expect_exact(check(v), 300, 300);
}

TEST(SphereScale, TinySphereSeenFromFar) {
    // r = 1e-4 at distance 1: half-angle 1e-4 rad in a 0.02° (3.5e-4 rad) view.
    SphereView v{{0.3, -0.2, 1}, {0.3, -0.2, 0}, 0.02, {0.3, -0.2, 0}, 1e-4, {1.3, 0.8, 1}};
    expect_exact(check(v), 300, 300);
}

TEST(SphereScale, HugeSphereSeenFromNear) {
    // r = 1e6, camera 10 above its top looking at the horizon-free patch below: the sphere fills
    // the view; N·L against a light 20 above, off to the side.
    SphereView v{{0, 1e6 + 10, 0}, {3, 1e6, 1}, 60, {0, 0, 0}, 1e6, {15, 1e6 + 20, -4}};
    expect_exact(check(v), 2000, 0);
}

TEST(SphereScale, HugeSphereGrazingHorizonSeenFromNear) {
    // The same sphere with the view across its horizon (dip angle acos(r/(r+10)) = 0.26°): the
    // silhouette is a near-tangent case for the double intersection of every pixel.
    SphereView v{{0, 1e6 + 10, 0}, {1e4, 1e6 - 30, 0}, 10, {0, 0, 0}, 1e6, {0, 1e6 + 1e4, 0}};
    expect_exact(check(v), 300, 300);
}

TEST(SphereScale, HugeSphereSeenFromFar) {
    // r = 1e6 at distance 3e6: half-angle asin(1/3) = 19.47° in a 60° view.
    SphereView v{{0, 0, 3e6}, {0, 0, 0}, 60, {0, 0, 0}, 1e6, {2e6, 2e6, 4e6}};
    expect_exact(check(v), 500, 500);
}

TEST(SphereScale, CameraAtTheCentreOfAnOpaqueSphereSeesItsInside) {
    // Light at the camera: every pixel sees the inside wall head-on, N·L = 1 exactly, so every
    // pixel is k_dr·C·I = (0.9, 0.5, 0.25).
    SphereView v{{0, 0, 0}, {0, 0, -1}, 90, {0, 0, 0}, 1, {0, 0, 0}};
    const Outcome o = check(v, 16);
    EXPECT_EQ(o.covered, 256);
    EXPECT_EQ(o.wrong_shade, 0) << o.worst_shade;
}

TEST(SphereScale, CameraOffCentreInsideAnOpaqueSphere) {
    // numerics.md §7 case 2: camera at 0.999 r from the centre, looking at the near and far walls.
    SphereView v{{0.999, 0, 0}, {0, 0.2, 0}, 120, {0, 0, 0}, 1, {0.5, 0.5, 0}};
    const Outcome o = check(v, 32);
    EXPECT_EQ(o.covered, 32 * 32);
    EXPECT_EQ(o.wrong_coverage, 0);
    EXPECT_EQ(o.wrong_shade, 0) << o.worst_shade;
}
