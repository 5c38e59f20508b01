// The ripples and waves patterns as pigments (plugins/texture/ripples.cpp, waves.cpp) against
// the values POV-Ray 3.7 prints for the same points: `#debug` of
// `function { pigment { ripples MODIFIERS color_map { [0 rgb 0] [1 rgb 1] } } }` (and waves) at
// points P_k = (2.3 sin 1.7k, 1.9 cos 0.9k, 2.1 sin(0.37k + 1)), printed to 9 digits.
#include "pigment_probe.h"

#include <gtest/gtest.h>

using namespace glint;
using glint::test::make_pigment;

namespace {

const std::string k_plugins = GLINT_PLUGIN_DIR;

struct Printed {
    Vec3d p;
    double ripples, waves;
};

void expect_printed(const std::string& modifiers, const std::vector<Printed>& points) {
    PluginRegistry registry({k_plugins});
    const TexturePtr ripples = make_pigment("{type: ripples" + modifiers + "}", registry);
    const TexturePtr waves = make_pigment("{type: waves" + modifiers + "}", registry);
    for (const Printed& x : points) {
        TextureContext c;
        c.position = x.p;
        // The centres are known to six digits (docs/povray-compat.md "Ripples"): 2e-5 covers
        // their error through sin(2π·2·r) and POV-Ray's 9-digit print.
        EXPECT_NEAR(ripples->eval(c).band[0], x.ripples, 2e-5) << x.p;
        EXPECT_NEAR(waves->eval(c).band[0], x.waves, 2e-5) << x.p;
    }
}

} // namespace

TEST(WavePigment, RipplesAndWavesAreWhatPovRayPrints) {
    expect_printed("", {{{0.000000000, 1.900000000, 1.767089068}, 0.371225804, 0.482504845},
                        {{2.280829064, 1.181058940, 2.057806929}, 0.682723761, 0.374161333},
                        {{-0.587744535, -0.431683980, 2.070010276}, 0.243131787, 0.348083496},
                        {{-2.129373769, -1.717737070, 1.802047442}, 0.643990874, 0.474782735},
                        {{1.136460708, -1.703840991, 1.290185941}, 0.480838478, 0.529420197},
                        {{1.836520359, -0.400512019, 0.603703826}, 0.323063970, 0.642115772}});
}

TEST(WavePigment, FrequencyAndPhaseActInsideTheWavesAndAgainAfter) {
    // POV-Ray: frequency 2 phase 0.3 (and global_settings number_of_waves 10).
    expect_printed(", frequency: 2, phase: 0.3",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.538401783, 0.364104033},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.297360420, 0.364540100},
                    {{-0.587744535, -0.431683980, 2.070010276}, 0.288513124, 0.377054423},
                    {{-2.129373769, -1.717737070, 1.802047442}, 0.073907420, 0.721810579},
                    {{1.136460708, -1.703840991, 1.290185941}, 0.826341510, 0.406532049},
                    {{1.836520359, -0.400512019, 0.603703826}, 0.067689791, 0.358401179}});
}

TEST(WavePigment, NumberOfWavesLeavesThePigmentAsItIs) {
    // POV-Ray: global_settings number_of_waves 5 prints the values of the first test.
    expect_printed(", number_of_waves: 5",
                   {{{0.000000000, 1.900000000, 1.767089068}, 0.371225804, 0.482504845},
                    {{2.280829064, 1.181058940, 2.057806929}, 0.682723761, 0.374161333}});
}
