// Degenerate shapes POV-Ray 3.7 renders although glint's solids refuse them
// (src/io/pov/pov_degenerate.h, docs/povray-compat.md "Degenerate shapes"). The expected
// results are POV-Ray 3.7.0.10 renders (64x48, +FE, ambient 1, diffuse 0) read pixel by pixel:
// a box flat in one axis shows its rectangle from both sides; flat in two axes, or scaled
// <7.77e-15, 1, 7.77e-15>, it leaves every pixel black.
#include "glint/io/pov_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

class CapturingLogger final : public Logger {
  public:
    void log(LogLevel level, const std::string& message) override {
        if (level == LogLevel::warning) warnings.push_back(message);
    }
    std::vector<std::string> warnings;
};

struct Loaded {
    ir::NodePtr doc;
    std::vector<std::string> warnings; // with the scratch folder removed from the paths
};

Loaded load(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("glint-degen" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "t.pov") << "#version 3.7;\n" << text;
    CapturingLogger log;
    Loaded out{load_pov_file((dir / "t.pov").string(), {}, &log), {}};
    for (std::string w : log.warnings) {
        for (std::size_t at; (at = w.find(dir.string() + "/")) != std::string::npos;)
            w.erase(at, dir.string().size() + 1);
        out.warnings.push_back(w);
    }
    fs::remove_all(dir);
    return out;
}

const ir::Node& key(const ir::Node& map, const std::string& k) {
    const ir::MapEntry* e = map.find(k);
    if (!e) throw std::runtime_error("no key " + k);
    return *e->value;
}

std::vector<std::string> scalars(const ir::Node& seq) {
    std::vector<std::string> out;
    for (const auto& p : seq.items)
        for (const auto& c : p->items) out.push_back(c->scalar);
    return out;
}

} // namespace

TEST(PovDegenerate, BoxFlatInOneAxisIsItsRectangle) {
    const Loaded l = load("box { <-1.5, -1, 0>, <-0.5, 1, 0> pigment { rgb 1 } }\n");
    const ir::Node& shape = *key(*l.doc, "shapes").items.at(0);
    EXPECT_EQ(key(shape, "type").scalar, "polygon");
    EXPECT_EQ(scalars(key(shape, "vertices")),
              (std::vector<std::string>{"-1.5", "-1", "0", "-0.5", "-1", "0", "-0.5", "1", "0",
                                        "-1.5", "1", "0"}));
    EXPECT_TRUE(l.warnings.empty());
}

TEST(PovDegenerate, BoxFlatInTwoAxesIsLeftOutWithAWarning) {
    const Loaded l = load("sphere { 0, 1 }\nbox { <0, 0, -1>, <0, 0, 1> }\n");
    EXPECT_EQ(key(*l.doc, "shapes").items.size(), 1u); // the sphere
    EXPECT_EQ(l.warnings, (std::vector<std::string>{
                              "t.pov:3:1: box flat in two axes (no area): left out (POV-Ray 3.7 "
                              "renders nothing of it)"}));
}

// advanced/swirlbox.pov's last ring: an intersection scaled to a segment, inside a union.
TEST(PovDegenerate, IntersectionScaledToASegmentIsLeftOut) {
    const Loaded l = load("union {\n  sphere { 0, 1 }\n"
                          "  intersection { box { -1, 1 } sphere { 0, 1.2 }\n"
                          "    scale <7.77e-15, 1, 7.77e-15> }\n}\n");
    EXPECT_EQ(key(*l.doc, "shapes").items.size(), 1u);
    ASSERT_EQ(l.warnings.size(), 1u);
    EXPECT_EQ(l.warnings[0], "t.pov:4:3: its part at t.pov:4:18: two scale factors below 1e-09 "
                             "in its transform (7.77e-15): left out (POV-Ray 3.7 renders "
                             "nothing of it)");
}

// One tiny factor leaves a rectangle in POV-Ray; glint still refuses that transform.
TEST(PovDegenerate, OneTinyScaleFactorIsKept) {
    const Loaded l = load("box { -1, 1 scale <0.5, 1, 7.77e-15> }\n");
    EXPECT_EQ(key(*l.doc, "shapes").items.size(), 1u);
    EXPECT_TRUE(l.warnings.empty());
}
