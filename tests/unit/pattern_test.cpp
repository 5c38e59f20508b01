// The shared pattern machinery (glint/render/pattern.h): wave forms and frequency/phase against
// the closed forms measured on POV-Ray 3.7 (src/render/pattern.cpp), the colour map rule of the
// manual (§3.4.6.1.2), and the closed properties of the noise and turbulence.
#include "glint/render/pattern.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {

ColorMap map_of(std::initializer_list<std::pair<double, float>> entries) {
    ColorMap m;
    for (const auto& [v, c] : entries) {
        ColorMapEntry e;
        e.value = v;
        e.color = Color(c);
        m.push_back(e);
    }
    return m;
}

// A pattern with a known value (x itself, wrapped), through the real PatternTexture.
class XPattern final : public PatternTexture {
  public:
    using PatternTexture::PatternTexture;
    double value(const Vec3d& p) const override { return p.x - std::floor(p.x); }
};

ParamValues defaults() {
    ParamValues v;
    for (const ParamSpec& s : pattern_params("ramp", black_to_white()))
        v.set(s.name, s.default_value);
    return v;
}

} // namespace

TEST(Pattern, WaveFormsAreTheMeasuredClosedForms) {
    const double pi = 3.14159265358979323846;
    for (double v : {0.0, 0.005, 0.105, 0.25, 0.5, 0.505, 0.75, 0.905}) {
        WaveForm w;
        EXPECT_DOUBLE_EQ(w.apply(v), v);
        w.type = Wave::triangle;
        EXPECT_DOUBLE_EQ(w.apply(v), v < 0.5 ? 2 * v : 2 - 2 * v);
        w.type = Wave::sine;
        EXPECT_DOUBLE_EQ(w.apply(v), 0.5 + 0.5 * std::sin(2 * pi * v));
        w.type = Wave::scallop;
        EXPECT_DOUBLE_EQ(w.apply(v), std::fabs(std::sin(pi * v)));
        w.type = Wave::cubic;
        EXPECT_NEAR(w.apply(v), 3 * v * v - 2 * v * v * v, 1e-15);
        w.type = Wave::poly;
        w.exponent = 2;
        EXPECT_DOUBLE_EQ(w.apply(v), v * v);
    }
    // POV-Ray 3.7, gradient x: frequency 2 at x = 0.605 gives 0.21, phase 0.3 at 0.705 gives
    // 0.005, frequency -1 at 0.005 gives 0.995, triangle_wave phase 0.3 at 0.005 gives 0.61 and at
    // 0.305 0.79.
    WaveForm f;
    f.frequency = 2;
    EXPECT_NEAR(f.apply(0.605), 0.21, 1e-12);
    WaveForm ph;
    ph.phase = 0.3;
    EXPECT_NEAR(ph.apply(0.705), 0.005, 1e-12);
    WaveForm neg;
    neg.frequency = -1;
    EXPECT_NEAR(neg.apply(0.005), 0.995, 1e-12);
    WaveForm tp;
    tp.type = Wave::triangle;
    tp.phase = 0.3;
    EXPECT_NEAR(tp.apply(0.005), 0.61, 1e-12);
    EXPECT_NEAR(tp.apply(0.305), 0.79, 1e-12);
}

TEST(Pattern, ColorMapClampsInterpolatesAndJumpsAtRepeatedValues) {
    const TextureContext c;
    const ColorMap m = map_of({{0.2, 0.0f}, {0.4, 1.0f}, {0.6, 0.5f}, {0.6, 0.25f}, {0.8, 0.75f}});
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.0, c)[0], 0.0f);  // below the first: the first
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.3, c)[0], 0.5f);  // halfway from 0 to 1
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.5, c)[0], 0.75f); // halfway from 1 to 0.5
    // At 0.6 exactly the later of the two entries holds (the manual: "exactly equal to 0.6 will
    // be green"); just below, the earlier.
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.6, c)[0], 0.25f);
    EXPECT_NEAR(eval_color_map(m, 0.6 - 1e-12, c)[0], 0.5f, 1e-6f);
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.7, c)[0], 0.5f);
    EXPECT_FLOAT_EQ(eval_color_map(m, 0.8, c)[0], 0.75f); // at and above the last: the last
    EXPECT_FLOAT_EQ(eval_color_map(m, 1.0, c)[0], 0.75f);
    // POV-Ray 3.7, [0.2 rgb 0] [0.8 rgb 1] on gradient x: 0.50833905 at x = 0.505 (16-bit).
    EXPECT_NEAR(eval_color_map(map_of({{0.2, 0.0f}, {0.8, 1.0f}}), 0.505, c)[0], 0.50833905f,
                8e-6f);
}

TEST(Pattern, NoiseIsInRangeDeterministicHalfAtTheLatticeAndPeriodic) {
    double lo = 1, hi = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3d p(std::sin(i * 12.9898) * 43.1, std::cos(i * 78.233) * 17.7, i * 0.0137 - 50);
        const double n = noise01(p);
        lo = std::min(lo, n);
        hi = std::max(hi, n);
        EXPECT_EQ(n, noise01(p)); // deterministic
        // the lattice's period (up to the rounding of p + 256 in the cell coordinates)
        EXPECT_NEAR(n, noise01(p + Vec3d(256, -512, 768)), 1e-9) << i;
    }
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_LT(lo, 0.15); // the range is used, not a narrow band around 0.5
    EXPECT_GT(hi, 0.85);
    for (int x = -3; x <= 3; ++x) EXPECT_DOUBLE_EQ(noise01(Vec3d(x, 2 * x, -x + 7)), 0.5);
}

TEST(Pattern, ZeroTurbulenceIsTheBasePatternAndTurbulenceMovesIt) {
    ParamValues v = defaults();
    v.set("transform", Mat4d().setScale(Vec3d(2.0, 1.0, 1.0)));
    const XPattern plain(v);
    for (double x : {-1.3, 0.25, 0.7, 3.9})
        EXPECT_DOUBLE_EQ(plain.raw_value(Vec3d(x, 0.3, 0.1)), x / 2 - std::floor(x / 2));
    v.set("turbulence", Vec3d(0.5, 0.0, 0.0));
    const XPattern turbulent(v);
    int moved = 0;
    for (double x = 0.05; x < 1.9; x += 0.1) {
        const Vec3d p(x, 0.3, 0.1);
        // turbulence is applied in pattern space, after the inverse transform
        Turbulence t;
        t.amount = Vec3d(0.5, 0, 0);
        const Vec3d q = Vec3d(x / 2, 0.3, 0.1);
        const double expected = (q + turbulence_offset(q, t)).x;
        EXPECT_DOUBLE_EQ(turbulent.raw_value(p), expected - std::floor(expected));
        moved += turbulent.raw_value(p) != plain.raw_value(p);
    }
    EXPECT_GT(moved, 15);
}
