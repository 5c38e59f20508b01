// Values POV-Ray 3.7.0.10 uses as given beyond glint's usual ranges: spotlight radius and
// falloff over 90° (lights/laser.pov: falloff 100; radius 100 with falloff 250) and transmit
// over 1 (advanced/bwstripe.pov: transmit 100). Expected pixels: POV-Ray renders of the same
// scenes at 64x48 (+FE -A, half-float EXR) read with oiiotool.
#include "glint/io/pov_import.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

Film render_file(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("glint-spot" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "s.pov")
        << "#version 3.7;\nglobal_settings { assumed_gamma 1 ambient_light 1 }\n"
        << text;
    PovOptions options;
    options.width = 64;
    options.height = 48;
    ir::NodePtr doc = load_pov_file((dir / "s.pov").string(), options, nullptr);
    fs::remove_all(dir);
    const SceneDesc desc = validate_scene(*doc, test::builtin_registry());
    auto scene =
        build_render_scene(desc, test::builtin_registry(), accel_options_for(desc.quality));
    return render(*scene, RenderOptions{}).film;
}

// A plane 1 unit from the light: pixel x at 44, 52, 60 lies 37°, 52° and 62° off the axis.
Film render_spot(const std::string& cone) {
    return render_file("camera { orthographic location <0,0,-10> look_at 0 right x*4 up y*3 }\n"
                       "background { rgb 0 }\n"
                       "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
                       "light_source { <0,0,-1> rgb 1 spotlight point_at <0,0,0> tightness 0 " +
                       cone + " }\n");
}

} // namespace

TEST(PovWideSpotlight, FalloffOver90IsUsedAsGiven) {
    const Film f = render_spot("radius 30 falloff 100");
    for (auto [x, v] : {std::pair{44, 0.774902}, {52, 0.524902}, {60, 0.343262}})
        test::expect_color(f.pixel(x, 24), v, v, v, 1e-3);
}

TEST(PovWideSpotlight, RadiusOver90IsUsedAsGiven) {
    const Film f = render_spot("radius 100 falloff 250");
    for (auto [x, v] : {std::pair{44, 0.787598}, {52, 0.615234}, {60, 0.489502}})
        test::expect_color(f.pixel(x, 24), v, v, v, 1e-3);
}

// The camera inside a hollow sphere (rgb 0.5 transmit t, ambient 0.1, diffuse 0) in front of an
// emitting plane B = (0.01, 0.02, 0.03): POV-Ray gives (1 − t)·0.05 + t·B, negative for t > 1.
TEST(PovTransmitOverOne, IsUsedAsGiven) {
    for (auto [t, r, g, b] : {std::tuple{"2", -0.029999, -0.010002, 0.010002},
                              {"100", -3.949219, -2.949219, -1.950195}}) {
        const Film f = render_file(
            std::string("camera { location 0 look_at z }\nbackground { rgb 0 }\n"
                        "plane { z, 5 pigment { rgb <0.01,0.02,0.03> } finish { ambient 1 "
                        "diffuse 0 } }\n"
                        "sphere { 0, 1 hollow pigment { rgb 0.5 transmit ") +
            t + " } finish { ambient 0.1 diffuse 0 } }\n");
        test::expect_color(f.pixel(32, 24), r, g, b, 2e-3);
    }
}
