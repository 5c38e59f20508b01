// Fresnel, refraction and Beer–Lambert against the reference values of numerics.md §3 and §7
// (cases 12–17 and 19).
#include "glint/render/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace glint;

namespace {
double deg(double d) {
    return radians(d);
}

// Transmittance from the amplitude coefficients, computed independently of the reflectance.
double transmittance_from_amplitudes(double cos_i, double eta) {
    const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double t_perp = 2.0 * cos_i / (cos_i + eta * cos_t);
    const double t_par = 2.0 * cos_i / (eta * cos_i + cos_t);
    return (eta * cos_t / cos_i) * (t_perp * t_perp + t_par * t_par) / 2.0;
}
} // namespace

TEST(Fresnel, CanonicalDielectricValues) {
    EXPECT_NEAR(fresnel_dielectric(1.0, 1.5), 0.04, 1e-12); // ((n−1)/(n+1))²
    EXPECT_NEAR(fresnel_dielectric(std::cos(deg(45)), 1.5), 0.0502399, 1e-6);
    const double brewster = std::atan(1.5); // R∥ = 0 there
    EXPECT_NEAR(fresnel_dielectric(std::cos(brewster), 1.5), 0.0739645, 1e-6);
    EXPECT_EQ(fresnel_dielectric(0.0, 1.5), 1.0); // grazing
    EXPECT_NEAR(fresnel_dielectric(1.0, 1000.0), 0.996008, 1e-6);
}

TEST(Fresnel, TendsToOneAtGrazingIncidence) {
    double previous = 0.0;
    for (double angle = 60.0; angle < 90.0; angle += 0.5) {
        const double f = fresnel_dielectric(std::cos(deg(angle)), 1.5);
        EXPECT_GT(f, previous);
        previous = f;
    }
    EXPECT_NEAR(fresnel_dielectric(std::cos(deg(89.99)), 1.5), 0.998986, 1e-6);
}

TEST(Fresnel, IorOneIsNoInterfaceEvenAtCosZero) {
    for (double c : {-1.0, -0.5, 0.0, 1e-30, 0.3, 1.0}) {
        EXPECT_EQ(fresnel_dielectric(c, 1.0), 0.0) << c; // the textbook form is 0/0 at c = 0
        EXPECT_TRUE(std::isfinite(fresnel_schlick(c, 1.0)));
    }
    // Refraction through eta = 1 is the identity.
    const Vec3d d = Vec3d(0.3, -0.9, 0.1).normalized();
    const auto t = refract(d, {0, 1, 0}, 1.0);
    ASSERT_TRUE(t);
    EXPECT_NEAR((*t - d).length(), 0.0, 1e-15);
}

TEST(Fresnel, ReflectancePlusTransmittanceIsOne) {
    for (double eta : {1.0001, 1.33, 1.5, 2.42, 1e3}) {
        for (int i = 1; i < 1000; ++i) {
            const double cos_i = i / 1000.0;
            const double r = fresnel_dielectric(cos_i, eta);
            EXPECT_NEAR(r + transmittance_from_amplitudes(cos_i, eta), 1.0, 1e-12) << eta;
        }
    }
}

TEST(Fresnel, TotalInternalReflectionBeyondTheCriticalAngle) {
    const double eta = 1.0 / 1.5; // glass to air
    const double critical = std::asin(eta);
    EXPECT_NEAR(critical, deg(41.810315), 1e-8);
    EXPECT_EQ(fresnel_dielectric(std::cos(critical + 1e-7), eta), 1.0);
    EXPECT_EQ(fresnel_dielectric(std::cos(critical + 1e-4), eta), 1.0);
    const double below = fresnel_dielectric(std::cos(critical - 1e-7), eta);
    EXPECT_GT(below, 0.99);
    EXPECT_LE(below, 1.0);
    // Arriving from inside (cos < 0, eta from the outside's view) is the same interface.
    EXPECT_EQ(fresnel_dielectric(-std::cos(critical + 1e-4), 1.5), 1.0);
    // No refracted ray past the critical angle.
    const Vec3d d(std::sin(critical + 1e-4), -std::cos(critical + 1e-4), 0.0);
    EXPECT_FALSE(refract(d, {0, 1, 0}, eta).has_value());
    // Schlick must keep TIR (it uses cosθt into the less dense medium).
    EXPECT_EQ(fresnel_schlick(std::cos(critical + 1e-4), eta), 1.0);
}

TEST(Fresnel, SnellsLaw) {
    const double theta = deg(30);
    const Vec3d d(std::sin(theta), -std::cos(theta), 0.0);
    const auto t = refract(d, {0, 1, 0}, 1.5);
    ASSERT_TRUE(t);
    EXPECT_NEAR(std::sin(theta) - 1.5 * t->x, 0.0, 1e-12);
    EXPECT_LT(t->y, 0.0);
}

TEST(Fresnel, Conductor) {
    EXPECT_NEAR(fresnel_conductor(1.0, 0.2, 3.0), 0.923372, 1e-6);
    for (double c : {0.1, 0.5, 0.9})
        EXPECT_NEAR(fresnel_conductor(c, 1.5, 0.0), fresnel_dielectric(c, 1.5), 1e-12);
    EXPECT_NEAR(fresnel_conductor(0.0, 0.2, 3.0), 1.0, 1e-12);
}

// Conductor reflectance at oblique angles against the real-arithmetic form of the Fresnel
// equations for an absorbing medium n = η + iκ (Born & Wolf, Principles of Optics, §14.2; the
// a², b² form in Hecht, Optics §4.7): independent of the complex arithmetic under test, which
// normal incidence and κ = 0 cannot tell from a wrong sin²θt (e.g. sin²θi / |n|² instead of
// sin²θi / n²).
namespace {
double conductor_reference(double theta, double eta, double k) {
    const double c = std::cos(theta), s2 = 1.0 - c * c;
    const double t = eta * eta - k * k - s2;
    const double a2b2 = std::sqrt(t * t + 4.0 * eta * eta * k * k);
    const double a = std::sqrt((a2b2 + t) / 2.0);
    const double rs = (a2b2 - 2.0 * a * c + c * c) / (a2b2 + 2.0 * a * c + c * c);
    const double rp = rs * (c * c * a2b2 - 2.0 * a * c * s2 + s2 * s2) /
                      (c * c * a2b2 + 2.0 * a * c * s2 + s2 * s2);
    return (rs + rp) / 2.0;
}
} // namespace

TEST(Fresnel, ConductorAtObliqueAnglesMatchesTheRealForm) {
    // Gold and aluminium at 550 nm (η, κ as in the metal preset's tables) and a made-up metal.
    const double metals[][2] = {{0.42, 2.35}, {0.96, 6.69}, {0.2, 3.0}, {2.5, 0.5}};
    for (const auto& m : metals)
        for (double degrees : {30.0, 45.0, 60.0, 75.0, 85.0, 89.0}) {
            SCOPED_TRACE(testing::Message()
                         << "eta " << m[0] << " k " << m[1] << " at " << degrees << " degrees");
            EXPECT_NEAR(fresnel_conductor(std::cos(deg(degrees)), m[0], m[1]),
                        conductor_reference(deg(degrees), m[0], m[1]), 1e-12);
        }
}

namespace {
// conductor_reference in long double, with a² = 2η²κ²/(|n|-term − t) for t < 0 so that large κ
// does not cancel (the two forms are equal: (s + t)(s − t) = 4η²κ²).
double conductor_reference_ld(double theta, double eta_d, double k_d) {
    const long double eta = eta_d, k = k_d;
    const long double c = std::cos(static_cast<long double>(theta)), s2 = 1.0L - c * c;
    const long double t = eta * eta - k * k - s2;
    const long double a2b2 = std::sqrt(t * t + 4.0L * eta * eta * k * k);
    const long double a2 = t >= 0 ? (a2b2 + t) / 2.0L : 2.0L * eta * eta * k * k / (a2b2 - t);
    const long double a = std::sqrt(a2);
    const long double rs = (a2b2 - 2.0L * a * c + c * c) / (a2b2 + 2.0L * a * c + c * c);
    const long double rp = rs * (c * c * a2b2 - 2.0L * a * c * s2 + s2 * s2) /
                           (c * c * a2b2 + 2.0L * a * c * s2 + s2 * s2);
    return static_cast<double>((rs + rp) / 2.0L);
}
} // namespace

TEST(Fresnel, ConductorIndicesReachTheEvaluationInDouble) {
    // A Fresnel spec's η and κ are kept in double up to fresnel_conductor: with large κ near
    // grazing and with η < 1 near its critical angle, rounding them to float moves R by more
    // than the double evaluation's own error (measured with float η, κ: 6.8e-11 for
    // (1.3, 700) at 89.9189°, 5.8e-13 for (0.05, 1000) at 89.9429°, 1.7e-5 for (2/3, 0) at
    // 41.808°). Against the real form (Born & Wolf §14.2) in long double to 1e-13.
    Fresnel f;
    f.model = FresnelModel::conductor;
    f.eta = {1.3, 0.05, 2.0 / 3.0};
    f.k = {700.0, 1000.0, 0.0};
    const double degrees[3] = {89.9189, 89.9429, 41.808};
    for (int b = 0; b < 3; ++b) {
        SCOPED_TRACE(testing::Message() << "band " << b);
        const double theta = deg(degrees[b]);
        EXPECT_NEAR(fresnel_band(f, b, std::cos(theta), 1.0, 1.0),
                    conductor_reference_ld(theta, f.eta[b], f.k[b]), 1e-13);
    }
}

TEST(Fresnel, SchlickErrorBound) {
    // numerics.md §3: Schlick's maximum error for glass is 0.036.
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const double c = i / 1000.0;
        worst = std::max(worst, std::fabs(fresnel_schlick(c, 1.5) - fresnel_dielectric(c, 1.5)));
    }
    EXPECT_NEAR(worst, 0.036, 0.002);
}

TEST(BeerLambert, EdgeValues) {
    const double inf = INFINITY;
    EXPECT_EQ(transmittance_over(Color(1.0f), inf), Color(1.0f));      // σ = 0, d = ∞
    EXPECT_EQ(transmittance_over(Color(0.5f), inf), Color(0.0f));      // σ > 0, d = ∞
    EXPECT_EQ(transmittance_over(Color(0.5f), 0.0), Color(1.0f));      // d = 0
    EXPECT_EQ(transmittance_over(Color(0.0f), 0.0), Color(1.0f));      // opaque, no path
    EXPECT_EQ(transmittance_over(Color(0.0f), 1.0), Color(0.0f));      // σ = ∞
    EXPECT_NEAR(transmittance_over(Color(0.5f), 1e-30)[0], 1.0, 1e-7); // tiny path
    const Color t = transmittance_over(Color(0.5f, 0.25f, 0.9f), 3.0);
    EXPECT_NEAR(t[0], 0.125, 1e-7);
    EXPECT_NEAR(t[1], 0.015625, 1e-8);
    EXPECT_NEAR(t[2], std::pow(0.9, 3.0), 1e-7);
}
