// The crackle pattern (glint/render/cellular.h, plugins/texture/crackle.cpp): form, metric, offset
// and solid on a hand-made point set with closed-form distances, the exactness of the shell search
// against brute force, the plugin's clamping, and the SDL reader's crackle modifiers.
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/render/cellular.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "pigment_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

using namespace glint;
namespace fs = std::filesystem;

namespace {

// Every cube's point at its centre (i + ½, j + ½, k + ½); the cell value is i + 10 j + 100 k,
// so a test can tell which cube was the nearest.
class CentredPoints final : public FeaturePoints {
  public:
    Vec3d point(const CellIndex& c) const override {
        return Vec3d(static_cast<double>(c[0]) + 0.5, static_cast<double>(c[1]) + 0.5,
                     static_cast<double>(c[2]) + 0.5);
    }
    double cell_value(const CellIndex& c) const override {
        return static_cast<double>(c[0] + 10 * c[1] + 100 * c[2]);
    }
};

constexpr double k_tol = 1e-12;

// q = (½ + a, ½, ½) with 0 < a < ½: d1 = a (its own centre), d2 = 1 − a (the centre ahead in x),
// d3 = the nearer of the centre behind in x (1 + a) and the four beside it in y and z,
// (a^m + 1)^(1/m) — the latter for every m > 1; for m = 1 both are 1 + a.
const double k_a = 0.2;
const Vec3d k_q(0.5 + k_a, 0.5, 0.5);

double value(const Vec3d& form, double metric, double offset, bool solid = false) {
    CellularForm f;
    f.form = form;
    f.metric = metric;
    f.offset = offset;
    f.solid = solid;
    return cellular_value(k_q, CentredPoints{}, f);
}

using test::grey_at;

} // namespace

TEST(Crackle, FormWeighsTheThreeNearestEuclideanDistances) {
    const double d1 = k_a, d2 = 1 - k_a, d3 = std::sqrt(k_a * k_a + 1);
    EXPECT_NEAR(value({1, 0, 0}, 2, 0), d1, k_tol);
    EXPECT_NEAR(value({0, 1, 0}, 2, 0), d2, k_tol);
    EXPECT_NEAR(value({0, 0, 1}, 2, 0), d3, k_tol);
    EXPECT_NEAR(value({-1, 1, 0}, 2, 0), d2 - d1, k_tol); // the default form
    EXPECT_NEAR(value({0.5, -2, 3}, 2, 0), 0.5 * d1 - 2 * d2 + 3 * d3, k_tol);
}

TEST(Crackle, MetricIsTheMinkowskiExponent) {
    // m = 1: d3 = 1 + a (behind in x, and beside in y or z: |a| + 1).
    EXPECT_NEAR(value({0, 0, 1}, 1, 0), 1 + k_a, k_tol);
    EXPECT_NEAR(value({1, 1, 0}, 1, 0), 1.0, k_tol); // a + (1 − a)
    // m = 3 and m = 0.5 (beside: (a^m + 1)^(1/m); behind, 1 + a, is farther for m = 3 only:
    // for m = 0.5, (√a + 1)² = 1 + a + 2√a > 1 + a, so the one behind is third).
    EXPECT_NEAR(value({0, 0, 1}, 3, 0), std::cbrt(k_a * k_a * k_a + 1), k_tol);
    EXPECT_NEAR(value({0, 0, 1}, 0.5, 0), 1 + k_a, k_tol);
    // A large metric tends to the largest axis difference: d3 → 1, without overflow.
    EXPECT_NEAR(value({0, 0, 1}, 1e6, 0), 1.0, 1e-6);
    EXPECT_NEAR(cellular_distance(Vec3d(3, -4, 0), 2, 0), 5.0, k_tol);
    EXPECT_NEAR(cellular_distance(Vec3d(3, -4, 1), 1, 0), 8.0, k_tol);
}

TEST(Crackle, OffsetIsAFourthCoordinateOfEveryPoint) {
    const double o = 0.3;
    EXPECT_NEAR(value({1, 0, 0}, 2, o), std::hypot(k_a, o), k_tol);
    EXPECT_NEAR(value({0, 1, 0}, 2, -o), std::hypot(1 - k_a, o), k_tol);
    EXPECT_NEAR(value({1, 0, 0}, 1, o), k_a + o, k_tol);
    EXPECT_NEAR(value({1, 0, 0}, 3, o), std::cbrt(k_a * k_a * k_a + o * o * o), k_tol);
    EXPECT_NEAR(cellular_distance(Vec3d(0, 0, 0), 2, o), o, k_tol);
}

TEST(Crackle, SolidIsTheNearestCubesValue) {
    EXPECT_EQ(value({-1, 1, 0}, 2, 0, true), 0.0); // its own cube (0, 0, 0)
    CellularForm f;
    f.solid = true;
    // (3.1, −0.4, 1.2) is (0.4, 0.1, 0.3) from the centre of its cube (3, −1, 1) and at least
    // 0.6 from any other along one axis.
    EXPECT_EQ(cellular_value(Vec3d(3.1, -0.4, 1.2), CentredPoints{}, f), 3 - 10 + 100);
}

// The shell search finds the same three distances as a brute-force search over 11³ cubes, for the
// hashed points, at points spread over space and in several metrics.
TEST(Crackle, TheShellSearchIsExact) {
    const HashedFeaturePoints points;
    for (double m : {0.5, 1.0, 2.0, 3.0, 40.0}) {
        for (int s = 0; s < 40; ++s) {
            const Vec3d q(0.37 * s - 7.1, 0.91 * s * s * 0.05 - 3.3, -0.29 * s + 2.2);
            std::vector<double> all;
            for (int i = -5; i <= 5; ++i)
                for (int j = -5; j <= 5; ++j)
                    for (int k = -5; k <= 5; ++k) {
                        const CellIndex c = {static_cast<std::int64_t>(std::floor(q.x)) + i,
                                             static_cast<std::int64_t>(std::floor(q.y)) + j,
                                             static_cast<std::int64_t>(std::floor(q.z)) + k};
                        all.push_back(cellular_distance(points.point(c) - q, m, 0));
                    }
            std::sort(all.begin(), all.end());
            const NearestPoints n = nearest_points(q, points, m, 0, 3);
            for (int i = 0; i < 3; ++i) EXPECT_NEAR(n.distance[i], all[i], 1e-12) << m << " " << s;
        }
    }
}

TEST(Crackle, ThePluginClampsToTheUnitInterval) {
    // form <−1, 0, 0> is −d1 ≤ 0: black everywhere. With offset o every distance is at least o:
    // <0, 0, 2> with o = ½ is 2·d3 ≥ 1, white; <1, 0, 0> with o = ½ lies in [½, 1].
    for (int i = 0; i < 20; ++i) {
        const Vec3d p(0.7 * i, -0.3 * i, 0.11 * i);
        EXPECT_EQ(grey_at("{type: crackle, form: [-1, 0, 0]}", p), 0.0);
        EXPECT_EQ(grey_at("{type: crackle, form: [0, 0, 2], offset: 0.5}", p), 1.0);
        EXPECT_NEAR(grey_at("{type: crackle, form: [1, 0, 0], offset: 0.5}", p), 0.75, 0.25);
    }
}

TEST(Crackle, TheSdlReaderPassesFormMetricOffsetSolid) {
    const fs::path dir = fs::temp_directory_path() / ("glint-crackle-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "c.pov")
        << "#version 3.7;\nplane { y, 0 pigment { crackle form <1, 0, 0> metric 1 offset 0.25 "
           "solid scale 2 } }\n";
    const ir::NodePtr doc = load_pov_file((dir / "c.pov").string(), {}, nullptr);
    const ir::Node& m = *doc->find("materials")->value->entries.at(0).value;
    const ir::Node& pigment = *m.find("pigment")->value;
    EXPECT_EQ(pigment.find("type")->value->scalar, "crackle");
    EXPECT_EQ(pigment.find("metric")->value->scalar, "1");
    EXPECT_EQ(pigment.find("offset")->value->scalar, "0.25");
    EXPECT_EQ(pigment.find("solid")->value->scalar, "true");
    const ir::Node& form = *pigment.find("form")->value;
    ASSERT_EQ(form.items.size(), 3u);
    EXPECT_EQ(form.items[0]->scalar, "1");
    EXPECT_EQ(form.items[1]->scalar, "0");
    fs::remove_all(dir);
}
