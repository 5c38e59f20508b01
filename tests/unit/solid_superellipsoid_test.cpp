// The superellipsoid (solid_superellipsoid.cpp) in closed form: e = n = 1 is the unit sphere,
// small exponents approach the box [−1, 1]³ and, with e = 1, the cylinder along z; against a
// dense scan of the implicit function for random rays.
#include "glint/geometry/solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace glint;

namespace {

SolidShape superellipsoid(double e, double n) {
    SolidShape s;
    s.kind = SolidKind::superellipsoid;
    s.r0 = e;
    s.r1 = n;
    return s;
}

// The manual's implicit function minus 1, in long double.
long double implicit(double e, double n, const Vec3d& p) {
    const long double xy = std::pow(std::fabs((long double)p.x), 2.0L / e) +
                           std::pow(std::fabs((long double)p.y), 2.0L / e);
    return std::pow(xy, (long double)e / n) + std::pow(std::fabs((long double)p.z), 2.0L / n) -
           1.0L;
}

} // namespace

TEST(Superellipsoid, ExponentsOneAreTheUnitSphere) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const SolidShape s = superellipsoid(1.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const Vec3d o(3 * u(rng), 3 * u(rng), 3 * u(rng) - 4.0);
        const Vec3d d = (Vec3d(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)) - o).normalized();
        // |o + t d|² = 1: t = −b ± √(b² − c) with b = o·d, c = |o|² − 1.
        const double b = o.dot(d), c = o.dot(o) - 1.0, disc = b * b - c;
        ASSERT_GT(disc, 0.0);
        const CrossingList x = solid_crossings(s, o, d);
        ASSERT_EQ(x.count, 2) << "ray " << i;
        EXPECT_NEAR(x.at[0].t, -b - std::sqrt(disc), 1e-10);
        EXPECT_NEAR(x.at[1].t, -b + std::sqrt(disc), 1e-10);
        for (int k = 0; k < 2; ++k) {
            const Vec3d p = o + d * x.at[k].t;
            EXPECT_NEAR((x.at[k].normal - p).length(), 0.0, 1e-9);
        }
    }
}

TEST(Superellipsoid, SmallExponentsApproachTheBox) {
    // e = n = 0.01: at (0.3, 0.2) the surface is |z|^200 = 1 − 0.3^200 − …, z = 1 to 1e−100.
    const SolidShape s = superellipsoid(0.01, 0.01);
    const CrossingList x = solid_crossings(s, {0.3, 0.2, 5.0}, {0, 0, -1});
    ASSERT_EQ(x.count, 2);
    EXPECT_NEAR(x.at[0].t, 4.0, 1e-11);
    EXPECT_NEAR(x.at[1].t, 6.0, 1e-11);
    EXPECT_NEAR((x.at[0].normal - Vec3d(0, 0, 1)).length(), 0.0, 1e-12);
    EXPECT_NEAR((x.at[1].normal - Vec3d(0, 0, -1)).length(), 0.0, 1e-12);
    // Through a side face, obliquely: x = −1 at t = 4/0.8 = 5 along (0.8, 0.6, 0).
    const CrossingList side = solid_crossings(s, {-5.0, -3.3, 0.1}, {0.8, 0.6, 0.0});
    ASSERT_EQ(side.count, 2);
    EXPECT_NEAR(side.at[0].t, 5.0, 1e-11);
    EXPECT_TRUE(solid_inside(s, {0.95, -0.95, 0.95}));
    EXPECT_FALSE(solid_inside(s, {1.001, 0.0, 0.0}));
}

TEST(Superellipsoid, EOneIsARoundedCylinderAlongZ) {
    // e = 1, n = 0.01: x² + y² = 1 where |z|^200 is negligible; at y = 0.6, x = ±0.8.
    const SolidShape s = superellipsoid(1.0, 0.01);
    const CrossingList x = solid_crossings(s, {-5.0, 0.6, 0.2}, {1, 0, 0});
    ASSERT_EQ(x.count, 2);
    EXPECT_NEAR(x.at[0].t, 4.2, 1e-11);
    EXPECT_NEAR(x.at[1].t, 5.8, 1e-11);
    EXPECT_NEAR((x.at[0].normal - Vec3d(-0.8, 0.6, 0)).length(), 0.0, 1e-9);
    // Along z the caps are flat: (0.5, 0.5) is inside the circle, so z = ±1.
    const CrossingList cap = solid_crossings(s, {0.5, 0.5, -3.0}, {0, 0, 2});
    ASSERT_EQ(cap.count, 2);
    EXPECT_NEAR(cap.at[0].t, 1.0, 1e-11);
    EXPECT_NEAR(cap.at[1].t, 2.0, 1e-11);
}

TEST(Superellipsoid, EveryCrossingOfADenseScanIsFound) {
    // Random rays through the box against 20,000 samples of the implicit function in long
    // double: the same number of crossings at the same t (to 1e−4 of the chord: twice the scan's
    // step). Convex shapes must match on every ray; the pinched one (e = 3) on those whose
    // crossings are more than a sampling piece (1/64 of the chord) apart.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double shapes[][2] = {{0.3, 0.3}, {1.0, 0.2}, {0.1, 1.5}, {2.0, 2.0}, {3.0, 0.5}};
    for (const auto& en : shapes) {
        const SolidShape s = superellipsoid(en[0], en[1]);
        for (int i = 0; i < 40; ++i) {
            const Vec3d o(3 * u(rng), 3 * u(rng), 3 * u(rng));
            const Vec3d aim(0.9 * u(rng), 0.9 * u(rng), 0.9 * u(rng));
            const Vec3d d = (aim - o).normalized();
            // The chord of the box [−1, 1]³ contains every crossing.
            double t0 = -1e300, t1 = 1e300;
            for (int k = 0; k < 3; ++k) {
                double a = (-1 - o[k]) / d[k], b = (1 - o[k]) / d[k];
                if (a > b) std::swap(a, b);
                t0 = std::max(t0, a);
                t1 = std::min(t1, b);
            }
            std::vector<double> scan;
            const int steps = 20000;
            long double prev = implicit(en[0], en[1], o + d * t0);
            for (int k = 1; k <= steps; ++k) {
                const double t = t0 + (t1 - t0) * k / steps;
                const long double f = implicit(en[0], en[1], o + d * t);
                if ((f < 0) != (prev < 0)) scan.push_back(t);
                prev = f;
            }
            bool separated = true;
            for (std::size_t k = 1; k < scan.size(); ++k)
                if (scan[k] - scan[k - 1] < (t1 - t0) / 32) separated = false;
            if (en[0] > 2.0 && !separated) continue;
            const CrossingList x = solid_crossings(s, o, d);
            ASSERT_EQ(x.count, static_cast<int>(scan.size()))
                << "e " << en[0] << " n " << en[1] << " ray " << i;
            for (int k = 0; k < x.count; ++k)
                EXPECT_NEAR(x.at[k].t, scan[k], 1e-4 * (t1 - t0) + 1e-12);
        }
    }
}
