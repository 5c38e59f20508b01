// Whitted white furnace (numerics.md §7 case 18): under background radiance 1 everywhere, with
// only lossless dielectrics (ior 1.5, T = 1) and perfect mirrors, Fresnel splits energy without
// loss, so every pixel tends to 1 as the depth grows, never exceeds it, and never decreases
// with depth. What is missing at depth D is what the depth cap cut off.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

Film furnace(int depth) {
    return render_yaml("glint: 1\nimage: {resolution: [40, 30]}\n"
                       "camera: {position: [0, 0.3, 6], look_at: [0, 0, 0], fov: 40}\n"
                       "background: 1\n"
                       "materials:\n"
                       "  glass: {type: hall, preset: glass, ior: 1.5}\n"
                       "  mirror: {type: hall, preset: mirror}\n"
                       "shapes:\n"
                       "  - {type: sphere, center: [-1.1, 0, 0], radius: 1, material: glass}\n"
                       "  - {type: sphere, center: [1.1, 0, 0], radius: 1, material: mirror}\n"
                       "  - {type: sphere, center: [0, 0.2, -2.5], radius: 0.8, material: glass}\n"
                       "integrator: {type: whitted, adc_bailout: 0, max_depth: " +
                       std::to_string(depth) + "}\n")
        .film;
}

} // namespace

TEST(Furnace, LosslessSceneTendsToOneAndNeverExceedsIt) {
    std::vector<Film> films;
    for (int depth : {1, 2, 4, 8, 24}) films.push_back(furnace(depth));
    for (std::size_t k = 0; k < films.size(); ++k) {
        EXPECT_EQ(nonfinite_values(films[k]), 0u);
        for (std::size_t i = 0; i < films[k].rgb.size(); ++i) {
            EXPECT_LE(films[k].rgb[i], 1.0f + 1e-5f) << k << " " << i;
            if (k > 0) {
                EXPECT_GE(films[k].rgb[i], films[k - 1].rgb[i] - 1e-6f) << k << " " << i;
            }
        }
    }
    // At depth 24 the loss is what paths longer than 24 bounces carry: measured 0 in the mean
    // (to float) and 2.4e-7 at the worst pixel; asserted to 1e-6 and 1e-5.
    double sum = 0.0, worst = 1.0;
    for (float v : films.back().rgb) {
        sum += v;
        worst = std::min(worst, double(v));
    }
    EXPECT_GT(sum / double(films.back().rgb.size()), 1.0 - 1e-6);
    EXPECT_GT(worst, 1.0 - 1e-5);
    // Depth 1 loses much more: a glass sphere needs two bounces to let light through.
    double sum1 = 0.0;
    for (float v : films.front().rgb) sum1 += v;
    EXPECT_LT(sum1 / double(films.front().rgb.size()),
              sum / double(films.back().rgb.size()) - 0.01);
}

// The same furnace for the `pbr` material: under background radiance 1 and ambient light 1 (a
// white diffuser returns exactly 1 there), white spheres of every metalness and roughness
// return at most 1 anywhere: the ambient light is scattered by the diffuse weight
// (1 − metallic)(1 − E_d(N·V)) and the scene mirrored by F(N·V)(1 − roughness)², and
// E_d ≥ F_d. (The light-from-a-direction half of the furnace is the hemispherical integral of
// PbrMaterial.NeverReturnsMoreThanArrivesFromALight.) Sphere centres lie on pixel centres, where
// N = V: the rough dielectric returns 1 − E_d(1) = 1 − F0 = 0.96 (Karis's fit is below Schlick's
// F0 = 0.04 there), the polished metal mirrors the background: 1.
TEST(Furnace, PbrWhiteSpheresNeverExceedAWhiteDiffuser) {
    std::string shapes, materials;
    int i = 0;
    for (const char* metallic : {"0", "1"})
        for (const char* roughness : {"0", "0.3", "0.6", "1"}) {
            const std::string name = "m" + std::to_string(i);
            materials += "  " + name + ": {type: pbr, base_color: 1, metallic: " + metallic +
                         ", roughness: " + roughness + "}\n";
            shapes += "  - {type: sphere, center: [" + std::to_string(-3.5 + i) +
                      ", 0, 0], radius: 0.45, material: " + name + "}\n";
            ++i;
        }
    const Film f = render_yaml("glint: 1\nimage: {resolution: [72, 9]}\n"
                               "camera: {type: orthographic, height: 1, position: [0, 0, 5], "
                               "look_at: [0, 0, 0]}\n"
                               "background: 1\n"
                               "materials:\n" +
                               materials + "shapes:\n" + shapes +
                               "integrator: {type: whitted, adc_bailout: 0, max_depth: 8, "
                               "ambient: 1}\n")
                       .film;
    EXPECT_EQ(nonfinite_values(f), 0u);
    float worst = 0.0f;
    for (float v : f.rgb) worst = std::max(worst, v);
    EXPECT_LE(worst, 1.0f + 1e-5f);
    // Centre pixels: sphere k at x = −3.5 + k is pixel column 4 + 9k, row 4.
    EXPECT_NEAR(f.pixel(4 + 9 * 3, 4)[1], 0.96, 1e-5); // dielectric, roughness 1
    EXPECT_NEAR(f.pixel(4 + 9 * 4, 4)[1], 1.0, 1e-5);  // metal, roughness 0
}
