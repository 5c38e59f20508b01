// Spotlight radius and falloff beyond 90° (lights/laser.pov: falloff 100; radius 100 with
// falloff 250): POV-Ray 3.7.0.10 uses them as given. Expected pixels: POV-Ray renders of this
// scene at 64x48 (+FE -A, half-float EXR) read with oiiotool; a plane 1 unit from the light,
// pixel x at 44, 52, 60 lies 37°, 52° and 62° off the spot's axis.
#include "glint/io/pov_import.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

Film render_pov(const std::string& light) {
    const fs::path dir = fs::temp_directory_path() / ("glint-spot" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "s.pov")
        << "#version 3.7;\nglobal_settings { assumed_gamma 1 ambient_light 1 }\n"
           "camera { orthographic location <0,0,-10> look_at 0 right x*4 up y*3 }\n"
           "background { rgb 0 }\n"
           "plane { -z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
           "light_source { <0,0,-1> rgb 1 spotlight point_at <0,0,0> tightness 0 "
        << light << " }\n";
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

} // namespace

TEST(PovWideSpotlight, FalloffOver90IsUsedAsGiven) {
    const Film f = render_pov("radius 30 falloff 100");
    for (auto [x, v] : {std::pair{44, 0.774902}, {52, 0.524902}, {60, 0.343262}})
        test::expect_color(f.pixel(x, 24), v, v, v, 1e-3);
}

TEST(PovWideSpotlight, RadiusOver90IsUsedAsGiven) {
    const Film f = render_pov("radius 100 falloff 250");
    for (auto [x, v] : {std::pair{44, 0.787598}, {52, 0.615234}, {60, 0.489502}})
        test::expect_color(f.pixel(x, 24), v, v, v, 1e-3);
}
