// Mesh shading attributes (per-vertex normals and uvs) from the scene file to the pixel, against
// closed-form values: Phong-interpolated normals in the diffuse term, uv-mapped checker edges,
// and normals under shape and instance transforms (inverse transpose).
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;
using glint::test::make_ray;

namespace {

// The square [-1, 1]² in z = 0 as two triangles, seen from +z by an orthographic camera whose
// 32×32 pixels cover it exactly.
const char* k_quad_vertices = "vertices: [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], "
                              "triangles: [[0, 1, 2], [0, 2, 3]]";

std::string quad_scene(const std::string& extra_keys, const std::string& material) {
    return std::string("glint: 1\nimage: {resolution: [32, 32]}\n"
                       "camera: {type: orthographic, height: 2, position: [0, 0, 5], "
                       "look_at: [0, 0, 0]}\n"
                       "materials: {m: ") +
           material +
           "}\n"
           "shapes: [{type: mesh, material: m, " +
           k_quad_vertices + extra_keys +
           "}]\n"
           "lights: [{type: directional, direction: [-0.6, 0, -0.8], intensity: 2}]\n";
}

// Pixel column c of 32 covers x in [-1 + c/16, -1 + (c+1)/16]; its centre:
double pixel_x(int c) {
    return -1.0 + (c + 0.5) / 16.0;
}
double pixel_y(int r) {
    return 1.0 - (r + 0.5) / 16.0;
}

} // namespace

TEST(MeshAttributes, TiltedNormalsGiveTheInterpolatedDiffuseShade) {
    // Normals tilted by ±s along x at the left and right edges: on both triangles the
    // barycentric interpolation is the same affine function of x, n(x) = n_l (1 − x)/2 +
    // n_r (1 + x)/2, so the Lambert term k_dr·C·I·(n̂·L) is known in closed form per column.
    const double s = 0.5;
    const std::string normals = ", normals: [[-0.5, 0, 1], [0.5, 0, 1], [0.5, 0, 1], [-0.5, 0, 1]]";
    const Film f = test::render_film(quad_scene(normals, "{type: hall, diffuse: 0.5, color: 1}"));
    const Film flat = test::render_film(quad_scene("", "{type: hall, diffuse: 0.5, color: 1}"));
    const Vec3d l(0.6, 0.0, 0.8); // towards the light
    const Vec3d nl = Vec3d(-s, 0, 1).normalized(), nr = Vec3d(s, 0, 1).normalized();
    for (int r = 1; r < 32; r += 3)
        for (int c = 0; c < 32; ++c) {
            const double x = pixel_x(c);
            const Vec3d n = (nl * (1.0 - x) / 2.0 + nr * (1.0 + x) / 2.0).normalized();
            const double expected = 0.5 * 2.0 * n.dot(l);
            EXPECT_NEAR(f.pixel(c, r)[0], expected, 2e-6) << c << "," << r;
            // Without normals the geometric normal (0, 0, 1) shades: 0.5 · 2 · 0.8.
            EXPECT_NEAR(flat.pixel(c, r)[0], 0.8, 2e-6) << c << "," << r;
        }
    // The shade really varies across the quad (≈ 0.61 at the left, ≈ 0.97 at the right).
    EXPECT_GT(f.pixel(31, 16)[0] - f.pixel(0, 16)[0], 0.3f);
}

TEST(MeshAttributes, NormalsFacingAwayAreTurnedToTheViewedSide) {
    // The same normals written pointing into −z (against the winding, towards the back): shading
    // turns them to the side the camera sees, so the image is unchanged.
    const std::string front = ", normals: [[-0.5, 0, 1], [0.5, 0, 1], [0.5, 0, 1], [-0.5, 0, 1]]";
    const std::string back =
        ", normals: [[0.5, 0, -1], [-0.5, 0, -1], [-0.5, 0, -1], [0.5, 0, -1]]";
    const Film a = test::render_film(quad_scene(front, "{type: hall, diffuse: 0.5, color: 1}"));
    const Film b = test::render_film(quad_scene(back, "{type: hall, diffuse: 0.5, color: 1}"));
    for (int c = 0; c < 32; ++c) EXPECT_NEAR(a.pixel(c, 7)[0], b.pixel(c, 7)[0], 1e-6) << c;
}

TEST(MeshAttributes, UvMappedCheckerEdgesLandWhereTheUvsSay) {
    // u runs 0..4 across x and v 0..3 up y: checker cells of size 1 in uv are quarter-wide
    // columns and third-high rows of the quad. The light at L = (0.6, 0, 0.8) on the flat quad:
    // pixel = k_dr · C · I · (N·L) = 0.5 · C · 2 · 0.8.
    const std::string uvs = ", uvs: [[0, 0], [4, 0], [4, 3], [0, 3]]";
    const Film f = test::render_film(
        quad_scene(uvs, "{type: hall, diffuse: 0.5, color: {type: checker, mapping: uv, color1: 1, "
                        "color2: 0.25, filter: point}}"));
    int odd = 0;
    for (int r = 0; r < 32; ++r)
        for (int c = 0; c < 32; ++c) {
            const double u = (pixel_x(c) + 1.0) * 2.0, v = (pixel_y(r) + 1.0) * 1.5;
            // Pixel centres sit 1/32 of a cell or more from every edge; no tolerance needed.
            const long long cell = static_cast<long long>(std::floor(u) + std::floor(v));
            const double color = (cell & 1) ? 0.25 : 1.0;
            odd += (cell & 1) ? 1 : 0;
            EXPECT_NEAR(f.pixel(c, r)[0], 0.8 * color, 2e-6) << c << "," << r;
        }
    EXPECT_GT(odd, 400); // both colours appear, in comparable amounts
    EXPECT_LT(odd, 624);
}

TEST(MeshAttributes, HitCarriesInterpolatedUvAndBarycentricsWithoutUvs) {
    auto with =
        test::render_scene(quad_scene(", uvs: [[0, 0], [4, 0], [4, 3], [0, 3]]", "{type: hall}"));
    auto without = test::render_scene(quad_scene("", "{type: hall}"));
    RayCounters counters;
    // Render space is world minus the camera position (0, 0, 5).
    const Ray down = make_ray({0.25f, -0.5f, 0.0f}, {0, 0, -1});
    const Hit a = with->accel->intersect(down, counters);
    ASSERT_TRUE(a.valid());
    EXPECT_NEAR(a.u, (0.25 + 1.0) * 2.0, 1e-6);
    EXPECT_NEAR(a.v, (-0.5 + 1.0) * 1.5, 1e-6);
    const Hit b = without->accel->intersect(down, counters);
    ASSERT_TRUE(b.valid());
    // Triangle 0 = (v0, v1, v2): p = v0 + u (v1 − v0) + v (v2 − v0) gives u = 0.75, v = 0.25.
    EXPECT_EQ(b.primitive.prim, 0u);
    EXPECT_NEAR(b.u, 0.375, 1e-6);
    EXPECT_NEAR(b.v, 0.25, 1e-6);
    // No normals: the shading normal is the geometric one.
    EXPECT_NEAR(b.shading_normal.z, 1.0f, 1e-7f);
}

namespace {

// A mesh with one normal n = (1, 0, 1)/√2 at every vertex, scaled by (2, 1, 1): the shading
// normal becomes the inverse transpose, (1/2, 0, 1) normalised, not the scaled (2, 0, 1).
const char* k_tilted_mesh = "{type: mesh, vertices: [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "
                            "triangles: [[0, 1, 2]], "
                            "normals: [[1, 0, 1], [1, 0, 1], [1, 0, 1]]";

void expect_inverse_transpose(const RenderScene& scene) {
    RayCounters counters;
    const Hit h = scene.accel->intersect(make_ray({0.1f, 0.0f, 0.0f}, {0, 0, -1}), counters);
    ASSERT_TRUE(h.valid());
    const Vec3d expected = Vec3d(0.5, 0.0, 1.0).normalized();
    EXPECT_NEAR(h.shading_normal.x, expected.x, 1e-6);
    EXPECT_NEAR(h.shading_normal.y, 0.0, 1e-6);
    EXPECT_NEAR(h.shading_normal.z, expected.z, 1e-6);
    EXPECT_NEAR(h.geometric_normal.z, 1.0, 1e-6);
}

} // namespace

TEST(MeshAttributes, NormalsUseTheInverseTransposeOfAShapeTransform) {
    auto s = test::render_scene(std::string("glint: 1\ncamera: {position: [0, 0, 5], look_at: "
                                            "[0, 0, 0]}\nshapes:\n  - ") +
                                k_tilted_mesh + ", transform: [{scale: [2, 1, 1]}]}\n");
    expect_inverse_transpose(*s);
}

TEST(MeshAttributes, NormalsUseTheInverseTransposeOfAnInstanceTransform) {
    auto s = test::render_scene(std::string("glint: 1\ncamera: {position: [0, 0, 5], look_at: "
                                            "[0, 0, 0]}\ndefinitions: {tri: ") +
                                k_tilted_mesh +
                                "}}\nshapes:\n  - {type: instance, of: tri, transform: "
                                "[{scale: [2, 1, 1]}]}\n");
    EXPECT_EQ(s->accel != nullptr, true);
    expect_inverse_transpose(*s);
}
