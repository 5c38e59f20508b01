// export-pov of the crackle, wrinkles and average textures (src/io/pov_export.cpp): the SDL that
// POV-Ray reads for them (reference manual §3.4.7.2.3, §3.4.7.1.31, §3.4.7.4.1), and the warning
// that crackle's points and wrinkles' noise are glint's own.
#include "glint/io/pov_export.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace glint;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(PatternExport, CrackleWrinklesAndAverageAreWrittenAsPovRayReadsThem) {
    const PovExport e = export_pov(test::scene_desc(R"(glint: 1
materials:
  c: {type: povray, pigment: {type: crackle, form: [1, 0, 0], metric: 1, offset: 0.25, solid: true}, normal: {type: crackle, amount: 0.5, metric: 3}}
  w: {type: povray, pigment: {type: wrinkles}}
  a: {type: povray, pigment: {type: average, color_map: [[0.5, [1, 0, 0]], [1, {type: gradient, transform: [{scale: 2}]}]]}}
shapes:
  - {type: sphere, radius: 1, material: c}
  - {type: sphere, center: [3, 0, 0], radius: 1, material: w}
  - {type: sphere, center: [6, 0, 0], radius: 1, material: a}
)"));
    EXPECT_TRUE(has(e.sdl, "pigment { crackle form <1, 0, 0> metric 1 offset 0.25 solid color_map"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "normal { crackle 0.5 form <-1, 1, 0> metric 3 offset 0 ramp_wave"))
        << e.sdl;
    EXPECT_TRUE(has(e.sdl, "pigment { wrinkles color_map")) << e.sdl;
    EXPECT_TRUE(has(e.sdl, "pigment { average pigment_map { [0.5 rgb <1, 0, 0> filter 0 transmit "
                           "0] [1 gradient <1, 0, 0> color_map"))
        << e.sdl;
    const auto warned = [&](const std::string& part) {
        return std::any_of(e.warnings.begin(), e.warnings.end(),
                           [&](const std::string& w) { return has(w, part); });
    };
    EXPECT_TRUE(warned("texture \"crackle\" uses glint's noise"));
    EXPECT_TRUE(warned("texture \"wrinkles\" uses glint's noise"));
    EXPECT_TRUE(warned("normal \"crackle\" is glint's own formula or noise"));
    EXPECT_FALSE(warned("average"));
}
