// glint export-pov: the SDL carries exactly what POV-Ray needs (version, gamma, explicit camera
// vectors, finish values, interiors), and warns about the hall terms POV-Ray cannot express.
#include "glint/io/pov_export.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {
bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}
} // namespace

TEST(PovExport, HeaderCameraAndPovrayMaterialsAreExact) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
image: {resolution: [200, 100]}
camera: {position: [0, 0, 5], look_at: [0, 0, 0], fov: 90}
integrator: {max_depth: 7, adc_bailout: 0, ambient: [1, 0.5, 0.25]}
materials:
  g: {type: povray, pigment: [1, 0.5, 0.25], filter: 0.5, ior: 1.5, fade_distance: 2, fade_power: 1001, reflection: 1, fresnel: true}
shapes: [{type: sphere, radius: 1, material: g}]
lights: [{type: point, position: [1, 2, 3], intensity: 2, falloff: pov, fade_distance: 4, fade_power: 2}]
)"));
    EXPECT_TRUE(e.warnings.empty());
    // The render hint asks for OpenEXR, which keeps radiance above 1 (+FN16 clamped it).
    EXPECT_TRUE(has(e.sdl, "// Render: povray +I<this> +W200 +H100 -D -A -GA +FE\n"));
    EXPECT_TRUE(has(e.sdl, "#version 3.7;"));
    EXPECT_TRUE(has(e.sdl, "global_settings { assumed_gamma 1.0 max_trace_level 8 adc_bailout 0 "
                           "ambient_light rgb <1, 0.5, 0.25> }"));
    // fov 90, aspect 2: up = 2 tan(45°), right = aspect · up, no handedness conversion.
    const double up = 2.0 * std::tan(radians(45.0));
    char camera[256];
    std::snprintf(camera, sizeof camera,
                  "camera { perspective location <0, 0, 5> direction <0, 0, -1> right <%.17g, 0, "
                  "0> up <0, %.17g, 0> }",
                  2.0 * up, up);
    EXPECT_TRUE(has(e.sdl, camera)) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "light_source { <1, 2, 3> color rgb <2, 2, 2> fade_distance 4 "
                           "fade_power 2 }"));
    EXPECT_TRUE(has(e.sdl, "filter 0.5 transmit 0"));
    EXPECT_TRUE(has(e.sdl, "reflection { rgb <0, 0, 0>, rgb <1, 1, 1> falloff 1 fresnel on"));
    EXPECT_TRUE(has(e.sdl, "interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color rgb "
                           "<0, 0, 0> }"));
    EXPECT_TRUE(has(e.sdl, "sphere { <0, 0, 0>, 1 texture {"));
}

TEST(PovExport, TransformsInstancesAndMeshes) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
definitions:
  ball: {type: sphere, radius: 0.5}
shapes:
  - {type: instance, of: ball, transform: [{scale: 2}, {translate: [1, 2, 3]}]}
  - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0]}
)"));
    EXPECT_TRUE(has(e.sdl, "#declare D0 = union {"));
    EXPECT_TRUE(has(e.sdl, "object { D0 matrix <2, 0, 0, 0, 2, 0, 0, 0, 2, 1, 2, 3> }"));
    EXPECT_TRUE(has(e.sdl, "triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }"));
    EXPECT_TRUE(has(e.sdl, "inside_vector <0, 0, 1>"));
    EXPECT_TRUE(has(e.sdl, "plane { <0, 1, 0>, -1 texture {"));
}

TEST(PovExport, HallTermsPovRayCannotExpressAreWarnings) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  glass: {type: hall, preset: glass, transmittance: 0.5}
lights: [{type: point, falloff: inverse_square}]
shapes: [{type: sphere, material: glass}]
)"));
    std::string all;
    for (const std::string& w : e.warnings) all += w + "\n";
    EXPECT_TRUE(has(all, "test.yaml:3:10: material \"glass\": transmitted highlights"));
    EXPECT_TRUE(has(all, "Fresnel-weighted transmission is approximated by conserve_energy"));
    EXPECT_TRUE(has(all, "Beer–Lambert on internal reflections is not applied by POV-Ray"));
    EXPECT_TRUE(has(all, "light \"point\": 1/d² falloff has no POV-Ray equivalent"));
    // T^d = exp(d ln 0.5) as fade_power 1001 with fade_distance 1/|ln 0.5| and fade_color 0.
    const double fd = 1.0 / std::log(2.0);
    char expected[128];
    std::snprintf(expected, sizeof expected, "fade_distance %.17g fade_power 1001", fd);
    EXPECT_TRUE(has(e.sdl, expected)) << e.sdl;
}

TEST(PovExport, SubdividedAndNormalMeshesAreSmoothTriangles) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
shapes:
  - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]],
     normals: [[0, 0, 1], [0, 0, 1], [0, 0, 1]]}
  - type: mesh
    vertices: [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]]
    faces: [[0,3,2,1],[4,5,6,7],[0,1,5,4],[2,3,7,6],[1,2,6,5],[0,4,7,3]]
    subdivision: {level: 2}
)"));
    EXPECT_TRUE(has(e.sdl, "smooth_triangle { <0, 0, 0>, <0, 0, 1>, <1, 0, 0>, <0, 0, 1>, "
                           "<0, 1, 0>, <0, 0, 1> }"))
        << e.sdl;
    // The refined cube as glint renders it: 6 · 4 · 4 quads, 192 triangles, plus the one above.
    std::size_t count = 0;
    for (std::size_t at = e.sdl.find("smooth_triangle"); at != std::string::npos;
         at = e.sdl.find("smooth_triangle", at + 1))
        ++count;
    EXPECT_EQ(count, 193u);
}

TEST(PovExport, TexturesStayInWorldSpaceAsGlintRendersThem) {
    // issue 13 item 6: the matrix comes before the texture, so POV-Ray does not move the checker
    // with the shape; a textured definition is a macro that undoes each instance's placement.
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  c: {type: povray, pigment: {type: checker, size: 0.5, color1: 1, color2: 0, transform: [{scale: [2, 1, 1]}]}}
  g: {type: povray, pigment: {type: gradient, direction: [0, 1, 0], wave: triangle, color_map: [[0, 0], [1, {type: checker, color1: 1, color2: 0.5}]]}}
definitions:
  ball: {type: sphere, radius: 0.5, material: c}
shapes:
  - {type: sphere, radius: 1, material: c, transform: [{translate: [1, 2, 3]}]}
  - {type: instance, of: ball, transform: [{translate: [0, 0, 2]}]}
  - {type: plane, material: g}
)"));
    EXPECT_TRUE(has(e.sdl, "pigment { checker rgb <1, 1, 1> filter 0 transmit 0, rgb <0, 0, 0> "
                           "filter 0 transmit 0 scale 0.5 matrix <2, 0, 0, 0, 1, 0, 0, 0, 1, 0, "
                           "0, 0> }"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "sphere { <0, 0, 0>, 1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3> "
                           "texture { M1_c_T }"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "#macro D0(Inverse) union {")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "texture { M1_c_T transform Inverse }")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "object { D0(transform { matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -2> "
                           "}) matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 2> }"))
        << e.sdl;
    // A colour map with a texture entry is a pigment_map; glint's waves and modifiers follow.
    EXPECT_TRUE(has(e.sdl, "gradient <0, 1, 0> pigment_map { [0 rgb <0, 0, 0> filter 0 transmit "
                           "0] [1 checker rgb <1, 1, 1> filter 0 transmit 0, rgb <0.5, 0.5, 0.5>"))
        << e.sdl;
}

TEST(PovExport, FilterTransmitOfThePigmentsPatternGoesIntoItsColours) {
    // POV-Ray keeps filter and transmit in the pigment's colours: a filter_transmit texture of
    // the same pattern (a checker, a colour map at the same positions) is written into them; one
    // of another pattern is a warning (it was never exported before).
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  c: {type: povray, pigment: {type: checker, color1: 1, color2: 0}, filter_transmit: {type: checker, color1: [0, 0.6, 0], color2: [0.5, 0, 0]}}
  g: {type: povray, pigment: {type: gradient, direction: [0, 1, 0], color_map: [[0, 0], [1, 1]]}, filter_transmit: {type: gradient, direction: [0, 1, 0], color_map: [[0, [0.25, 0, 0]], [1, [0, 0.75, 0]]]}}
  x: {type: povray, pigment: {type: checker, color1: 1, color2: 0}, filter_transmit: {type: checker, color1: [0, 0.6, 0], color2: [0.5, 0, 0], transform: [{scale: 2}]}}
shapes:
  - {type: sphere, radius: 1, material: c}
  - {type: sphere, radius: 1, material: g}
  - {type: sphere, radius: 1, material: x}
)"));
    EXPECT_TRUE(has(e.sdl, "pigment { checker rgb <1, 1, 1> filter 0 transmit 0.60000002384185791, "
                           "rgb <0, 0, 0> filter 0.5 transmit 0 scale 1 }"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "color_map { [0 rgb <0, 0, 0> filter 0.25 transmit 0] [1 rgb <1, 1, 1> "
                           "filter 0 transmit 0.75] }"))
        << e.sdl;
    ASSERT_EQ(e.warnings.size(), 1u);
    EXPECT_NE(e.warnings[0].find("material \"x\": filter_transmit is not the pigment's pattern; "
                                 "not exported, written with filter 0 transmit 0"),
              std::string::npos)
        << e.warnings[0];
}

TEST(PovExport, SolidsAreWrittenAsPovRayShapes) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
definitions:
  ring: {type: torus, major_radius: 2, minor_radius: 0.5, transform: [{scale: [1, 2, 1]}]}
shapes:
  - {type: box, corner1: [1, 0, 1], corner2: [-1, 2, 0]}
  - {type: cylinder, base: [0, 0, 0], cap: [0, 3, 0], radius: 0.5, open: true}
  - {type: cone, base: [0, 0, 0], base_radius: 1, cap: [0, 1, 0], cap_radius: 0}
  - {type: disc, center: [0, 1, 0], normal: [0, 2, 0], radius: 2, hole_radius: 0.5}
  - {type: disc, center: [0, 1, 0], normal: [1, 0, 0], radius: 2}
  - {type: torus, major_radius: 1, minor_radius: 0.25, transform: [{translate: [0, 1, 0]}]}
  - {type: instance, of: ring}
)"));
    EXPECT_TRUE(has(e.sdl, "box { <-1, 0, 0>, <1, 2, 1> texture {")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "cylinder { <0, 0, 0>, <0, 3, 0>, 0.5 open texture {"));
    EXPECT_TRUE(has(e.sdl, "cone { <0, 0, 0>, 1, <0, 1, 0>, 0 texture {"));
    EXPECT_TRUE(has(e.sdl, "disc { <0, 1, 0>, <0, 1, 0>, 2, 0.5 texture {")); // normal unit
    EXPECT_TRUE(has(e.sdl, "disc { <0, 1, 0>, <1, 0, 0>, 2 texture {"));
    // The matrix before the texture, as for every shape (issue 13 item 6).
    EXPECT_TRUE(has(e.sdl, "torus { 1, 0.25 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0> texture {"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "torus { 2, 0.5 matrix <1, 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0> texture {"))
        << e.sdl;
}

TEST(PovExport, QuadricsAndPolysAreWrittenWithPovRaysCoefficients) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
shapes:
  - {type: quadric, coefficients: [1, 2, 3, 4, 5, 6, 7, 8, 9, -10]}
  - {type: poly, order: 3, coefficients: [1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0.5], transform: [{translate: [0, 1, 0]}]}
)"));
    EXPECT_TRUE(has(e.sdl, "quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 texture {")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "poly { 3, <1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, "
                           "0.5> matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0> texture {"))
        << e.sdl;
}

TEST(PovExport, NormalsAreWrittenAsPovRayNormals) {
    // issue 13 item 4: a material's normal is POV-Ray's normal { PATTERN Amount modifiers },
    // placed by its own transform like a pigment; glint's noise normals are warned about.
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  w: {type: povray, normal: {type: ripples, amount: 0.6, frequency: 2, phase: 0.1, transform: [{scale: 2}]}}
  m: {type: hall, normal: {type: marble, amount: 0.3, wave: sine, accuracy: 0.01}}
  b: {type: povray, normal: {type: bumps, amount: 0.4}}
shapes:
  - {type: sphere, radius: 1, material: w}
  - {type: sphere, radius: 1, material: m}
  - {type: sphere, radius: 1, material: b}
)"));
    EXPECT_TRUE(has(e.sdl, "normal { ripples 0.59999999999999998 frequency 2 phase "
                           "0.10000000000000001 matrix <2, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0> }"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "normal { marble 0.29999999999999999 sine_wave accuracy 0.01 "
                           "frequency 1 phase 0 }"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "normal { bumps 0.40000000000000002 frequency 1 phase 0 }")) << e.sdl;
    ASSERT_EQ(e.warnings.size(), 1u);
    EXPECT_TRUE(has(e.warnings[0], "material \"b\" normal: normal \"bumps\" is glint's own "
                                   "formula or noise"))
        << e.warnings[0];
}

TEST(PovExport, ClosedPatternsAreWrittenBackByName) {
    // planar, spherical, cylindrical and boxed (issue 13): pigment and normal, no warning (they
    // are POV-Ray's own formulas, not glint's noise).
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  p: {type: povray, pigment: {type: planar, wave: triangle, color_map: [[0, 0], [1, 1]]}}
  s: {type: povray, pigment: {type: spherical, frequency: 2, color_map: [[0, 0], [1, 1]]}}
  c: {type: povray, pigment: {type: cylindrical, phase: 0.5, color_map: [[0, 0], [1, 1]]}}
  b: {type: povray, pigment: {type: boxed, color_map: [[0, 0], [1, 1]]}, normal: {type: boxed, amount: 0.5}}
shapes:
  - {type: sphere, radius: 1, material: p}
  - {type: sphere, radius: 1, material: s}
  - {type: sphere, radius: 1, material: c}
  - {type: sphere, radius: 1, material: b}
)"));
    const std::string map = " color_map { [0 rgb <0, 0, 0> filter 0 transmit 0] [1 rgb <1, 1, 1> "
                            "filter 0 transmit 0] } ";
    EXPECT_TRUE(has(e.sdl, "planar" + map + "triangle_wave frequency 1 phase 0")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "spherical" + map + "ramp_wave frequency 2 phase 0")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "cylindrical" + map + "ramp_wave frequency 1 phase 0.5")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "boxed" + map + "ramp_wave frequency 1 phase 0")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "normal { boxed 0.5 ramp_wave accuracy 0.02 frequency 1 phase 0 }"))
        << e.sdl;
    EXPECT_TRUE(e.warnings.empty()) << e.warnings[0];
}
