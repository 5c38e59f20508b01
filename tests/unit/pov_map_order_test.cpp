// color_map entries out of order (src/io/pov/pov_map_order.h): the sorted map glint is given
// against POV-Ray 3.7.0.10's measured lookup (renders of gradient x at 64x48, +FE, ambient 1,
// diffuse 0; pixel x samples v = (x + 0.5) / 64). The same three maps rendered by glint match
// POV-Ray's images in every pixel within 1e-3 (glint diff, see docs/povray-compat.md).
#include "io/pov/pov_map_order.h"

#include <gtest/gtest.h>

using namespace glint::pov;

namespace {

MapEntry entry(double v, double r, double g, double b) {
    MapEntry e;
    e.value = v;
    e.color.c = {r, g, b, 0.0, 0.0};
    return e;
}

// The sorted map's colour at v (linear between entries; the later entry of a step above it).
std::array<double, 3> colour(const std::vector<MapEntry>& m, double v) {
    std::size_t i = 0;
    while (i + 1 < m.size() && m[i + 1].value <= v) ++i;
    if (i + 1 == m.size()) return {m[i].color.c[0], m[i].color.c[1], m[i].color.c[2]};
    const double w = (v - m[i].value) / (m[i + 1].value - m[i].value);
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k) out[k] = (1 - w) * m[i].color.c[k] + w * m[i + 1].color.c[k];
    return out;
}

void expect_colour(const std::vector<MapEntry>& m, double v, double r, double g, double b) {
    const auto c = colour(m, v);
    // POV-Ray's EXR is half float: 3 decimals.
    EXPECT_NEAR(c[0], r, 1e-3) << "at " << v;
    EXPECT_NEAR(c[1], g, 1e-3) << "at " << v;
    EXPECT_NEAR(c[2], b, 1e-3) << "at " << v;
}

} // namespace

TEST(PovMapOrder, AnOrderedMapIsKept) {
    const std::vector<MapEntry> m{entry(0, 0, 0, 0), entry(0.5, 1, 1, 1), entry(1, 0, 0, 1)};
    EXPECT_EQ(color_map_in_order(m).size(), 3u);
}

TEST(PovMapOrder, DecreasingEntryGivesPovRaysMeasuredColours) {
    // [0 black][0.5 white][0.4 red][1 blue]
    const auto m = color_map_in_order(
        {entry(0, 0, 0, 0), entry(0.5, 1, 1, 1), entry(0.4, 1, 0, 0), entry(1, 0, 0, 1)});
    for (std::size_t i = 1; i < m.size(); ++i) EXPECT_LE(m[i - 1].value, m[i].value);
    expect_colour(m, 30.5 / 64, 0.953125, 0.953125, 0.953125);
    expect_colour(m, 32.5 / 64, 0.820312, 0.0, 0.179688);
    expect_colour(m, 63.5 / 64, 0.013023, 0.0, 0.986816);
}

TEST(PovMapOrder, LastEntryBelowTheOthersHoldsFromItsValueOn) {
    // [0 black][0.6 white][0.3 red]
    const auto m =
        color_map_in_order({entry(0, 0, 0, 0), entry(0.6, 1, 1, 1), entry(0.3, 1, 0, 0)});
    expect_colour(m, 18.5 / 64, 0.481689, 0.481689, 0.481689);
    expect_colour(m, 19.5 / 64, 1, 0, 0);
    expect_colour(m, 63.5 / 64, 1, 0, 0);
}

TEST(PovMapOrder, FiveEntriesFollowTheBisection) {
    // [0 black][0.6 green][0.9 white][0.3 red][1 blue]
    const auto m = color_map_in_order({entry(0, 0, 0, 0), entry(0.6, 0, 1, 0), entry(0.9, 1, 1, 1),
                                       entry(0.3, 1, 0, 0), entry(1, 0, 0, 1)});
    expect_colour(m, 36.5 / 64, 0, 0.950684, 0);
    expect_colour(m, 40.5 / 64, 0.109375, 1, 0.109375);
    expect_colour(m, 63.5 / 64, 0.011162, 0, 0.988770);
}
