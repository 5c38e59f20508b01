// POV-Ray's warps (glint/render/warp.h) against the points POV-Ray 3.7.0.10 evaluates: for each
// warp and world point, `#debug` of
// `function { pigment { function { (x + 50) / 100 } color_map { [0 rgb 0] [1 rgb 1] } WARP } }`
// and its y and z twins printed the pattern-space point (to about 3e-6: the colour is a float).
#include "glint/render/warp.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using glint::Vec3d;
using glint::WarpStep;
using K = WarpStep::Kind;

Vec3d V(double x, double y, double z) {
    return Vec3d(x, y, z);
}

Vec3d unit(const Vec3d& v) {
    return v / v.length();
}

WarpStep repeat(const Vec3d& width, const Vec3d& offset = V(0, 0, 0),
                const Vec3d& flip = V(0, 0, 0)) {
    WarpStep s;
    s.kind = K::repeat;
    s.vector = width;
    s.offset = offset;
    s.flip = flip;
    return s;
}

WarpStep hole(const Vec3d& centre, double radius, double strength = 1.0, double falloff = 2.0,
              bool inverse = false, const Vec3d& cell = V(0, 0, 0)) {
    WarpStep s;
    s.kind = K::black_hole;
    s.vector = centre;
    s.radius = radius;
    s.strength = strength;
    s.falloff = falloff;
    s.inverse_hole = inverse;
    s.offset = cell;
    return s;
}

WarpStep mapping(K kind, const Vec3d& orientation, double dist_exp = 0.0,
                 double major_radius = 1.0) {
    WarpStep s;
    s.kind = kind;
    s.vector = orientation;
    s.dist_exp = dist_exp;
    s.major_radius = major_radius;
    return s;
}

WarpStep planar(const Vec3d& normal, double distance) {
    WarpStep s;
    s.kind = K::planar;
    s.vector = normal;
    s.distance = distance;
    return s;
}

WarpStep cubic() {
    WarpStep s;
    s.kind = K::cubic;
    return s;
}

struct Case {
    const char* pov; // the warp as POV-Ray read it
    WarpStep step;
    Vec3d world;
    Vec3d expected; // printed by POV-Ray
};

const Case k_cases[] = {
    {"repeat 2*x", repeat(V(2, 0, 0)), {1, 2, 3}, {0.999999046, 1.999998093, 2.999997139}},
    {"repeat 2*x", repeat(V(2, 0, 0)), {3, 2, 3}, {0.999999046, 1.999998093, 2.999997139}},
    {"repeat 2*x", repeat(V(2, 0, 0)), {-1, 2, 3}, {0.999999046, 1.999998093, 2.999997139}},
    {"repeat 2*x", repeat(V(2, 0, 0)), {-3.5, 0, 0}, {0.499999523, 0.000000000, 0.000000000}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {0.3, 0.4, 0.5},
     {0.300002098, 0.400000811, 0.499999523}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {2.3, 0.4, 0.5},
     {1.800000668, -0.200000405, 0.800001621}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {4.3, 0.4, 0.5},
     {0.499999523, 0.800001621, 1.099997759}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {-0.3, 0.4, 0.5},
     {0.199997425, -0.600001216, 0.199997425}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {-1.7, 0.4, 0.5},
     {1.599997282, -0.600001216, 0.199997425}},
    {"repeat 2*x offset <0.1,0.2,0.3> flip <1,1,0>",
     repeat(V(2, 0, 0), V(0.1, 0.2, 0.3), V(1, 1, 0)),
     {-2.3, 0.4, 0.5},
     {1.499998569, 0.000000000, -0.099998713}},
    {"repeat 2*y flip <1,1,1>",
     repeat(V(0, 2, 0), V(0, 0, 0), V(1, 1, 1)),
     {0.3, 2.4, 0.5},
     {-0.299999118, 1.599997282, -0.499999523}},
    {"repeat 2*y flip <1,1,1>",
     repeat(V(0, 2, 0), V(0, 0, 0), V(1, 1, 1)),
     {0.3, 0.4, 0.5},
     {0.300002098, 0.400000811, 0.499999523}},
    {"repeat -2*x", repeat(V(-2, 0, 0)), {2.3, 0, 0}, {-1.699998975, 0.000000000, 0.000000000}},
    {"repeat -2*x", repeat(V(-2, 0, 0)), {-0.3, 0, 0}, {-0.299999118, 0.000000000, 0.000000000}},
    {"repeat -2*x flip x",
     repeat(V(-2, 0, 0), V(0, 0, 0), V(1, 0, 0)),
     {-2.3, 0, 0},
     {-1.699998975, 0.000000000, 0.000000000}},
    {"repeat 0.5*z offset x",
     repeat(V(0, 0, 0.5), V(1, 0, 0)),
     {0, 0, 1.2},
     {1.999998093, 0.000000000, 0.199997425}},
    {"black_hole <0,0,0>, 1",
     hole(V(0, 0, 0), 1),
     {0.5, 0, 0},
     {0.625002384, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1",
     hole(V(0, 0, 0), 1),
     {0.25, 0, 0},
     {0.390625000, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1",
     hole(V(0, 0, 0), 1),
     {0.75, 0, 0},
     {0.796872377, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1",
     hole(V(0, 0, 0), 1),
     {0.3, 0.4, 0},
     {0.375002623, 0.499999523, 0.000000000}},
    {"black_hole <0,0,0>, 1",
     hole(V(0, 0, 0), 1),
     {1.2, 0, 0},
     {1.200002432, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1",
     hole(V(0, 0, 0), 1, 1, 1),
     {0.5, 0, 0},
     {0.749999285, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1",
     hole(V(0, 0, 0), 1, 1, 1),
     {0.3, 0.4, 0},
     {0.449997187, 0.599998236, 0.000000000}},
    {"black_hole <0,0,0>, 1 strength 0.5",
     hole(V(0, 0, 0), 1, 0.5),
     {0.25, 0, 0},
     {0.320315361, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 strength 0.5",
     hole(V(0, 0, 0), 1, 0.5),
     {0.3, 0.4, 0},
     {0.337499380, 0.449997187, 0.000000000}},
    {"black_hole <0,0,0>, 1 inverse",
     hole(V(0, 0, 0), 1, 1, 2, true),
     {0.5, 0, 0},
     {0.375002623, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 inverse",
     hole(V(0, 0, 0), 1, 1, 2, true),
     {0.25, 0, 0},
     {0.109374523, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 inverse",
     hole(V(0, 0, 0), 1, 1, 2, true),
     {0.3, 0.4, 0},
     {0.225001574, 0.300002098, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1 strength 3",
     hole(V(0, 0, 0), 1, 3, 1),
     {0.5, 0, 0},
     {0.999999046, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1 strength 3",
     hole(V(0, 0, 0), 1, 3, 1),
     {0.25, 0, 0},
     {0.499999523, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1 strength 3",
     hole(V(0, 0, 0), 1, 3, 1),
     {0.75, 0, 0},
     {1.312500238, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1 strength 3 inverse",
     hole(V(0, 0, 0), 1, 3, 1, true),
     {0.5, 0, 0},
     {0.000000000, 0.000000000, 0.000000000}},
    {"black_hole <0,0,0>, 1 falloff 1 strength 3 inverse",
     hole(V(0, 0, 0), 1, 3, 1, true),
     {0.75, 0, 0},
     {0.187498331, 0.000000000, 0.000000000}},
    {"black_hole <0.5,0.5,0>, 0.4 repeat <1,1,0>",
     hole(V(0.5, 0.5, 0), 0.4, 1, 2, false, V(1, 1, 0)),
     {1.6, 0.5, 0},
     {1.656252146, 0.499999523, 0.000000000}},
    {"black_hole <0.5,0.5,0>, 0.4 repeat <1,1,0>",
     hole(V(0.5, 0.5, 0), 0.4, 1, 2, false, V(1, 1, 0)),
     {-0.4, 1.7, 0.3},
     {-0.399583578, 1.700836420, 0.301253796}},
    {"black_hole <0.5,0.5,0>, 0.4 repeat <1,1,0>",
     hole(V(0.5, 0.5, 0), 0.4, 1, 2, false, V(1, 1, 0)),
     {0.6, 0.5, 0},
     {0.656247139, 0.499999523, 0.000000000}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {0.3, 0.4, 0.5},
     {0.163990259, 0.691390038, 0.707107782}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {-0.3, 0.4, -0.5},
     {0.663989782, 0.691390038, 0.707107782}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {0.3, -0.4, -0.5},
     {0.836008787, 0.308609009, 0.707107782}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {2, 1, 0.5},
     {0.038987398, 0.643759966, 2.291285992}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {0, 0, -2},
     {0.749999285, 0.499999523, 1.999998093}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {0, 2, 0},
     {0.000000000, 0.999999046, 1.999998093}},
    {"spherical",
     mapping(K::spherical, V(0, 0, 1)),
     {0, 0, 0},
     {0.000000000, 0.000000000, 0.000000000}},
    {"spherical dist_exp 1",
     mapping(K::spherical, V(0, 0, 1), 1),
     {0.3, 0.4, 0.5},
     {0.115960836, 0.488883257, 0.707107782}},
    {"spherical dist_exp 1",
     mapping(K::spherical, V(0, 0, 1), 1),
     {2, 1, 0.5},
     {0.089335442, 1.475036144, 2.291285992}},
    {"spherical dist_exp 1",
     mapping(K::spherical, V(0, 0, 1), 1),
     {0, 0, -2},
     {1.499998569, 0.999999046, 1.999998093}},
    {"spherical orientation y dist_exp 1",
     mapping(K::spherical, V(0, 1, 0), 1),
     {0.3, 0.4, 0.5},
     {0.115960836, -0.707107782, 0.488883257}},
    {"spherical orientation y dist_exp 1",
     mapping(K::spherical, V(0, 1, 0), 1),
     {2, 1, 0.5},
     {0.089335442, -2.291288972, 1.475036144}},
    {"spherical orientation x",
     mapping(K::spherical, V(1, 0, 0)),
     {0.3, 0.4, 0.5},
     {0.707107782, 0.691390038, -0.163990259}},
    {"spherical orientation x",
     mapping(K::spherical, V(1, 0, 0)),
     {2, 1, 0.5},
     {2.291285992, 0.643759966, -0.038990378}},
    {"spherical orientation <1,1,0>",
     mapping(K::spherical, unit(V(1, 1, 0))),
     {0.3, 0.4, 0.5},
     {0.615960360, -0.011113286, 0.372928381}},
    {"spherical orientation <1,1,0>",
     mapping(K::spherical, unit(V(1, 1, 0))),
     {2, 1, 0.5},
     {1.647752523, -1.164978743, 0.427639484}},
    {"spherical orientation <1,1,0>",
     mapping(K::spherical, unit(V(1, 1, 0))),
     {0, 0, 2},
     {1.590991020, -1.060658693, 0.176775455}},
    {"spherical orientation <1,2,3>",
     mapping(K::spherical, unit(V(1, 2, 3))),
     {0.3, 0.4, 0.5},
     {0.408124924, 0.361162424, 0.892680883}},
    {"spherical orientation <1,2,3>",
     mapping(K::spherical, unit(V(1, 2, 3))),
     {2, 1, 0.5},
     {0.664472580, -0.536537170, 2.170801163}},
    {"spherical orientation -z",
     mapping(K::spherical, V(0, 0, -1)),
     {0.3, 0.4, 0.5},
     {-0.163990259, -0.691387057, -0.707107782}},
    {"spherical orientation -z",
     mapping(K::spherical, V(0, 0, -1)),
     {2, 1, 0.5},
     {-0.038990378, -0.643759966, -2.291288972}},
    {"cylindrical",
     mapping(K::cylindrical, V(0, 0, 1)),
     {0.3, 0.4, 0.5},
     {0.163990259, 0.400000811, 0.583094358}},
    {"cylindrical",
     mapping(K::cylindrical, V(0, 0, 1)),
     {0.3, -0.4, -0.5},
     {0.836008787, -0.400000811, 0.583094358}},
    {"cylindrical",
     mapping(K::cylindrical, V(0, 0, 1)),
     {2, 1, 0.5},
     {0.038987398, 0.999999046, 2.061551809}},
    {"cylindrical",
     mapping(K::cylindrical, V(0, 0, 1)),
     {0, 2, 0},
     {0.000000000, 1.999998093, 0.000000000}},
    {"cylindrical dist_exp 1",
     mapping(K::cylindrical, V(0, 0, 1), 1),
     {0.3, 0.4, 0.5},
     {0.095623732, 0.400000811, 0.583094358}},
    {"cylindrical dist_exp 1",
     mapping(K::cylindrical, V(0, 0, 1), 1),
     {2, 1, 0.5},
     {0.080376863, 0.999999046, 2.061551809}},
    {"cylindrical orientation y dist_exp 2",
     mapping(K::cylindrical, V(0, 1, 0), 2),
     {0.3, 0.4, 0.5},
     {0.055754185, -0.583094358, 0.400000811}},
    {"cylindrical orientation y dist_exp 2",
     mapping(K::cylindrical, V(0, 1, 0), 2),
     {2, 1, 0.5},
     {0.165706873, -2.061551809, 0.999999046}},
    {"cylindrical orientation y dist_exp 2",
     mapping(K::cylindrical, V(0, 1, 0), 2),
     {0, 2, 0},
     {0.000000000, 1.999998093, 0.000000000}},
    {"cylindrical orientation y dist_exp 2",
     mapping(K::cylindrical, V(0, 1, 0), 2),
     {1, 0, 0},
     {0.000000000, -0.999999046, 0.000000000}},
    {"toroidal",
     mapping(K::toroidal, V(0, 0, 1)),
     {0.3, 0.4, 0.5},
     {0.163990259, 0.878292322, 0.577759743}},
    {"toroidal",
     mapping(K::toroidal, V(0, 0, 1)),
     {-0.3, 0.4, -0.5},
     {0.663989782, 0.878292322, 0.577759743}},
    {"toroidal",
     mapping(K::toroidal, V(0, 0, 1)),
     {2, 1, 0.5},
     {0.038987398, 0.620251894, 1.458388567}},
    {"toroidal",
     mapping(K::toroidal, V(0, 0, 1)),
     {0, 0, 2},
     {0.249999762, 0.499999523, 0.999999046}},
    {"toroidal",
     mapping(K::toroidal, V(0, 0, 1)),
     {0, 2, 0},
     {0.000000000, 1.999998093, 0.000000000}},
    {"toroidal dist_exp 1",
     mapping(K::toroidal, V(0, 0, 1), 1),
     {0.3, 0.4, 0.5},
     {0.094747543, 0.507444143, 0.577759743}},
    {"toroidal dist_exp 1",
     mapping(K::toroidal, V(0, 0, 1), 1),
     {2, 1, 0.5},
     {0.056862831, 0.904566050, 1.458388567}},
    {"toroidal major_radius 2",
     mapping(K::toroidal, V(0, 0, 1), 0, 2),
     {0.3, 0.4, 0.5},
     {0.163990259, 0.956207514, 1.472282410}},
    {"toroidal major_radius 2",
     mapping(K::toroidal, V(0, 0, 1), 0, 2),
     {2, 1, 0.5},
     {0.038987398, 0.740218163, 1.001894474}},
    {"toroidal major_radius 2",
     mapping(K::toroidal, V(0, 0, 1), 0, 2),
     {1, 0, 0},
     {0.000000000, 0.000000000, 0.999999046}},
    {"toroidal orientation y dist_exp 1 major_radius 2",
     mapping(K::toroidal, V(0, 1, 0), 1, 2),
     {0.3, 0.4, 0.5},
     {0.241440535, -1.472282410, 1.407814026}},
    {"toroidal orientation y dist_exp 1 major_radius 2",
     mapping(K::toroidal, V(0, 1, 0), 1, 2),
     {2, 1, 0.5},
     {0.039064884, -1.001891494, 0.741618872}},
    {"planar", planar(V(0, 0, 1), 0), {0.3, 0.4, 0.5}, {0.300002098, 0.400000811, 0.000000000}},
    {"planar", planar(V(0, 0, 1), 0), {-0.3, 0.4, -0.5}, {-0.299999118, 0.400000811, 0.000000000}},
    {"planar y, 0.5",
     planar(V(0, 1, 0), 0.5),
     {0.3, 0.4, 0.5},
     {0.300002098, -0.499999523, 0.400000811}},
    {"planar y, 0.5",
     planar(V(0, 1, 0), 0.5),
     {2, 1, 0.5},
     {1.999998093, -0.499999523, 0.999999046}},
    {"planar <1,1,0>, 0.2",
     planar(unit(V(1, 1, 0)), 0.2),
     {0.3, 0.4, 0.5},
     {0.353550911, 0.141423941, 0.070708990}},
    {"planar <1,1,0>, 0.2",
     planar(unit(V(1, 1, 0)), 0.2),
     {-0.3, 0.4, -0.5},
     {-0.070711970, 0.141423941, 0.494974852}},
    {"planar <1,1,0>, 0.2",
     planar(unit(V(1, 1, 0)), 0.2),
     {2, 1, 0.5},
     {1.555633545, 0.565683842, -0.707107782}},
    {"planar <1,1,0>, 0.2",
     planar(unit(V(1, 1, 0)), 0.2),
     {0, 0, 0},
     {0.141423941, -0.141420960, 0.000000000}},
    {"cubic", cubic(), {0.3, 0.4, 0.5}, {0.449997187, 0.633335114, 0.499999523}},
    {"cubic", cubic(), {-0.3, 0.4, -0.5}, {0.950002670, 0.633335114, 0.499999523}},
    {"cubic", cubic(), {2, 1, 0.5}, {0.593751669, 0.583332777, 1.999998093}},
    {"cubic", cubic(), {0.2, 1, 0.3}, {0.400000811, 0.783336163, 0.999999046}},
    {"cubic", cubic(), {0.2, -1, 0.3}, {0.400000811, 0.216668844, 0.999999046}},
    {"cubic", cubic(), {-1, 0.2, 0.3}, {0.162500143, 0.533330441, 0.999999046}},
    {"cubic", cubic(), {1, 0.2, 0.3}, {0.587499142, 0.533330441, 0.999999046}},
    {"cubic", cubic(), {0.2, 0.3, -1}, {0.849997997, 0.550001860, 0.999999046}},
    {"cubic", cubic(), {0.2, 0.3, 1}, {0.400000811, 0.550001860, 0.999999046}},
    {"cubic", cubic(), {1, 1, 0.3}, {0.587499142, 0.666666031, 0.999999046}},
    {"cubic", cubic(), {1, 0.3, 1}, {0.499999523, 0.550001860, 0.999999046}},
    {"cubic", cubic(), {0.3, 1, 1}, {0.412499905, 0.666666031, 0.999999046}},
    {"cubic", cubic(), {-1, -1, 0.3}, {0.162500143, 0.333333015, 0.999999046}},
    {"cubic", cubic(), {-1, 0.3, -1}, {0.000000000, 0.550001860, 0.999999046}},
    {"cubic", cubic(), {0.3, 1, -1}, {0.412499905, 0.999999046, 0.999999046}},
    {"cubic", cubic(), {0.3, -1, -1}, {0.412499905, 0.000000000, 0.999999046}},
};

TEST(Warp, EveryWarpMovesThePointAsPovRayDoes) {
    for (const Case& c : k_cases) {
        const Vec3d q = glint::warp_point(c.step, c.world);
        const std::string where = std::string(c.pov) + " at <" + std::to_string(c.world.x) + ", " +
                                  std::to_string(c.world.y) + ", " + std::to_string(c.world.z) +
                                  ">";
        EXPECT_NEAR(q.x, c.expected.x, 4e-6) << where;
        EXPECT_NEAR(q.y, c.expected.y, 4e-6) << where;
        EXPECT_NEAR(q.z, c.expected.z, 4e-6) << where;
    }
}

TEST(Warp, WarpsAndTransformsApplyInTheOrderWritten) {
    // POV-Ray: `warp { repeat 2*x } translate 0.5*x` evaluates 2.2 at 1.7 (the translate is
    // undone first), `translate 0.5*x warp { repeat 2*x }` at -0.3 (the repeat first).
    WarpStep shift;
    shift.kind = K::transform;
    shift.inverse = glint::Mat4d().setTranslation(V(-0.5, 0, 0));
    const glint::WarpList repeat_then_translate = {repeat(V(2, 0, 0)), shift};
    const glint::WarpList translate_then_repeat = {shift, repeat(V(2, 0, 0))};
    EXPECT_NEAR(glint::warp_point(repeat_then_translate, V(2.2, 0, 0)).x, 1.700001955, 4e-6);
    EXPECT_NEAR(glint::warp_point(translate_then_repeat, V(2.2, 0, 0)).x, -0.299999118, 4e-6);
}

TEST(Warp, AStepThatOverflowsLeavesThePointAsItWas) {
    // pow(1e200, 2) overflows; 1e10 over a repeat 1e-300 wide is infinite.
    const glint::WarpList far = {mapping(K::spherical, V(0, 0, 1), 2.0)};
    EXPECT_EQ(glint::warp_point(far, V(1e200, 0, 0)), V(1e200, 0, 0));
    const glint::WarpList thin = {repeat(V(1e-300, 0, 0))};
    EXPECT_EQ(glint::warp_point(thin, V(1e10, 4, 5)), V(1e10, 4, 5));
}

TEST(Warp, DegeneratePointsStayFinite) {
    // Where POV-Ray's u or v is not a number (the cubic warp at the origin, the torus on its
    // major circle), glint's point is finite: the origin kept, v = 0.5 on the circle.
    const Vec3d origin = glint::warp_point(cubic(), V(0, 0, 0));
    EXPECT_EQ(origin, V(0, 0, 0));
    const Vec3d circle = glint::warp_point(mapping(K::toroidal, V(0, 0, 1)), V(1, 0, 0));
    EXPECT_EQ(circle, V(0, 0.5, 0));
    const Vec3d centre = glint::warp_point(hole(V(1, 2, 3), 0.5), V(1, 2, 3));
    EXPECT_EQ(centre, V(1, 2, 3));
}

} // namespace
