// Ray/sphere and ray/plane intersection against closed-form values, including rays from inside
// the sphere, from its surface, grazing and tangent rays (numerics.md §7 cases 1-4).
#include "glint/geometry/analytic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace glint;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

Vec3d random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> n;
    Vec3d v(n(rng), n(rng), n(rng));
    return v.normalized();
}
} // namespace

TEST(Sphere, HeadOnFromOutside) {
    const double t = intersect_sphere({0, 0, 10}, {0, 0, -1}, {0, 0, 0}, 2.0, 0.0, inf, false);
    EXPECT_DOUBLE_EQ(t, 8.0);
}

TEST(Sphere, UnnormalisedDirectionScalesT) {
    const double t = intersect_sphere({0, 0, 10}, {0, 0, -4}, {0, 0, 0}, 2.0, 0.0, inf, false);
    EXPECT_DOUBLE_EQ(t, 2.0);
}

TEST(Sphere, MissAndBehind) {
    EXPECT_EQ(intersect_sphere({0, 3, 10}, {0, 0, -1}, {0, 0, 0}, 2.0, 0.0, inf, false), inf);
    EXPECT_EQ(intersect_sphere({0, 0, 10}, {0, 0, 1}, {0, 0, 0}, 2.0, 0.0, inf, false), inf);
}

TEST(Sphere, AGrazeToleranceMissesLinesWithinItOfTangentAsPovRay) {
    // The line x = 10 - d along z against the sphere of radius 10 at the origin: r² − l² =
    // d (20 − d). Tangent (d = 0) hits without a tolerance; with POV-Ray's 1e-10 (measured: d =
    // 3e-12 misses, 5e-12 hits, radius 1, 10 and 100 alike) it misses up to d = 5e-12, and a
    // line at d = 1e-11 (r² − l² = 2e-10) hits at z = −√(2e-10) from the plane z = 0.
    const Vec3d c(0, 0, 0);
    EXPECT_DOUBLE_EQ(intersect_sphere({10, 0, -20}, {0, 0, 1}, c, 10.0, 0.0, inf, false), 20.0);
    EXPECT_EQ(intersect_sphere({10, 0, -20}, {0, 0, 1}, c, 10.0, 0.0, inf, false, 1e-10), inf);
    EXPECT_EQ(intersect_sphere({10 - 3e-12, 0, -20}, {0, 0, 1}, c, 10.0, 0.0, inf, false, 1e-10),
              inf);
    const double t =
        intersect_sphere({10 - 1e-11, 0, -20}, {0, 0, 1}, c, 10.0, 0.0, inf, false, 1e-10);
    EXPECT_NEAR(t, 20.0 - std::sqrt(2e-10), 1e-9);
}

TEST(Sphere, TfarLimitsTheHit) {
    EXPECT_EQ(intersect_sphere({0, 0, 10}, {0, 0, -1}, {0, 0, 0}, 2.0, 0.0, 7.9, false), inf);
    EXPECT_DOUBLE_EQ(intersect_sphere({0, 0, 10}, {0, 0, -1}, {0, 0, 0}, 2.0, 8.5, inf, false),
                     12.0);
}

TEST(Sphere, FromCentreEveryDirectionHitsAtRadius) {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 10000; ++i) {
        const Vec3d d = random_unit(rng);
        const double t = intersect_sphere({3, -2, 5}, d, {3, -2, 5}, 1.0, 0.0, inf, false);
        EXPECT_NEAR(t, 1.0, 4e-16) << i;
    }
}

TEST(Sphere, FromInsideOffCentreTakesTheFarRoot) {
    // Origin at 0.999 r on the x axis, looking back through the centre: t = 1.999.
    const double t = intersect_sphere({0.999, 0, 0}, {-1, 0, 0}, {0, 0, 0}, 1.0, 0.0, inf, false);
    EXPECT_NEAR(t, 1.999, 1e-15);
}

TEST(Sphere, FromSurfaceInwardIsTheChordAndOutwardMisses) {
    // numerics.md §7 case 3: t = 2 r cosθ for every inward ray, for translations up to 1e4.
    std::mt19937_64 rng(2);
    for (double translation : {0.0, 1e2, 1e4}) {
        const Vec3d c(translation, translation / 2, -translation / 4);
        const double r = 1.5;
        for (int i = 0; i < 2000; ++i) {
            const Vec3d n = random_unit(rng);
            const Vec3d p = c + n * r;
            Vec3d d = random_unit(rng);
            const double cos_theta = -d.dot(n);
            if (std::fabs(cos_theta) < 0.1) continue;
            const double t = intersect_sphere(p, d, c, r, 0.0, inf, true);
            if (cos_theta > 0) {
                EXPECT_NEAR(t, 2 * r * cos_theta, 1e-5 * r + 4 * 1e-16 * translation);
            } else {
                EXPECT_EQ(t, inf);
            }
        }
    }
}

TEST(Sphere, GrazingSweepIsMonotonic) {
    // numerics.md §7 case 4: perpendicular distance l = r (1 + k 2^-24), k = -64..64; hits must
    // form one run, and the transition is at l = r.
    const double r = 1.0;
    int transitions = 0;
    bool previous_hit = true;
    for (int k = -64; k <= 64; ++k) {
        const double l = r * (1.0 + k * std::ldexp(1.0, -24));
        const double t = intersect_sphere({l, 0, 10}, {0, 0, -1}, {0, 0, 0}, r, 0.0, inf, false);
        const bool hit = std::isfinite(t);
        if (hit) {
            EXPECT_NEAR(t, 10.0 - std::sqrt(std::max(0.0, r * r - l * l)), 1e-6);
        }
        if (hit != previous_hit) ++transitions;
        previous_hit = hit;
        if (k < 0) {
            EXPECT_TRUE(hit) << k;
        }
        if (k > 0) {
            EXPECT_FALSE(hit) << k;
        }
    }
    EXPECT_EQ(transitions, 1);
}

TEST(Sphere, SmallSphereFarAway) {
    // numerics.md §7 case 1: r = 1 at distance 1e4. Compare against the long double textbook
    // solution on the same inputs.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    for (int i = 0; i < 5000; ++i) {
        const Vec3d c(0, 0, -1e4);
        const Vec3d d = Vec3d(u(rng) * 1e-4, u(rng) * 1e-4, -1.0).normalized();
        const double t = intersect_sphere({0, 0, 0}, d, c, 1.0, 0.0, inf, false);
        const long double fx = -c.x, fy = -c.y, fz = -c.z;
        const long double b = fx * d.x + fy * d.y + fz * d.z;
        const long double cc = fx * fx + fy * fy + fz * fz - 1.0L;
        const long double disc = b * b - cc;
        if (disc < 0) {
            EXPECT_EQ(t, inf);
            continue;
        }
        ASSERT_TRUE(std::isfinite(t));
        const long double t_ref = -b - std::sqrt(disc);
        // t is ill-conditioned at the silhouette (dt/dl grows without bound), so both solutions
        // differ there; 1e-5 is still 4 orders below the naive float error of 0.7 (numerics §1).
        EXPECT_NEAR(t, static_cast<double>(t_ref), 1e-5) << i;
    }
}

TEST(Sphere, HugeSphereSeenFromCloseUp) {
    // numerics.md §1 S2: r = 1e6, origin 1 above the surface: t stays accurate to ~1e-9.
    const double r = 1e6;
    const Vec3d c(0, -r, 0);
    const double t = intersect_sphere({0, 1, 0}, {0, -1, 0}, c, r, 0.0, inf, false);
    EXPECT_NEAR(t, 1.0, 1e-9);
    const Vec3d d = Vec3d(0.3, -1, 0).normalized();
    const double t2 = intersect_sphere({0, 1, 0}, d, c, r, 0.0, inf, false);
    const Vec3d p = Vec3d(0, 1, 0) + d * t2;
    EXPECT_NEAR((p - c).length(), r, 1e-9 * r);
}

TEST(Sphere, TangentRayFromSurfaceDoesNotHitItself) {
    EXPECT_EQ(intersect_sphere({0, 1, 0}, {1, 0, 0}, {0, 0, 0}, 1.0, 0.0, inf, true), inf);
}

TEST(Plane, ClosedForm) {
    const double t =
        intersect_plane({0, 5, 0}, Vec3d(1, -1, 0), {0, 0, 0}, {0, 1, 0}, 0.0, inf, false);
    EXPECT_DOUBLE_EQ(t, 5.0);
    EXPECT_EQ(intersect_plane({0, 5, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, 0.0, inf, false), inf);
    EXPECT_EQ(intersect_plane({0, 5, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, 0.0, inf, false), inf);
    EXPECT_EQ(intersect_plane({0, 0, 0}, {0, -1, 0}, {0, 0, 0}, {0, 1, 0}, 0.0, inf, true), inf);
}

TEST(Sphere, FromSurfaceWithAnUnnormalisedDirectionScalesTheChord) {
    // Instances hand the sphere directions of any length (a `scale: 2` instance halves them):
    // with o + t d, the chord 2 r cosθ is reached at t = 2 r cosθ / |d|.
    std::mt19937_64 rng(3);
    const Vec3d c(1, 2, 3);
    const double r = 1.5;
    for (double length : {0.25, 0.5, 2.0, 10.0}) {
        for (int i = 0; i < 500; ++i) {
            const Vec3d n = random_unit(rng);
            const Vec3d u = random_unit(rng);
            const double cos_theta = -u.dot(n);
            if (cos_theta < 0.1) continue;
            const double t = intersect_sphere(c + n * r, u * length, c, r, 0.0, inf, true);
            EXPECT_NEAR(t, 2 * r * cos_theta / length, 1e-12 / length) << length << " " << i;
        }
    }
}

TEST(Sphere, FarRootFromJustInsideTheSurfaceIsAccurate) {
    // A ray starting 1e-7 inside a unit sphere (not flagged as leaving its surface), heading
    // across it obliquely: the far root comes from q = −(b′ + sign(b′)√Δ′), where the two terms
    // add; the cancelling form −(b′ − sign(b′)√Δ′) loses about 9 digits of it. The reference is
    // the same root in long double, t = (−b′ + √(b′² − a c)) / a, whose terms add too. Bound:
    // a few ulps of the terms, which are of the sphere's size 1 (measured: at most 5.6e-16).
    std::mt19937_64 rng(4);
    for (int i = 0; i < 2000; ++i) {
        const Vec3d n = random_unit(rng);
        const Vec3d o = n * (1.0 - 1e-7);
        const Vec3d d = random_unit(rng);
        if (d.dot(n) > -0.2) continue; // heading inward, not grazing
        const double t = intersect_sphere(o, d, {0, 0, 0}, 1.0, 0.0, inf, false);
        using L = long double;
        const L b = L(o.x) * d.x + L(o.y) * d.y + L(o.z) * d.z;
        const L a = L(d.x) * d.x + L(d.y) * d.y + L(d.z) * d.z;
        const L cc = L(o.x) * o.x + L(o.y) * o.y + L(o.z) * o.z - 1.0L;
        const L expected = (-b + std::sqrt(b * b - a * cc)) / a;
        EXPECT_NEAR(t, static_cast<double>(expected), 2e-15) << i;
    }
}
