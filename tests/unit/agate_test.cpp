// The agate pattern (plugins/texture/agate.cpp): its measured closed form without the built-in
// turbulence through the real plugin, that the turbulence moves the bands, the SDL reader's
// agate_turb, and POV-Ray's error text for agate_turb on another pattern.
#include "glint/core/error.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "pigment_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

using test::grey_at;

fs::path write_pov(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("glint-agate-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "a.pov") << text;
    return dir / "a.pov";
}

} // namespace

// v = (0.5 + 0.5·sin(2π·1.1·z))^0.77, the same for any x and y (measured against POV-Ray 3.7:
// 400 samples along z within its half-float precision, 2.4e-4).
TEST(Agate, WithoutTurbulenceItIsTheMeasuredBandsAlongZ) {
    const std::string bands = "{type: agate, agate_turb: 0}";
    constexpr double tol = 1e-6; // the map's colours are float
    EXPECT_NEAR(grey_at(bands, Vec3d(3, -7, 0)), std::pow(0.5, 0.77), tol);
    EXPECT_NEAR(grey_at(bands, Vec3d(0, 0, 1.0 / 4.4)), 1.0, tol);                  // sin = 1
    EXPECT_NEAR(grey_at(bands, Vec3d(5, 2, 3.0 / 4.4)), 0.0, tol);                  // sin = −1
    EXPECT_NEAR(grey_at(bands, Vec3d(-2, 9, 1.0 / 1.1)), std::pow(0.5, 0.77), tol); // a period
    // POV-Ray 3.7 rendered 0.998046875 (half float) at z = 3.85.
    EXPECT_NEAR(grey_at(bands, Vec3d(0, 0, 3.85)), 0.998046875, 2.5e-4);
    // The default agate_turb 1 moves the bands: somewhere on a line across them it differs.
    double moved = 0.0;
    for (int i = 0; i < 50; ++i) {
        const Vec3d p(0.37 * i, 0.11 * i, 0.05 * i);
        moved = std::max(moved, std::abs(grey_at("{type: agate}", p) - grey_at(bands, p)));
    }
    EXPECT_GT(moved, 0.1);
}

TEST(Agate, TheSdlReaderPassesAgateTurbAndRefusesItOnOtherPatterns) {
    const ir::NodePtr doc = load_pov_file(
        write_pov("#version 3.7;\nplane { y, 0 pigment { agate agate_turb 0.25 } }\n").string(), {},
        nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    const ir::Node& pigment = *m.find("pigment")->value;
    EXPECT_EQ(pigment.find("type")->value->scalar, "agate");
    EXPECT_EQ(pigment.find("agate_turb")->value->scalar, "0.25");
    const fs::path bad =
        write_pov("#version 3.7;\nplane { y, 0 pigment { wood agate_turb 0.5 } }\n");
    try {
        (void)load_pov_file(bad.string(), {}, nullptr);
        ADD_FAILURE() << "agate_turb on wood was accepted";
    } catch (const Error& e) {
        ASSERT_FALSE(e.diagnostics().empty());
        EXPECT_EQ(e.diagnostics().front().format(),
                  bad.string() + ":2:29: error: agate_turb cannot be used with a non-agate "
                                 "pattern (expected agate before it)");
    }
}
