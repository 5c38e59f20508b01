// The spiral1 and spiral2 patterns as pigments (plugins/texture/spiral1.cpp, spiral2.cpp)
// against the values POV-Ray 3.7 prints for the same points: `#debug` of
// `function { pigment { spiral2 ARMS MODIFIERS color_map { [0 rgb 0] [1 rgb 1] } } }` (and
// spiral1) at points P_k = (2.3 sin 1.7k, 1.9 cos 0.9k, 2.1 sin(0.37k + 1)), printed to 9
// digits, and the closed form the formula is built on.
#include "pigment_probe.h"

#include <gtest/gtest.h>

#include <cmath>

using glint::Vec3d;
using glint::test::grey_at;

namespace {

struct Printed {
    Vec3d p;
    double value;
};

// POV-Ray evaluates these patterns in single precision: over 400 random points in [-3, 3]³ its
// values scatter about the measured formula by 3.6e-6 RMS in the screw's argument, up to 1e-5,
// times the slope of the wave (2 for the triangle wave, twice the frequency for a folded
// pattern under ramp_wave): 5e-5 covers the largest, 4e-5 (docs/povray-compat.md "Spiral2").
constexpr double k_printed = 5e-5;

// POV-Ray's spiral1 runs about 1e-5 per unit of r + z behind its formula (measured over 400
// points; not reproduced, docs/povray-compat.md "Spiral2"): up to 6e-5 at these points.
constexpr double k_printed_spiral1 = 1e-4;

void expect_printed(const std::string& pigment, const std::vector<Printed>& points,
                    double tolerance = k_printed) {
    for (const Printed& x : points) EXPECT_NEAR(grey_at(pigment, x.p), x.value, tolerance) << x.p;
}

// a and b as phases: their distance on the unit circle, so 1 and 0 are the same value.
double phase_distance(double a, double b) {
    const double d = std::fabs(a - b);
    return std::fmin(d, 1.0 - d);
}

} // namespace

TEST(SpiralPigment, Spiral2IsWhatPovRayPrints) {
    expect_printed("{type: spiral2, arms: 2}",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.268356264},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.839563847},
                    {{-0.587744535, -0.431683980, 2.070010276}, 0.920587540},
                    {{-2.129373769, -1.717737070, 1.802047442}, 0.072450884},
                    {{1.136460708, -1.703840991, 1.290185941}, 0.090274923},
                    {{1.836520359, -0.400512019, 0.603703826}, 0.821092248},
                    {{-1.609711781, 1.205916464, -0.164486770}, 0.613971174},
                    {{-1.421715358, 1.899731409, -0.910414854}, 0.823631883}});
    expect_printed("{type: spiral2, arms: -3, wave: ramp, frequency: 2, phase: 0.3}",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.368346274},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.433449030},
                    {{-0.587744535, -0.431683980, 2.070010276}, 0.370142072},
                    {{-2.129373769, -1.717737070, 1.802047442}, 0.501453996},
                    {{1.136460708, -1.703840991, 1.290185941}, 0.721913278},
                    {{1.836520359, -0.400512019, 0.603703826}, 0.437606931},
                    {{-1.609711781, 1.205916464, -0.164486770}, 0.729989231},
                    {{-1.421715358, 1.899731409, -0.910414854}, 0.168640703}});
}

TEST(SpiralPigment, OnlyTheIntegerPartOfArmsCountsAsInPovRay) {
    expect_printed("{type: spiral2, arms: 2.5, wave: ramp}",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.865821838},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.419781923},
                    {{-0.587744535, -0.431683980, 2.070010276}, 0.539706230},
                    {{-2.129373769, -1.717737070, 1.802047442}, 0.036225442},
                    {{1.136460708, -1.703840991, 1.290185941}, 0.045137461},
                    {{1.836520359, -0.400512019, 0.603703826}, 0.410546124},
                    {{-1.609711781, 1.205916464, -0.164486770}, 0.306985587},
                    {{-1.421715358, 1.899731409, -0.910414854}, 0.411815941}});
    expect_printed("{type: spiral1, arms: 2.5, wave: ramp}",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.667049050},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.278324395},
                    {{-0.587744535, -0.431683980, 2.070010276}, 0.500859320},
                    {{-2.129373769, -1.717737070, 1.802047442}, 0.253903717},
                    {{1.136460708, -1.703840991, 1.290185941}, 0.525472701},
                    {{1.836520359, -0.400512019, 0.603703826}, 0.915021598},
                    {{-1.609711781, 1.205916464, -0.164486770}, 0.142143190},
                    {{-1.421715358, 1.899731409, -0.910414854}, 0.666882634}},
                   k_printed_spiral1);
}

TEST(SpiralPigment, Spiral2OnTheUnitCircleIsATriangleInTheAngle) {
    // At r = 1, z = 0 the fold of r is 0 and the screw is 1 + θ/2π + 1/4: one arm gives
    // v = 0.5 + asin(sin θ)/π (1 at θ = 90°, where a ramp wraps to 0, and 0 at −90°), the shape
    // first measured. Pigments are single-precision colours, hence 1e-6.
    const double pi = 3.14159265358979323846;
    for (int degrees = -175; degrees < 180; degrees += 5) {
        const double t = degrees * pi / 180;
        const Vec3d p(std::cos(t), std::sin(t), 0);
        EXPECT_LT(phase_distance(grey_at("{type: spiral2, arms: 1, wave: ramp}", p),
                                 0.5 + std::asin(std::sin(t)) / pi),
                  1e-6)
            << degrees;
    }
}
