// POV-Ray's built-in colour maps (src/io/pov/pov_default_maps.cpp, measured): a pattern written
// without a color_map gets its map in the IR, the patterns without one (spotted, bumps,
// spiral1) keep glint's black → white, the colour at a point where the pattern's value is known
// is the map's entry there, and a scene of them renders like POV-Ray at the QA tolerance.
#include "glint/image/compare.h"
#include "glint/image/working_space.h"
#include "glint/io/pov_import.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    const fs::path dir =
        fs::temp_directory_path() / ("glint-default-map-" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir;
}

// The IR pigment of the only material of a plane whose pigment is `pigment`.
ir::NodePtr pigment_of(const std::string& pigment) {
    const fs::path file = scratch() / "m.pov";
    std::ofstream(file) << "#version 3.7;\nplane { y, 0 pigment { " << pigment << " } }\n";
    const ir::NodePtr doc = load_pov_file(file.string(), {}, nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    return m.find("pigment")->value;
}

// The colour seen head on (ambient 1, diffuse 0) at the point x of the plane z = 0.
Color seen_at(double x, const std::string& pigment) {
    const fs::path dir = scratch();
    std::ofstream(dir / "s.pov") << "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
                                    "camera { orthographic location <"
                                 << x << ", 0.001, -1> look_at <" << x
                                 << ", 0.001, 0> right x*0.001 up y*0.001 }\n"
                                    "plane { z, 0 pigment { "
                                 << pigment << " } finish { ambient 1 diffuse 0 } }\n";
    PovOptions one;
    one.width = one.height = 1;
    const ir::NodePtr doc = load_pov_file((dir / "s.pov").string(), one, nullptr);
    const SceneDesc desc = validate_scene(*doc, test::builtin_registry());
    auto scene =
        build_render_scene(desc, test::builtin_registry(), accel_options_for(desc.quality));
    return render(*scene, RenderOptions{}).film.pixel(0, 0);
}

int run(const std::string& command) {
    return WEXITSTATUS(std::system((command + " >/dev/null 2>&1").c_str()));
}

} // namespace

TEST(DefaultMap, PatternsWithABuiltInMapGetItAndTheOthersBlackToWhite) {
    for (const char* p : {"wood", "marble", "radial", "bozo", "agate"}) {
        SCOPED_TRACE(p);
        EXPECT_NE(pigment_of(p)->find("color_map"), nullptr);
    }
    for (const char* p : {"spotted", "bumps", "gradient x", "onion", "spiral1 2"}) {
        SCOPED_TRACE(p);
        EXPECT_EQ(pigment_of(p)->find("color_map"), nullptr);
    }
    // bozo's eight entries: white, green, blue, red, each over a fifth, sharp edges (the
    // pigment is kept alive: the map node belongs to it).
    const ir::NodePtr bozo_pigment = pigment_of("bozo");
    const ir::Node& bozo = *bozo_pigment->find("color_map")->value;
    ASSERT_EQ(bozo.items.size(), 8u);
    EXPECT_NEAR(std::stod(bozo.items[2]->items[0]->scalar), 0.4, 1e-15);
    EXPECT_EQ(bozo.items[2]->items[1]->items[1]->scalar, "1"); // green
    // A map written in the pigment wins.
    const ir::NodePtr own_pigment = pigment_of("wood color_map { [0 rgb 1] [1 rgb 0] }");
    const ir::Node& own = *own_pigment->find("color_map")->value;
    EXPECT_EQ(own.items.size(), 2u);
}

// On the plane z = 0 along x, wood with ramp_wave and marble have the value frac(x) (rings about
// z, bands along x): the map's entries at known values.
TEST(DefaultMap, TheColourAtAKnownValueIsTheMeasuredEntry) {
    test::expect_color(seen_at(0.3, "wood ramp_wave"), 0.666, 0.312, 0.2, 1e-6);
    test::expect_color(seen_at(0.8, "wood ramp_wave"), 0.4, 0.1333, 0.066, 1e-6);
    // marble: <0.9, 0.8, 0.8> at 0 to <0.9, 0.08, 0.08> at 0.9, then black.
    test::expect_color(seen_at(0.45, "marble ramp_wave"), 0.9, 0.44, 0.44, 1e-6);
    test::expect_color(seen_at(0.95, "marble ramp_wave"), 0.0, 0.0, 0.0, 1e-6);
}

TEST(DefaultMap, ASceneOfPatternsWithoutMapsRendersLikePovRay) {
    const fs::path dir = scratch();
    const fs::path scene =
        fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "pov" / "default_maps.pov";
    ASSERT_EQ(run(std::string(GLINT_BINARY) + " render " + scene.string() + " -o " +
                  (dir / "glint.exr").string() + " --width 160 --height 120 -q --progress none"),
              0);
    ASSERT_EQ(run("cd " + dir.string() + " && povray +I" + scene.string() + " +O" +
                  (dir / "pov.exr").string() + " +W160 +H120 -D -A -GA +FE"),
              0);
    const Film a = read_linear_image((dir / "glint.exr").string(), GLINT_OCIO_CONFIG);
    const Film b = read_linear_image((dir / "pov.exr").string(), GLINT_OCIO_CONFIG);
    const DiffMetrics m = compare_images(a, b, DiffTolerance{});
    EXPECT_TRUE(m.pass) << "rmse " << m.rmse << ", fraction over " << m.fraction_over;
}
