// Extreme cases of the quadric and poly solids (docs/extremes.md "Quadrics and polys"): grazing
// rays at the silhouette of a quadric sphere and of the manual's quartic torus, rays along the
// axis of an infinite cylinder and a paraboloid (the vanishing t² term), and both far from the
// camera, through the real Embree user geometry. Every value is checked against a closed form.
#include "extremes.h"

using namespace glint;
using namespace glint::extremes;

namespace {

const std::string k_unit_sphere = "coefficients: [1, 1, 1, 0, 0, 0, 0, 0, 0, -1]";
const std::string k_manual_torus =
    "type: poly, order: 4, coefficients: [1, 0, 0, 0, 2, 0, 0, 2, 0, -104, 0, 0, 0, 0, 0, 0, 0, "
    "0, 0, 0, 1, 0, 0, 2, 0, 56, 0, 0, 0, 0, 1, 0, -104, 0, 784]";

} // namespace

TEST(Polys, QuadricSphereGrazingSilhouetteNearAndFar) {
    // The unit sphere as a quadric, 10 and 1e6 away: a ray along −z at height h meets it at
    // t = D − √(1 − h²) for |h| < 1 and misses beyond, 1e-6 either side of the silhouette.
    for (const double far : {10.0, 1e6}) {
        auto rs = scene_with("{type: quadric, " + k_unit_sphere +
                             ", transform: [{translate: [0, 0, " + std::to_string(-far) + "]}]}");
        RayCounters counters;
        for (const double h : {0.0, 0.5, 0.999999, -0.999999, 1.000001, -1.000001}) {
            const Hit hit = rs->accel->intersect(ray_from({0, h, 0}, {0, 0, -1}), counters);
            ASSERT_EQ(hit.valid(), std::fabs(h) < 1.0) << far << " " << h;
            if (hit.valid()) {
                EXPECT_NEAR(hit.precise_position.z, -far + std::sqrt(1.0 - h * h), 4e-16 * far)
                    << far << " " << h;
            }
        }
        EXPECT_EQ(counters.invalid, 0u);
    }
}

TEST(Polys, AlongTheAxisOfAnInfiniteCylinderAndAParaboloid) {
    // x² + y² − 1 (Cylinder_Z): a ray along z inside or outside never crosses it; across it the
    // crossing is exact. x² + z² − y opened downward (shapes.inc Paraboloid_Y turned over) 10
    // below: straight down onto its vertex, where the t² term vanishes, at t = 10 exactly.
    auto cyl = scene_with("{type: quadric, coefficients: [1, 1, 0, 0, 0, 0, 0, 0, 0, -1]}");
    RayCounters counters;
    EXPECT_FALSE(cyl->accel->intersect(ray_from({0.5, 0, 0}, {0, 0, -1}), counters).valid());
    EXPECT_FALSE(cyl->accel->intersect(ray_from({2, 0, 0}, {0, 0, -1}), counters).valid());
    Hit hit = cyl->accel->intersect(ray_from({0, 0, 0}, {1, 0, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_EQ(hit.precise_position.x, 1.0);
    auto par = scene_with("{type: quadric, coefficients: [1, 0, 1, 0, 0, 0, 0, -1, 0, 0], "
                          "transform: [{translate: [0, -10, 0]}]}");
    hit = par->accel->intersect(ray_from({0, 0, 0}, {0, -1, 0}), counters);
    ASSERT_TRUE(hit.valid());
    EXPECT_EQ(hit.precise_position.y, -10.0);
    EXPECT_NEAR(hit.geometric_normal.y, -1.0, 1e-6);
    EXPECT_EQ(counters.invalid, 0u);
}

TEST(Polys, QuarticTorusGrazingTheTopOfItsTubeNearAndFar) {
    // The manual's torus (R = √40, r = √12) lying in the xz plane, D = 30 or 1e5 along z: a ray
    // along −z over x = R at height h meets the outer wall at z = √(ρ² − R²), ρ = R + √(r² − h²),
    // for h < r, and misses at h > r, 1e-6·r either side of the tube's top.
    const double big_r = std::sqrt(40.0), r = std::sqrt(12.0);
    for (const double far : {30.0, 1e5}) {
        auto rs = scene_with("{" + k_manual_torus + ", transform: [{translate: [0, 0, " +
                             std::to_string(-far) + "]}]}");
        RayCounters counters;
        for (const double k : {0.0, 0.5, 0.999999, 1.000001}) {
            const double h = k * r;
            const Hit hit = rs->accel->intersect(ray_from({big_r, h, 0}, {0, 0, -1}), counters);
            ASSERT_EQ(hit.valid(), k < 1.0) << far << " " << k;
            if (!hit.valid()) continue;
            const double rho = big_r + std::sqrt((r - h) * (r + h));
            const double z = -far + std::sqrt((rho - big_r) * (rho + big_r));
            EXPECT_NEAR(hit.precise_position.z, z, 1e-9 * (1.0 + far / 1e3)) << far << " " << k;
        }
        EXPECT_EQ(counters.invalid, 0u);
    }
}
