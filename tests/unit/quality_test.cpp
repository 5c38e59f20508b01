// The quality knobs and presets: what each one changes, against closed forms.
#include "glint/render/pixel_filter.h"
#include "glint/scene/presets.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace glint;

namespace {

SceneDesc with_preset(const std::string& yaml, const std::string& preset) {
    ir::NodePtr doc = parse_yaml_text(yaml, "test.yaml");
    apply_preset(*doc, preset, SourceLoc{"--preset " + preset, 0, 0});
    return validate_scene(*doc, test::builtin_registry());
}

const std::string k_glass_scene =
    "glint: 1\n"
    "image: {resolution: [24, 16]}\n"
    "camera: {position: [0, 1, 4], look_at: [0, 0.5, 0], fov: 40}\n"
    "materials:\n  glass: {type: hall, preset: glass}\n  floor: {type: hall}\n"
    "lights:\n  - {type: point, position: [0, 5, 0], intensity: 10}\n"
    "shapes:\n"
    "  - {type: plane, normal: [0, 1, 0], material: floor}\n"
    "  - {type: sphere, center: [0, 1, 0], radius: 0.5, material: glass}\n";

// The pixel filters' second moments (closed forms), from evenly spaced u.
double second_moment(const PixelFilterSampler& f) {
    const int n = 200000;
    double m = 0.0;
    for (int k = 0; k < n; ++k) {
        const double x = f.offset((k + 0.5) / n);
        m += x * x;
    }
    return m / n;
}

} // namespace

TEST(Quality, PresetsFillOnlyWhatTheSceneLeavesUnwritten) {
    const std::string scene = k_glass_scene + "integrator: {type: whitted, max_depth: 7}\n";
    const SceneDesc draft = with_preset(scene, "draft");
    EXPECT_EQ(draft.integrator.params.integer("max_depth"), 7); // written: kept
    EXPECT_DOUBLE_EQ(draft.integrator.params.number("adc_bailout"), 0.02);
    EXPECT_FALSE(draft.integrator.params.boolean("transmissive_shadows"));
    EXPECT_FALSE(draft.quality.float_analytic);
    EXPECT_EQ(draft.quality.build, BvhQuality::medium);
    EXPECT_EQ(draft.materials[1].params.string("fresnel"), "schlick"); // hall glass
    const SceneDesc reference = with_preset(scene, "reference");
    EXPECT_EQ(reference.image.samples_per_pixel, 64);
    EXPECT_EQ(reference.integrator.params.integer("max_depth"), 7);
    EXPECT_EQ(reference.materials[1].params.string("fresnel"), "dielectric");
    const SceneDesc production = with_preset(k_glass_scene, "production");
    EXPECT_DOUBLE_EQ(production.quality.adaptive_threshold, 0.1);
    EXPECT_EQ(production.integrator.params.integer("max_depth"), 5);
    // A written image.spp beats the preset.
    const SceneDesc pinned =
        with_preset("glint: 1\nimage: {resolution: [4, 4], spp: 9}\n", "reference");
    EXPECT_EQ(pinned.image.samples_per_pixel, 9);
}

TEST(Quality, UnknownPresetNamesTheChoices) {
    ir::NodePtr doc = parse_yaml_text("glint: 1\n", "test.yaml");
    try {
        apply_preset(*doc, "fast", SourceLoc{"--preset fast", 0, 0});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "preset \"fast\": unknown (expected one of: draft, production, reference)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Quality, UnknownKnobValueIsAnError) {
    try {
        (void)test::scene_desc("glint: 1\nquality: {filter: lanczos}\n");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("test.yaml:2:19: error: quality key \"filter\": "
                                             "unknown value \"lanczos\" (expected one of: box, "
                                             "tent, gaussian)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Quality, FilterImportanceSamplingHasTheFiltersMoments) {
    // Box of radius r: r²/3. Tent of radius r: r²/6. Gaussian σ = r/3 truncated at 3σ:
    // σ²(1 − 6φ(3)/(2Φ(3) − 1)) = 0.973337 σ².
    EXPECT_NEAR(second_moment(PixelFilterSampler(PixelFilter::box, 0.5)), 0.25 / 3.0, 1e-6);
    EXPECT_NEAR(second_moment(PixelFilterSampler(PixelFilter::tent, 1.0)), 1.0 / 6.0, 1e-6);
    // (the tabulated inverse CDF is linear between 1025 points: 1e-4 covers its tails)
    EXPECT_NEAR(second_moment(PixelFilterSampler(PixelFilter::gaussian, 1.5)), 0.973337 * 0.25,
                1e-4);
    // Every offset lies inside the radius.
    const PixelFilterSampler g(PixelFilter::gaussian, 1.5);
    EXPECT_GE(g.offset(0.0), -1.5);
    EXPECT_LE(g.offset(0.999999), 1.5);
}

TEST(Quality, AdaptiveSupersamplingRefinesOnlyWhereCornersDiffer) {
    // An empty scene: every corner is the background, nothing is refined, and a 24x16 image
    // costs its 25x17 corners (one block).
    const std::string flat = "glint: 1\nimage: {resolution: [24, 16]}\nbackground: 0.25\n"
                             "quality: {adaptive_threshold: 0.01, adaptive_depth: 3}\n";
    RenderResult r = test::render_result(flat);
    EXPECT_EQ(r.stats.rays.camera, 25u * 17u);
    for (float v : r.film.rgb) EXPECT_FLOAT_EQ(v, 0.25f);

    // A vertical edge: an ambient-lit polygon covering x < 0.3 (orthographic camera, one pixel
    // = 1 unit): the pixel straddling it converges to the covered fraction as depth rises.
    auto edge = [](int depth) {
        return "glint: 1\nimage: {resolution: [3, 1]}\n"
               "camera: {type: orthographic, position: [0, 0, 5], look_at: [0, 0, 0], height: 1}\n"
               "integrator: {type: whitted, ambient: 1}\n"
               "materials:\n  m: {type: hall, color: 1, diffuse: 1}\n"
               "shapes:\n  - {type: polygon, material: m, vertices: [[-9, -9, 0], [0.3, -9, 0], "
               "[0.3, 9, 0], [-9, 9, 0]]}\n"
               "quality: {adaptive_threshold: 0.01, adaptive_depth: " +
               std::to_string(depth) + "}\n";
    };
    // The middle pixel spans x in [-0.5, 0.5]: covered fraction 0.8.
    const double e1 = std::fabs(test::render_film(edge(1)).pixel(1, 0)[0] - 0.8);
    const double e4 = std::fabs(test::render_film(edge(4)).pixel(1, 0)[0] - 0.8);
    EXPECT_LT(e4, e1);
    EXPECT_LT(e4, 1.0 / 16.0 + 1e-6); // a square of side 2^-4 misclassifies at most its width
}

TEST(Quality, GlassShadowsAreOpaqueWhenTransmissiveShadowsAreOff) {
    // The floor point below a glass sphere, lit through it by a light straight above: with
    // transmissive shadows, two head-on crossings pass (1 − F(0°))² = 0.96² of the light; off,
    // none. The image centre of a 5x5 image looks exactly at (0, 0, 0).
    auto centre = [](const std::string& shadows, bool sphere) {
        const std::string yaml =
            "glint: 1\nimage: {resolution: [5, 5]}\n"
            "camera: {position: [0, 0.5, 3], look_at: [0, 0, 0], fov: 10}\n"
            "materials:\n  glass: {type: hall, preset: glass}\n  floor: {type: hall}\n"
            "lights:\n  - {type: point, position: [0, 5, 0], intensity: 10}\n"
            "integrator: {type: whitted, transmissive_shadows: " +
            shadows + "}\nshapes:\n  - {type: plane, normal: [0, 1, 0], material: floor}\n" +
            (sphere ? "  - {type: sphere, center: [0, 1.5, 0], radius: 0.5, material: glass}\n"
                    : "");
        auto s = test::render_scene(yaml);
        RenderStats stats;
        return render_pixel(*s, 2, 2, 0, stats)[0];
    };
    const float open = centre("true", false);
    ASSERT_GT(open, 0.0f);
    EXPECT_NEAR(centre("true", true) / open, 0.96 * 0.96, 1e-4);
    EXPECT_EQ(centre("false", true), 0.0f);
    EXPECT_EQ(centre("false", false), open);
}

TEST(Quality, FloatShapesStayWithinFloatErrorOfTheDoubleReference) {
    // The same sphere hit along many rays: the float path's distance agrees with the double
    // path's to a few float ulps of the distance (numerics.md §1: RTG ch. 7 formulas in float).
    const std::string base = "glint: 1\ncamera: {position: [0, 0, 0], look_at: [0, 0, -1]}\n"
                             "shapes:\n  - {type: sphere, center: [0.3, -0.2, -50], radius: 2}\n";
    auto exact = test::render_scene(base);
    auto single = test::render_scene(base + "quality: {precision: float}\n");
    RayCounters c;
    double worst = 0.0;
    int hits = 0;
    for (int i = -20; i <= 20; ++i)
        for (int j = -20; j <= 20; ++j) {
            Ray r = test::make_ray(
                {0, 0, 0},
                Vec3f(0.3f + 0.0009f * float(i), -0.2f + 0.0009f * float(j), -50.0f).normalized());
            const Hit a = exact->accel->intersect(r, c), b = single->accel->intersect(r, c);
            ASSERT_EQ(a.valid(), b.valid());
            if (!a.valid()) continue;
            ++hits;
            worst = std::max(worst, std::fabs(double(a.t) - double(b.t)) / double(a.t));
        }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(worst, 0.0);  // the paths differ ...
    EXPECT_LT(worst, 1e-5); // ... by float rounding only
}

TEST(Quality, PresetFromTheFileOrTheCommandLine) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("glint-quality-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "q.yaml").string();
    std::ofstream(file) << "glint: 1\nquality: {preset: quick}\n";
    try {
        (void)load_scene(file, {}, test::builtin_registry());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), file + ":2:19: error: preset \"quick\": unknown "
                                                "(expected one of: draft, production, reference)");
    }
    // --preset beats the file's choice, and the file's own values still beat both.
    std::ofstream(file) << "glint: 1\nimage: {spp: 3}\nquality: {preset: draft}\n";
    const SceneDesc s =
        load_scene(file, {}, test::builtin_registry(), 0.0, nullptr, nullptr, "reference");
    EXPECT_EQ(s.image.samples_per_pixel, 3);
    EXPECT_EQ(s.integrator.params.integer("max_depth"), 12);
    std::filesystem::remove_all(dir);
}
