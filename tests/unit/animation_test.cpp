// Keyframed values: linear and smooth interpolation, clamping outside the keys, vectors, and
// exact errors; a scene without keys is the same at every frame.
#include "test_scene.h"

#include <gtest/gtest.h>

using namespace glint;

namespace {

SceneDesc at_frame(const std::string& yaml, double frame) {
    ir::NodePtr doc = parse_yaml_text(yaml, "anim.yaml");
    evaluate_animation(doc, frame);
    return validate_scene(*doc, test::builtin_registry());
}

const std::string k_scene = R"(glint: 1
animation: {fps: 25}
camera:
  position: {keys: {1: [0, 1, 5], 9: [4, 1, 5]}}
  fov: {keys: {1: 40, 9: 60}, interpolation: smooth}
lights: [{type: point, intensity: {keys: {1: 0.2, 5: 1.0, 9: 0.6}}}]
)";

} // namespace

TEST(Animation, InterpolatesLinearlyAndSmoothly) {
    const SceneDesc f3 = at_frame(k_scene, 3);
    EXPECT_DOUBLE_EQ(f3.camera.position.x, 1.0); // linear: 0 + 4·(2/8)
    const double t = 0.25, s = t * t * (3 - 2 * t);
    EXPECT_DOUBLE_EQ(f3.camera.fov_degrees, 40 + 20 * s);             // smooth: 43.125
    EXPECT_FLOAT_EQ(f3.lights[0].params.color("intensity")[0], 0.6f); // 0.2 + 0.8·(2/4)
    EXPECT_FLOAT_EQ(at_frame(k_scene, 7).lights[0].params.color("intensity")[0], 0.8f);
    EXPECT_DOUBLE_EQ(at_frame(k_scene, 5).camera.fov_degrees, 50.0);
    EXPECT_EQ(at_frame(k_scene, 1).fps, 25.0);
}

TEST(Animation, HoldsTheEndValuesOutsideTheKeys) {
    EXPECT_DOUBLE_EQ(at_frame(k_scene, -10).camera.fov_degrees, 40.0);
    EXPECT_DOUBLE_EQ(at_frame(k_scene, 100).camera.position.x, 4.0);
}

TEST(Animation, BadKeysAreReportedWithTheirLocation) {
    try {
        at_frame("glint: 1\ncamera: {fov: {keys: {1: 40, 9: [1, 2]}, interpolation: cubic}}\n", 2);
        FAIL() << "bad keys must be rejected";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 2u);
        EXPECT_EQ(e.diagnostics()[0].format(),
                  "anim.yaml:2:57: error: animated value key \"interpolation\": unknown "
                  "interpolation \"cubic\" (expected one of: linear, smooth)");
        EXPECT_EQ(e.diagnostics()[1].format(),
                  "anim.yaml:2:33: error: animated value at frame 9: has 2 numbers (expected 1, "
                  "as the first key)");
    }
}

TEST(Animation, ASceneWithoutKeysIsTheSameEveryFrame) {
    ir::NodePtr doc = parse_yaml_text("glint: 1\ncamera: {fov: 30}\n", "a.yaml");
    EXPECT_FALSE(evaluate_animation(doc, 17));
    EXPECT_DOUBLE_EQ(validate_scene(*doc, test::builtin_registry()).camera.fov_degrees, 30.0);
}
