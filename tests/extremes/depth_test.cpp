// Recursion at its extremes (numerics.md §4, §7 cases 22–23): depth 0 and 1, a mirror box at
// the depth cap with and without the adaptive cut-off, and a depth beyond the cap. The whitted
// integrator recurses (plugins/integrator/whitted.cpp trace()); its depth is capped at 256 by
// the parameter schema, so recursion is bounded whatever the scene says.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

// Orthographic camera at z = 0 between two facing mirrors at z = −1 and z = +1, 4×4 pixels.
// Each mirror has an ambient term a = k_dr·C·I_a and a constant mirror reflectance ρ: a ray
// hitting at depths 0..D collects L = a·Σ_{k=0}^{D} ρ^k (mirror rays leave hits at depth < D).
std::string mirror_box(double rho, int depth, const std::string& bailout) {
    return "glint: 1\nimage: {resolution: [4, 4]}\n"
           "camera: {type: orthographic, height: 1, position: [0, 0, 0], look_at: [0, 0, -1]}\n"
           "materials: {m: {type: hall, color: 1, diffuse: 0.001, specular: 1, fresnel: "
           "constant, reflectance: " +
           num(rho) +
           "}}\n"
           "shapes:\n"
           "  - {type: plane, point: [0, 0, -1], normal: [0, 0, 1], material: m}\n"
           "  - {type: plane, point: [0, 0, 1], normal: [0, 0, -1], material: m}\n"
           "integrator: {type: whitted, ambient: 1, max_depth: " +
           std::to_string(depth) + bailout + "}\n";
}

double series(double rho, int last) {
    double sum = 0.0;
    for (int k = 0; k <= last; ++k) sum += 0.001 * std::pow(rho, k);
    return sum;
}

} // namespace

TEST(Depth, ZeroIsLocalShadingOnly) {
    // A mirror under background 1: depth 0 traces no secondary rays, so only the ambient term.
    const RenderResult r = render_yaml(mirror_box(0.5, 0, ""));
    EXPECT_EQ(r.stats.rays.secondary, 0u);
    EXPECT_EQ(r.stats.rays.camera, 16u);
    test::expect_color(r.film.pixel(1, 2), 0.001, 0.001, 0.001, 1e-9);
}

TEST(Depth, OneTracesExactlyOneMirrorRayPerPixel) {
    const RenderResult r = render_yaml(mirror_box(0.5, 1, ""));
    EXPECT_EQ(r.stats.rays.secondary, 16u);
    const double expected = 0.001 * (1 + 0.5);
    test::expect_color(r.film.pixel(1, 2), expected, expected, expected, 1e-9);
}

TEST(Depth, MirrorBoxAtTheCapIsTheGeometricSeries) {
    // ρ = 0.9, D = 256, no cut-off: L = a(1 − ρ^257)/(1 − ρ); exactly 256 mirror rays a pixel.
    const RenderResult r = render_yaml(mirror_box(0.9, 256, ", adc_bailout: 0"));
    const double expected = 0.001 * (1.0 - std::pow(0.9, 257)) / (1.0 - 0.9);
    EXPECT_NEAR(expected, series(0.9, 256), 1e-15);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            test::expect_color(r.film.pixel(x, y), expected, expected, expected, 1e-6);
    EXPECT_EQ(r.stats.rays.secondary, 16u * 256u);
}

TEST(Depth, PerfectMirrorBoxStopsAtTheCap) {
    // ρ = 1 keeps the weight at 1, so the cut-off never fires (numerics.md §4): the depth cap
    // alone ends the recursion, L = a·(D + 1) = 0.257, after exactly 256 mirror rays a pixel.
    const RenderResult r = render_yaml(mirror_box(1.0, 256, ""));
    test::expect_color(r.film.pixel(3, 0), 0.257, 0.257, 0.257, 1e-6);
    EXPECT_EQ(r.stats.rays.secondary, 16u * 256u);
}

TEST(Depth, MirrorBoxWithTheCutOffStopsWhereTheWeightFallsBelowIt) {
    // Hall & Greenberg's adaptive depth with POV-Ray's default 1/255: the k-th mirror ray has
    // weight 0.9^k and is traced while 0.9^k > 1/255, i.e. k ≤ ⌊ln 255 / ln(1/0.9)⌋ = 52.
    const int last = static_cast<int>(std::floor(std::log(255.0) / std::log(1.0 / 0.9)));
    ASSERT_EQ(last, 52);
    const RenderResult r = render_yaml(mirror_box(0.9, 256, ""));
    const double expected = series(0.9, last);
    test::expect_color(r.film.pixel(0, 0), expected, expected, expected, 1e-6);
    EXPECT_EQ(r.stats.rays.secondary, 16u * 52u);
}

TEST(Depth, ThousandIsRejectedWithTheRange) {
    EXPECT_EQ(scene_errors("glint: 1\nintegrator: {type: whitted, max_depth: 1000}\n"),
              std::vector<std::string>{"test.yaml:2:40: error: integrator key \"max_depth\": out "
                                       "of range (expected an integer in [0, 256], got 1000)"});
}

namespace {

// `n` parallel `povray` planes of ior 1, fully transmitting (transmit 1, no diffuse/ambient),
// 0.01 apart in front of background 1: POV-Ray continues an ior-1 ray straight on without
// using up depth, so each plane costs one recursion level but no depth.
std::string povray_stack(int n) {
    std::string yaml = "glint: 1\nimage: {resolution: [2, 2]}\n"
                       "camera: {type: orthographic, height: 1, position: [0, 0, 1], look_at: "
                       "[0, 0, 0]}\nbackground: 1\n"
                       "materials: {p: {type: povray, pigment: 1, transmit: 1, diffuse: 0, "
                       "ambient: 0}}\nshapes:\n";
    for (int i = 0; i < n; ++i)
        yaml += "  - {type: plane, point: [0, 0, " + num(-0.01 * i) +
                "], normal: [0, 0, 1], material: p}\n";
    return yaml;
}

} // namespace

TEST(Depth, PovrayIorOneContinuationsAreBoundedWithoutUsingDepth) {
    // 300 planes: all crossed (300 continuations, more than max_depth 5), the background shows.
    const RenderResult through = render_yaml(povray_stack(300));
    test::expect_color(through.film.pixel(0, 0), 1, 1, 1, 0);
    EXPECT_EQ(through.stats.rays.secondary, 4u * 300u);
    // 5000 planes used to overflow a render thread's stack (SIGSEGV). The recursion now stops
    // after 512 continuations along one chain, and the rest is black, as POV-Ray's own limits.
    const RenderResult deep = render_yaml(povray_stack(5000));
    test::expect_color(deep.film.pixel(1, 1), 0, 0, 0, 0);
    EXPECT_EQ(deep.stats.rays.secondary, 4u * 512u);
}
