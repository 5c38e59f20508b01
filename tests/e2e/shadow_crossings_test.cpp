// Shadow rays through transmitting surfaces against closed forms (issue 15), each filter applied
// once per crossing and each segment faded by the medium it lies in (povray-3.7.md §4.4:
// exponential fade exp(−(1 − C_f)·d / fade_distance) for fade_power ≥ 1000). Planes and spheres
// are surfaces a single occlusion traversal can list all crossings of; solids (the box) are
// walked crossing by crossing: both must give the same answer.
#include "../unit/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

// A white diffuse floor z = 0 seen from z = 0.5 (33×33 orthographic over [−1, 1]²; pixel
// (16, 16) looks down the z axis), lit by a point light at (0, 0, 10) of intensity 1 through
// whatever SHAPES puts above it. Materials: slab (t = 0.5, fade_distance 0.25, fade_color
// [0, 0.5, 0.8]) and core (t = 0.5, fade_distance 0.5, fade_color 0).
std::string floor_scene(const std::string& shapes) {
    return R"(glint: 1
image: {resolution: [33, 33]}
camera: {type: orthographic, height: 2, position: [0, 0, 0.5], look_at: [0, 0, 0]}
materials:
  white: {type: povray, pigment: 1, ambient: 0, diffuse: 1}
  slab: {type: povray, pigment: 1, transmit: 0.5, fade_distance: 0.25, fade_power: 1001, fade_color: [0, 0.5, 0.8]}
  core: {type: povray, pigment: 1, transmit: 0.5, fade_distance: 0.5, fade_power: 1001}
lights: [{type: point, position: [0, 0, 10], intensity: 1}]
shapes:
  - {type: plane, normal: [0, 0, 1], material: white}
)" + shapes;
}

// The floor at pixel (i, j) under a slab 1 <= z <= 1.5 of `slab`: the light arrives at
// cos θ = 10 / |L − p|, crosses two surfaces (0.5 each) and 0.5 / cos θ of medium.
void expect_slab(const Film& f) {
    const float cf[3] = {0.0f, 0.5f, 0.8f};
    for (int j : {0, 7, 16, 25})
        for (int i : {0, 5, 16, 32}) {
            const double x = -1.0 + (i + 0.5) * 2.0 / 33.0, y = 1.0 - (j + 0.5) * 2.0 / 33.0;
            const double cos_t = 10.0 / std::sqrt(x * x + y * y + 100.0);
            double expected[3];
            for (int b = 0; b < 3; ++b)
                expected[b] = cos_t * 0.25 * std::exp(-(1.0 - cf[b]) * (0.5 / cos_t) / 0.25);
            test::expect_color(f.pixel(i, j), expected[0], expected[1], expected[2], 2e-6);
        }
}

} // namespace

TEST(ShadowCrossings, SlabOfTwoPlanesFadesByItsThickness) {
    // Entered at z = 1 (normal −z: its inside is z > 1), left at z = 1.5 (inside z < 1.5): the
    // crossings one traversal lists.
    expect_slab(test::render_film(floor_scene(R"(
  - {type: plane, point: [0, 0, 1], normal: [0, 0, -1], material: slab}
  - {type: plane, point: [0, 0, 1.5], normal: [0, 0, 1], material: slab}
)")));
}

TEST(ShadowCrossings, SlabAsABoxFallsBackToTheWalkAndAgrees) {
    // A transmitting solid, whose callback reports one crossing per call: the shadow ray walks
    // its crossings with closest-hit queries; same closed form.
    expect_slab(test::render_film(floor_scene(R"(
  - {type: box, corner1: [-50, -50, 1], corner2: [50, 50, 1.5], material: slab}
)")));
}

TEST(ShadowCrossings, NestedSpheresFadeEachSegmentByTheInnermostMedium) {
    // Along the axis: 0.5 in the outer sphere's medium, 1 in the core's, 0.5 in the outer's
    // again, four crossings of 0.5: (1/16)·exp(−(1−C_f)·1/0.25)·exp(−1/0.5) per band.
    const Film f = test::render_film(floor_scene(R"(
  - {type: sphere, center: [0, 0, 5], radius: 1, material: slab}
  - {type: sphere, center: [0, 0, 5], radius: 0.5, material: core}
)"));
    const double cf[3] = {0.0, 0.5, 0.8};
    double expected[3];
    for (int b = 0; b < 3; ++b)
        expected[b] = std::exp(-(1.0 - cf[b]) * 1.0 / 0.25 - 1.0 / 0.5) / 16.0;
    test::expect_color(f.pixel(16, 16), expected[0], expected[1], expected[2], 2e-6);
}

TEST(ShadowCrossings, SphereNestedInABoxFallsBackAndIsStillRight) {
    // The walk with a medium stack two deep: the box 4 <= z <= 6 holds the core (radius 0.5 at
    // z = 5), so along the axis 0.5 lies in the box's medium, 1 in the core's, 0.5 in the box's
    // again: the same closed form as the nested spheres.
    const Film f = test::render_film(floor_scene(R"(
  - {type: box, corner1: [-50, -50, 4], corner2: [50, 50, 6], material: slab}
  - {type: sphere, center: [0, 0, 5], radius: 0.5, material: core}
)"));
    const double cf[3] = {0.0, 0.5, 0.8};
    double expected[3];
    for (int b = 0; b < 3; ++b)
        expected[b] = std::exp(-(1.0 - cf[b]) * 1.0 / 0.25 - 1.0 / 0.5) / 16.0;
    test::expect_color(f.pixel(16, 16), expected[0], expected[1], expected[2], 2e-6);
}
