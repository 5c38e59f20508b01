// Ray differentials (Igehy, "Tracing Ray Differentials", SIGGRAPH 1999; src/render/
// ray_differential.cpp) and the checker's box filter against closed forms: the footprint of a
// pinhole camera's pixel on a plane facing it at distance d is d·2·tan(fov/2)/height (in uv, over
// the texture's scale), a plane mirror keeps the footprint of the straight ray over the whole
// path length, and a box filter over a checker gives the fraction of each colour it covers.
#include "glint/render/camera.h"
#include "glint/render/ray_differential.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

void expect_vec(const Vec3d& v, double x, double y, double z, double tol) {
    EXPECT_NEAR(v.x, x, tol);
    EXPECT_NEAR(v.y, y, tol);
    EXPECT_NEAR(v.z, z, tol);
}

// A 40×30 pinhole camera at the origin looking down −z with a 60° vertical field of view, and
// a plane z = −d whose material filters a uv checker of cell `size` (so hits carry ∂p/∂u).
std::string plane_scene(double d, double size) {
    return "glint: 1\nimage: {resolution: [40, 30]}\n"
           "camera: {position: [0, 0, 0], look_at: [0, 0, -1], fov: 60}\n"
           "materials: {m: {type: hall, color: {type: checker, mapping: uv, size: " +
           std::to_string(size) +
           "}}}\n"
           "shapes: [{type: plane, point: [0, 0, " +
           std::to_string(-d) + "], normal: [0, 0, 1], material: m}]\n";
}

} // namespace

TEST(RayDifferential, PinholeOnFacingPlane) {
    const double d = 3.0;
    auto rs = test::render_scene(plane_scene(d, 0.5));
    ASSERT_TRUE(rs->uses_differentials);
    const double footprint = d * 2.0 * std::tan(radians(30.0)) / 30.0; // world units per pixel
    // A plane parallel to the view plane: the footprint is the same at every pixel.
    for (const auto& [px, py] : {std::pair{20.5, 15.5}, std::pair{3.5, 27.5}}) {
        Ray ray = rs->camera->generate(px, py);
        const RayDifferential rd = rs->camera->differential(px, py, 1.0);
        RayCounters counters;
        const Hit hit = rs->accel->intersect(ray, counters);
        ASSERT_TRUE(hit.valid());
        const Vec3d dir = ray.precise_direction.normalized();
        const SurfaceDifferential at =
            transfer(rd, dir, double(hit.t), to_double(hit.geometric_normal));
        // Image x is world +x; image y (rows, downwards) is world −y.
        expect_vec(at.dpdx, footprint, 0.0, 0.0, 1e-6 * footprint);
        expect_vec(at.dpdy, 0.0, -footprint, 0.0, 1e-6 * footprint);
        // The plane's uv are its coordinates along x and y (n × x): du/dx is the footprint in
        // uv units, and the checker's cells are that over its size.
        const UvDifferential uv = uv_differential(at, to_double(hit.dpdu), to_double(hit.dpdv));
        EXPECT_NEAR(uv.dudx, footprint, 1e-6 * footprint);
        EXPECT_NEAR(uv.dvdy, -footprint, 1e-6 * footprint);
        EXPECT_NEAR(uv.dvdx, 0.0, 1e-9);
        EXPECT_NEAR(uv.dudy, 0.0, 1e-9);
    }
}

TEST(RayDifferential, NoDifferentialsWithoutFilteredTextures) {
    // The same scene with the checker point-sampled: the renderer computes none.
    std::string yaml = plane_scene(3.0, 0.5);
    yaml.replace(yaml.find("size:"), 5, "filter: point, size:");
    auto rs = test::render_scene(yaml);
    EXPECT_FALSE(rs->uses_differentials);
    Ray ray = rs->camera->generate(20.5, 15.5);
    RayCounters counters;
    const Hit hit = rs->accel->intersect(ray, counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_EQ(hit.dpdu, Vec3f(0.0f));
}

TEST(RayDifferential, PlaneMirrorKeepsTheFootprintOverThePathLength) {
    // The centre ray of a camera looking down −z meets a 45° mirror at distance a and goes up
    // (+y) to a ceiling at height b: the footprint there is the straight ray's at distance a + b.
    CameraDesc desc;
    desc.fov_degrees = 60.0;
    const int w = 40, h = 30;
    const Camera cam(desc, w, h, Vec3d(0.0));
    const RayDifferential rd = cam.differential(w / 2.0, h / 2.0, 1.0);
    const double step = 2.0 * std::tan(radians(30.0)) / h; // radians per pixel at the centre
    expect_vec(rd.dddx, step, 0.0, 0.0, 1e-15);
    expect_vec(rd.dddy, 0.0, -step, 0.0, 1e-15);

    const double a = 2.0, b = 5.0;
    const Vec3d d(0.0, 0.0, -1.0);
    const Vec3d mirror_n = Vec3d(0.0, 1.0, 1.0).normalized(); // facing the camera
    const SurfaceDifferential on_mirror = transfer(rd, d, a, mirror_n);
    const Vec3d r = d - mirror_n * (2.0 * d.dot(mirror_n));
    expect_vec(r, 0.0, 1.0, 0.0, 1e-15);
    const RayDifferential reflected = reflect(on_mirror, rd, d, mirror_n, Vec3d(0.0), Vec3d(0.0));
    // scattered() recognises the same mirror from the two directions alone.
    const RayDifferential guessed = scattered(on_mirror, rd, d, r, mirror_n, 1.0);
    expect_vec(guessed.dddx, reflected.dddx.x, reflected.dddx.y, reflected.dddx.z, 1e-15);
    expect_vec(guessed.dddy, reflected.dddy.x, reflected.dddy.y, reflected.dddy.z, 1e-15);

    const SurfaceDifferential on_ceiling = transfer(reflected, r, b, Vec3d(0.0, -1.0, 0.0));
    const double footprint = (a + b) * step;
    EXPECT_NEAR(on_ceiling.dpdx.length(), footprint, 1e-12);
    EXPECT_NEAR(on_ceiling.dpdy.length(), footprint, 1e-12);
    // The mirror image: image x stays world x; image y, down (−y) before the mirror, is +z.
    expect_vec(on_ceiling.dpdx, footprint, 0.0, 0.0, 1e-12);
    expect_vec(on_ceiling.dpdy, 0.0, 0.0, footprint, 1e-12);
}

TEST(RayDifferential, RefractionAtNormalIncidenceScalesByEta) {
    // Straight through a flat interface at normal incidence, T = D and dT = η·dD − dμ·N with
    // dμ·N along the normal only (zero here, dD ⊥ N): the spread angle shrinks by η (Snell for
    // small angles, sin θt = η sin θi).
    RayDifferential rd;
    rd.dodx = rd.dody = Vec3d(0.0);
    rd.dddx = Vec3d(0.01, 0.0, 0.0);
    rd.dddy = Vec3d(0.0, 0.01, 0.0);
    const Vec3d d(0.0, 0.0, -1.0), n(0.0, 0.0, 1.0);
    const SurfaceDifferential at = transfer(rd, d, 2.0, n);
    const RayDifferential t = refract(at, rd, d, d, n, 1.0 / 1.5, Vec3d(0.0), Vec3d(0.0));
    expect_vec(t.dddx, 0.01 / 1.5, 0.0, 0.0, 1e-15);
    expect_vec(t.dddy, 0.0, 0.01 / 1.5, 0.0, 1e-15);
    expect_vec(t.dodx, 0.02, 0.0, 0.0, 1e-15);
    // Away from normal incidence scattered() finds η from the tangential components: 30° in,
    // sin θt = sin 30° / 1.5.
    const double si = 0.5, ci = std::sqrt(0.75), st = si / 1.5, ct = std::sqrt(1.0 - st * st);
    const Vec3d din(si, 0.0, -ci), dout(st, 0.0, -ct);
    RayDifferential turning = rd; // the direction turning in the plane of incidence, ⊥ din
    turning.dddx = Vec3d(ci, 0.0, si) * 0.01;
    const RayDifferential known =
        refract(at, turning, din, dout, n, 1.0 / 1.5, Vec3d(0.0), Vec3d(0.0));
    const RayDifferential found = scattered(at, turning, din, dout, n, 1.0);
    expect_vec(found.dddx, known.dddx.x, known.dddx.y, known.dddx.z, 1e-14);
    // In the plane of incidence the angle's derivative is dθt/dθi = η·cos θi / cos θt.
    EXPECT_NEAR(known.dddx.length(), 0.01 * (ci / 1.5) / ct, 1e-12);
}

namespace {

TexturePtr checker(const std::string& params) {
    const SceneDesc s = test::scene_desc("glint: 1\nmaterials: {m: {type: hall, color: {type: "
                                         "checker, color1: [1, 1, 1], color2: [0, 0, 0], " +
                                         params + "}}}\n");
    const auto& desc = std::get<TextureDescPtr>(s.materials.at(1).params.value("color"));
    return TexturePtr(test::builtin_registry()
                          .find(PluginKind::texture, desc->type)
                          ->make_texture(desc->params, CreateContext{}));
}

} // namespace

TEST(CheckerFilter, BoxOverManyCellsIsTheMean) {
    const TexturePtr uv = checker("mapping: uv, size: 0.5");
    TextureContext c;
    c.u = 0.3f;
    c.v = 0.1f;
    EXPECT_FLOAT_EQ(uv->eval(c)[0], 1.0f); // point: cell (0, 0), even
    // A footprint 200 cells wide (the box is ±½ the pixel step): |W(x)| ≤ 1, so the mean is
    // within 1/200 of 1/2.
    c.dudx = 100.0f;
    c.dvdy = 100.0f;
    EXPECT_NEAR(uv->eval(c)[0], 0.5f, 1.0 / 200.0);
    // Half the box on each side of the edge u = 0.5 (cell size 0.5; the box is u ± 0.1,
    // v ± 0.05), well inside in v: half.
    c.u = 0.5f;
    c.v = 0.25f;
    c.dudx = 0.2f;
    c.dvdy = 0.1f;
    EXPECT_NEAR(uv->eval(c)[0], 0.5f, 1e-6);
    // A quarter of the box past the edge: the triangle wave is linear there, 3/4 · 1 + 1/4 · 0.
    c.u = 0.45f;
    EXPECT_NEAR(uv->eval(c)[0], 0.75f, 1e-6);
    // Inside one cell: that cell's colour.
    c.u = 0.25f;
    EXPECT_NEAR(uv->eval(c)[0], 1.0f, 1e-6);
    EXPECT_TRUE(uv->uses_differentials());
    EXPECT_FALSE(checker("mapping: uv, filter: point")->uses_differentials());
}

TEST(CheckerFilter, SolidBoxIsTheProductOfTheAxes) {
    const TexturePtr solid = checker("size: 1");
    TextureContext c;
    c.position = Vec3d(1.0, 0.5, 0.5); // on the face x = 1, inside in y and z
    c.dpdx = Vec3d(0.4, 0.0, 0.0);     // the box: x ∈ [0.8, 1.2]
    EXPECT_NEAR(solid->eval(c)[0], 0.5f, 1e-6);
    // Straddling the edge x = 1 and y = 1 by a quarter each: means m_x = m_y = 1/2 of the
    // square wave, so the mean of the product is 1/4 and the even cells cover 5/8.
    c.position = Vec3d(0.9, 0.9, 0.5);
    c.dpdx = Vec3d(0.4, 0.0, 0.0); // x ∈ [0.7, 1.1]
    c.dpdy = Vec3d(0.0, 0.4, 0.0); // y ∈ [0.7, 1.1]
    EXPECT_NEAR(solid->eval(c)[0], 0.625f, 1e-6);
}
