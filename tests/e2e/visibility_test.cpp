// Visibility (docs/scene-format.md "Visibility"): shapes hidden from camera, reflection or
// shadow rays, on analytic shapes, meshes, csg and instances; and an instance's material
// filling its definition's unmaterialled shapes. Expected values are closed forms of the
// light and materials involved, not glint's own output.
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

// A white matte plane z = 0 under a point light at (0, 0, 4) of intensity 1 without falloff,
// seen from above by a 33×33 orthographic camera over [−1, 1]²: an unshadowed pixel at
// (x, y) is N·L = 4/√(x² + y² + 16) (hall, colour 1, no ambient). Pixel (c, r) looks at
// x = (c + 0.5)/16.5 − 1, y = 1 − (r + 0.5)/16.5.
std::string shadow_scene(const std::string& blocker) {
    return "glint: 1\nimage: {resolution: [33, 33]}\n"
           "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "materials: {white: {type: hall, color: 1}}\n"
           "shapes:\n  - {type: plane, normal: [0, 0, 1], material: white}\n"
           "  - " +
           blocker + "\nlights:\n  - {type: point, position: [0, 0, 4]}\n";
}

double lit(int c, int r) {
    const double x = (c + 0.5) / 16.5 - 1.0, y = 1.0 - (r + 0.5) / 16.5;
    return 4.0 / std::sqrt(x * x + y * y + 16.0);
}

// A sphere of radius 0.5 at height 2 shadows the disc r < 4·tan(asin(1/4)) = 1.033 of the plane
// and covers r < 0.5 of the picture. Pixel (16, 16) is the centre; (16, 28) lies at r = 0.758:
// in the shadow, outside the sphere's silhouette; (0, 0) at r = 1.37 is lit in every case.
constexpr const char* k_sphere = "{type: sphere, center: [0, 0, 2], radius: 0.5, material: white";

} // namespace

TEST(Visibility, ShadowsFalseCastsNoShadowButIsSeen) {
    const Film shadowed = test::render_film(shadow_scene(std::string(k_sphere) + "}"));
    const Film unshadowed =
        test::render_film(shadow_scene(std::string(k_sphere) + ", visibility: {shadows: false}}"));
    EXPECT_EQ(shadowed.pixel(16, 28)[0], 0.0f); // the control: the sphere does shadow
    EXPECT_NEAR(unshadowed.pixel(16, 28)[0], lit(16, 28), 2e-6);
    // The sphere's top, seen head-on, lit straight from above: N·L = 1.
    EXPECT_NEAR(unshadowed.pixel(16, 16)[0], 1.0, 2e-6);
    EXPECT_NEAR(unshadowed.pixel(0, 0)[0], lit(0, 0), 2e-6);
}

TEST(Visibility, CameraFalseIsUnseenButStillCastsItsShadow) {
    const Film f =
        test::render_film(shadow_scene(std::string(k_sphere) + ", visibility: {camera: false}}"));
    EXPECT_EQ(f.pixel(16, 16)[0], 0.0f); // the plane in the shadow, not the lit sphere top
    EXPECT_EQ(f.pixel(16, 28)[0], 0.0f);
    EXPECT_NEAR(f.pixel(0, 0)[0], lit(0, 0), 2e-6);
}

TEST(Visibility, MeshesFollowTheSameRulesThroughTheirMasks) {
    // A square polygon (an Embree triangle mesh) at height 2, |x|, |y| ≤ 0.5: its shadow is the
    // square |x|, |y| ≤ 1 on the plane; pixel (16, 28) at y = −0.758 lies in it.
    const std::string square =
        "{type: polygon, material: white, vertices: [[-0.5, -0.5, 2], [0.5, -0.5, 2], "
        "[0.5, 0.5, 2], [-0.5, 0.5, 2]]";
    const Film casts = test::render_film(shadow_scene(square + "}"));
    const Film no_shadow =
        test::render_film(shadow_scene(square + ", visibility: {shadows: false}}"));
    const Film unseen = test::render_film(shadow_scene(square + ", visibility: {camera: false}}"));
    EXPECT_EQ(casts.pixel(16, 28)[0], 0.0f);
    EXPECT_NEAR(no_shadow.pixel(16, 28)[0], lit(16, 28), 2e-6);
    EXPECT_NEAR(no_shadow.pixel(16, 16)[0], 1.0, 2e-6); // its face, lit head-on
    EXPECT_EQ(unseen.pixel(16, 16)[0], 0.0f);           // the shadowed plane below it
    EXPECT_EQ(unseen.pixel(16, 28)[0], 0.0f);
}

TEST(Visibility, InstancesAddTheirsToTheDefinitionsShapes) {
    const std::string scene =
        "glint: 1\nimage: {resolution: [33, 33]}\n"
        "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "materials: {white: {type: hall, color: 1}}\n"
        "definitions: {ball: {type: sphere, radius: 0.5, material: white}}\n"
        "shapes:\n  - {type: plane, normal: [0, 0, 1], material: white}\n"
        "  - {type: instance, of: ball, transform: [{translate: [0, 0, 2]}], VIS}\n"
        "lights:\n  - {type: point, position: [0, 0, 4]}\n";
    auto with = [&](const std::string& vis) {
        std::string s = scene;
        s.replace(s.find("VIS"), 3, vis);
        return test::render_film(s);
    };
    const Film no_shadow = with("visibility: {shadows: false}");
    const Film unseen = with("visibility: {camera: false}");
    EXPECT_NEAR(no_shadow.pixel(16, 28)[0], lit(16, 28), 2e-6);
    EXPECT_NEAR(no_shadow.pixel(16, 16)[0], 1.0, 2e-6);
    EXPECT_EQ(unseen.pixel(16, 16)[0], 0.0f);
    EXPECT_EQ(unseen.pixel(16, 28)[0], 0.0f);
}

namespace {

// POV-Ray's measured rule (visibility.h): an orthographic camera at z = −5 looks along +z at a
// mirror through the origin facing (−1, 0, −1), which sends the centre ray along −x to a red
// sphere at (−4, 0, 0) that glows with ambient 1 (pixel exactly (1, 0, 0)); the background is
// blue. `box`: a fully transmitting box in the reflected ray's way (it passes unchanged).
std::string mirror_scene(const std::string& sphere_vis, bool box) {
    return "glint: 1\nimage: {resolution: [9, 9]}\nbackground: [0, 0, 1]\n"
           "camera: {type: orthographic, height: 0.2, position: [0, 0, -5], look_at: [0, 0, 0]}\n"
           "integrator: {type: whitted, ambient: 1}\n"
           "materials:\n"
           "  mirror: {type: povray, pigment: 0, ambient: 0, diffuse: 0, reflection: 1}\n"
           "  clear: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0}\n"
           "  red: {type: povray, pigment: [1, 0, 0], ambient: 1, diffuse: 0}\n"
           "shapes:\n"
           "  - {type: plane, normal: [-1, 0, -1], material: mirror}\n"
           "  - {type: sphere, center: [-4, 0, 0], radius: 1, material: red" +
           sphere_vis + "}\n" +
           (box ? "  - {type: box, corner1: [-1.5, -1, -1], corner2: [-1, 1, 1], material: clear}\n"
                : "") +
           "lights: []\n";
}

} // namespace

TEST(Visibility, ReflectionRaysStayReflectionRaysThroughTransmittingSurfaces) {
    const Color red(1.0f, 0.0f, 0.0f), blue(0.0f, 0.0f, 1.0f);
    for (bool box : {false, true}) {
        SCOPED_TRACE(box ? "through a transmitting box" : "direct");
        const Film plain = test::render_film(mirror_scene("", box));
        const Film no_reflection =
            test::render_film(mirror_scene(", visibility: {reflections: false}", box));
        const Film no_camera =
            test::render_film(mirror_scene(", visibility: {camera: false}", box));
        test::expect_color(plain.pixel(4, 4), 1, 0, 0);
        test::expect_color(no_reflection.pixel(4, 4), 0, 0, 1);
        test::expect_color(no_camera.pixel(4, 4), 1, 0, 0);
    }
}

TEST(Visibility, CameraRaysThroughTransmittingSurfacesAreStillCameraRays) {
    // Straight ahead: the transmitting box, then a red sphere hidden from the camera.
    const std::string scene =
        "glint: 1\nimage: {resolution: [9, 9]}\nbackground: [0, 0, 1]\n"
        "camera: {type: orthographic, height: 0.2, position: [0, 0, -5], look_at: [0, 0, 0]}\n"
        "integrator: {type: whitted, ambient: 1}\n"
        "materials:\n"
        "  clear: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0}\n"
        "  red: {type: povray, pigment: [1, 0, 0], ambient: 1, diffuse: 0}\n"
        "shapes:\n"
        "  - {type: box, corner1: [-1, -1, -3], corner2: [1, 1, -2], material: clear}\n"
        "  - {type: sphere, center: [0, 0, 2], radius: 1, material: red, VIS}\n"
        "lights: []\n";
    auto with = [&](const std::string& vis) {
        std::string s = scene;
        s.replace(s.find("VIS"), 3, vis);
        return test::render_film(s);
    };
    test::expect_color(with("visibility: {}").pixel(4, 4), 1, 0, 0);
    test::expect_color(with("visibility: {camera: false}").pixel(4, 4), 0, 0, 1);
    test::expect_color(with("visibility: {reflections: false}").pixel(4, 4), 1, 0, 0);
}

TEST(Visibility, CsgIsOneObjectAndItsChildrenMayNotHideAlone) {
    const Film f = test::render_film(shadow_scene(
        "{type: csg, operation: intersection, material: white, visibility: {shadows: false}, "
        "children: [{type: sphere, center: [0, 0, 2], radius: 0.5}, {type: box, corner1: [-1, "
        "-1, 1], corner2: [1, 1, 3]}]}"));
    EXPECT_NEAR(f.pixel(16, 28)[0], lit(16, 28), 2e-6);
    EXPECT_NEAR(f.pixel(16, 16)[0], 1.0, 2e-6);
    try {
        test::scene_desc(shadow_scene(
            "{type: csg, operation: union, children: [{type: sphere, visibility: {camera: "
            "false}}]}"));
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "test.yaml:7:46: error: shapes[1] children[0] key \"visibility\": not allowed "
                  "on a csg child (expected it on the csg)");
    }
}

TEST(Visibility, BadValuesAreErrorsWithTheirPlace) {
    auto error_of = [](const std::string& vis) {
        try {
            test::scene_desc(shadow_scene(std::string(k_sphere) + ", visibility: " + vis + "}"));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    // Columns: the sphere's map starts at 5 on line 7; its visibility value at 81.
    EXPECT_EQ(error_of("{shadow: false}"),
              "test.yaml:7:82: error: shapes[1] key \"visibility\" key \"shadow\": unknown "
              "(expected one of: camera, reflections, shadows)");
    EXPECT_EQ(error_of("false"), "test.yaml:7:81: error: shapes[1] key \"visibility\": not a map "
                                 "(expected a map of keys, got \"false\")");
    EXPECT_EQ(error_of("{camera: 2}"), "test.yaml:7:90: error: shapes[1] key \"visibility\" key "
                                       "\"camera\": not a boolean (expected true or false, got "
                                       "\"2\")");
}

TEST(InstanceMaterial, FillsTheDefinitionsShapesThatNameNone) {
    // Glowing materials (ambient 1, diffuse 0) under ambient light 1: a pixel is its pigment.
    const std::string scene =
        "glint: 1\nimage: {resolution: [40, 10]}\nbackground: 0\n"
        "camera: {type: orthographic, height: 1, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "integrator: {type: whitted, ambient: 1}\n"
        "materials:\n"
        "  red: {type: povray, pigment: [1, 0, 0], ambient: 1, diffuse: 0}\n"
        "  blue: {type: povray, pigment: [0, 0, 1], ambient: 1, diffuse: 0}\n"
        "definitions:\n"
        "  pair:\n"
        "    type: group\n"
        "    shapes:\n"
        "      - {type: sphere, center: [-0.5, 0, 0], radius: 0.4, material: red}\n"
        "      - {type: sphere, center: [0.5, 0, 0], radius: 0.4}\n"
        "shapes:\n"
        "  - {type: instance, of: pair, transform: [{translate: [-1, 0, 0]}], material: blue}\n"
        "  - {type: instance, of: pair, transform: [{translate: [1, 0, 0]}]}\n"
        "lights: []\n";
    const Film f = test::render_film(scene);
    // Pixel column c looks at x = (c + 0.5)/10 − 2; the spheres' centres are at x = −1.5,
    // −0.5, 0.5 and 1.5.
    test::expect_color(f.pixel(5, 5), 1, 0, 0);  // x = −1.45: its own red kept
    test::expect_color(f.pixel(15, 5), 0, 0, 1); // x = −0.45: the instance's blue
    test::expect_color(f.pixel(25, 5), 1, 0, 0); // x = 0.55: red
    // x = 1.55: no instance material, so the default: hall grey 0.8, whose ambient term is
    // k_dr·F_dr·I_a = 1 × 0.8 × 1.
    test::expect_color(f.pixel(35, 5), 0.8, 0.8, 0.8);
}
