// The four closed-form patterns of POV-Ray made for media (reference manual §3.4.7.1.20 planar,
// .24 spherical, .7 cylindrical, .2 boxed): their values through the real plugins at points where
// the manual's formulas give round numbers by hand, with the shared wave/map path (default ramp,
// black → white), and that a scene loads their plugins only when it names them.
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "pigment_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace glint;

namespace {

const std::string k_plugins = GLINT_PLUGIN_DIR;

// The pigment of material "m" made from `pigment` (YAML flow map), its grey value at `at`.
double grey_at(const PluginRegistry& registry, const std::string& pigment, const Vec3d& at) {
    const Color v = test::pigment_at(pigment, at, registry);
    EXPECT_FLOAT_EQ(v[0], v[1]);
    EXPECT_FLOAT_EQ(v[1], v[2]);
    return v[0];
}

} // namespace

TEST(Pattern, PlanarSphericalCylindricalBoxedAreTheManualsClosedForms) {
    PluginRegistry registry({k_plugins});
    constexpr double tol = 1e-6; // the map's colours are float
    // planar: 1 - min(1, |y|)
    EXPECT_NEAR(grey_at(registry, "{type: planar}", Vec3d(5, 0, -7)), 1.0, tol);
    EXPECT_NEAR(grey_at(registry, "{type: planar}", Vec3d(3, -0.25, 9)), 0.75, tol);
    EXPECT_NEAR(grey_at(registry, "{type: planar}", Vec3d(0, 2, 0)), 0.0, tol);
    // spherical: 1 - min(1, |p|); |(0.3, 0.4, 0)| = 0.5
    EXPECT_NEAR(grey_at(registry, "{type: spherical}", Vec3d(0.3, 0.4, 0)), 0.5, tol);
    EXPECT_NEAR(grey_at(registry, "{type: spherical}", Vec3d(0, 0, -0.9)), 0.1, tol);
    EXPECT_NEAR(grey_at(registry, "{type: spherical}", Vec3d(1, 1, 0)), 0.0, tol);
    // cylindrical: 1 - min(1, sqrt(x² + z²)); y does not count
    EXPECT_NEAR(grey_at(registry, "{type: cylindrical}", Vec3d(0.6, 40, 0.8)), 0.0, tol);
    EXPECT_NEAR(grey_at(registry, "{type: cylindrical}", Vec3d(0.3, -8, 0.4)), 0.5, tol);
    // boxed: 1 - min(1, max(|x|, |y|, |z|))
    EXPECT_NEAR(grey_at(registry, "{type: boxed}", Vec3d(0.1, -0.7, 0.2)), 0.3, tol);
    EXPECT_NEAR(grey_at(registry, "{type: boxed}", Vec3d(0.2, 0.2, 0.2)), 0.8, tol);
    EXPECT_NEAR(grey_at(registry, "{type: boxed}", Vec3d(-1.5, 0, 0)), 0.0, tol);
    // The shared modifiers apply: scale 2 halves the distance, triangle_wave at frequency 2 maps
    // 0.75 to 2·0.75 = 1.5 → fmod 0.5 → triangle(0.5) = 1 (measured forms of
    // src/render/pattern.cpp).
    EXPECT_NEAR(grey_at(registry, "{type: spherical, transform: [{scale: 2}]}", Vec3d(1, 0, 0)),
                0.5, tol);
    EXPECT_NEAR(
        grey_at(registry, "{type: planar, wave: triangle, frequency: 2}", Vec3d(0, 0.25, 0)), 1.0,
        tol);
}

TEST(Pattern, ASceneLoadsOnlyThePatternPluginsItNames) {
    const std::string dir = ::testing::TempDir() + "closed_pattern_" + std::to_string(getpid());
    std::filesystem::create_directories(dir);
    const auto loaded = [&](const std::string& pigment) {
        const std::string path = dir + "/s.pov";
        std::ofstream(path) << "camera { location <0, 1, -3> look_at 0 }\n"
                               "sphere { 0, 1 pigment { "
                            << pigment << " } }\n";
        PluginRegistry registry({k_plugins});
        validate_scene(*load_pov_file(path, PovOptions{}, nullptr), registry);
        std::vector<std::string> names;
        for (const std::string& f : registry.loaded_files())
            names.push_back(std::filesystem::path(f).stem().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    const std::vector<std::string> four = {"boxed", "cylindrical", "planar", "spherical"};
    const auto count_of = [&](const std::vector<std::string>& names) {
        return std::count_if(names.begin(), names.end(), [&](const std::string& n) {
            return std::find(four.begin(), four.end(), n) != four.end();
        });
    };
    EXPECT_EQ(count_of(loaded("gradient x")), 0);
    const std::vector<std::string> planar = loaded("planar");
    EXPECT_EQ(count_of(planar), 1);
    EXPECT_NE(std::find(planar.begin(), planar.end(), "planar"), planar.end());
    EXPECT_EQ(count_of(loaded("boxed color_map { [0 rgb 0] [1 rgb <1, 0, 0>] }")), 1);
    std::filesystem::remove_all(dir);
}
