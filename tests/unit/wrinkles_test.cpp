// The wrinkles pattern as a pigment (plugins/texture/wrinkles.cpp): its 1/f sum of glint's noise
// through the real plugin, and the SDL reader's `pigment { wrinkles }`.
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/render/pattern.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "pigment_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

TexturePtr make(const std::string& pigment, const PluginRegistry& registry) {
    return test::make_pigment(pigment, registry);
}

} // namespace

// v = clamp(0.5 + 0.5·Σ_{i<10} 2^-i·(2·noise01(2^i·q) − 1), 0, 1), through a black → white map.
TEST(Wrinkles, ThePigmentIsTheSignedOneOverFSumOfTheNoise) {
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    const TexturePtr t = make("{type: wrinkles}", registry);
    for (int i = 0; i < 30; ++i) {
        const Vec3d q(0.31 * i - 4.0, 0.17 * i, -0.53 * i + 1.0);
        double sum = 0.0, w = 1.0, s = 1.0;
        for (int o = 0; o < 10; ++o, w *= 0.5, s *= 2.0) sum += w * (2.0 * noise01(q * s) - 1.0);
        TextureContext c;
        c.position = q;
        EXPECT_NEAR(t->eval(c)[0], std::clamp(0.5 + 0.5 * sum, 0.0, 1.0), 1e-6) << i; // float map
    }
    // At a lattice point every octave's noise is 0.5: the sum is 0, the value ½.
    TextureContext c;
    c.position = Vec3d(3, -2, 7);
    EXPECT_NEAR(t->eval(c)[0], 0.5, 1e-6);
}

TEST(Wrinkles, TheSdlReaderReadsItAsAPigment) {
    const fs::path dir = fs::temp_directory_path() / ("glint-wrinkles-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "w.pov")
        << "#version 3.7;\nplane { y, 0 pigment { wrinkles scale 0.5 } }\n";
    const ir::NodePtr doc = load_pov_file((dir / "w.pov").string(), {}, nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    EXPECT_EQ(m.find("pigment")->value->find("type")->value->scalar, "wrinkles");
    fs::remove_all(dir);
}
