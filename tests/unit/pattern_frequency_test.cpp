// Frequency and phase act on a pattern's raw value (glint/render/pattern.h), which for gradient,
// marble, wood, radial, spiral1 and spiral2 is not yet wrapped into [0, 1): the values POV-Ray
// 3.7 prints with `#debug` of `function { pigment { PATTERN ramp_wave frequency 1.5 phase 0.1
// color_map { [0 rgb 0] [1 rgb 1] } } }` at six points, to 9 digits. A pattern that wrapped its
// value first gives other values wherever frequency·⌊v⌋ is not whole: gradient and marble at
// x = 1.3 are 0.55 and 0.05.
#include "pigment_probe.h"

#include <gtest/gtest.h>

using glint::Vec3d;
using glint::test::grey_at;

namespace {

struct Printed {
    Vec3d p;
    double gradient, marble, wood, radial, spiral1, spiral2;
};

const std::vector<Printed> k_printed = {
    {{1.3, 0.2, 0.1}, 0.550000012, 0.049980000, 0.072921969, 0.581662059, 0.045796651, 0.154220626},
    {{-1.3, -0.6, 0.5},
     0.150010005,
     0.150010005,
     0.247653157,
     0.937656283,
     0.454082668,
     0.687061012},
    {{0.737410169, 1.450721936, 1.771161393},
     0.206105262,
     0.206105262,
     0.541051030,
     0.319173545,
     0.473215729,
     0.964399397},
    {{-2.825968630, -0.206264074, 2.660140302},
     0.861087084,
     0.861087084,
     0.350189179,
     0.030276045,
     0.625127554,
     0.649996698},
    {{0.893847319, 2.405402951, -2.320764212},
     0.440760970,
     0.440760970,
     0.949136734,
     0.887222111,
     0.798134923,
     0.797946393},
    {{-0.185585713, -1.520563004, 0.262565155},
     0.821621418,
     0.821621418,
     0.397749841,
     0.078101054,
     0.733579516,
     0.237181321}};

// POV-Ray evaluates in single precision (4e-5 at these points, 1.5 times the raw value's
// error); spiral1 runs about 1e-5 per unit of r + z behind its formula (not reproduced,
// docs/povray-compat.md "Spiral2"), 1e-4 here.
constexpr double k_tolerance = 1e-4;

double at(const std::string& type, const Vec3d& p) {
    return grey_at("{type: " + type + ", wave: ramp, frequency: 1.5, phase: 0.1}", p);
}

} // namespace

TEST(PatternFrequency, ActsOnTheUnwrappedValueAsPovRayPrints) {
    for (const Printed& x : k_printed) {
        EXPECT_NEAR(at("gradient, direction: [1, 0, 0]", x.p), x.gradient, k_tolerance) << x.p;
        EXPECT_NEAR(at("marble", x.p), x.marble, k_tolerance) << x.p;
        EXPECT_NEAR(at("wood", x.p), x.wood, k_tolerance) << x.p;
        EXPECT_NEAR(at("radial", x.p), x.radial, k_tolerance) << x.p;
        EXPECT_NEAR(at("spiral1, arms: 2", x.p), x.spiral1, k_tolerance) << x.p;
        EXPECT_NEAR(at("spiral2, arms: 2", x.p), x.spiral2, k_tolerance) << x.p;
    }
}

TEST(PatternFrequency, WithoutFrequencyARawValueOutsideTheUnitWraps) {
    // wood's raw value is r: r = 2.3 renders as 0.3, r = 0.3 as itself (POV-Ray's ramp_wave,
    // measured at 200 points).
    const std::string wood = "{type: wood, wave: ramp}";
    EXPECT_NEAR(grey_at(wood, {2.3, 0, 0}), 0.3, 1e-6);
    EXPECT_NEAR(grey_at(wood, {0, 0.3, 5}), 0.3, 1e-6);
    EXPECT_NEAR(grey_at("{type: marble, wave: ramp}", {-1.25, 0, 0}), 0.75, 1e-6);
}
