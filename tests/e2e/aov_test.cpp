// Coverage alpha and the AOVs (docs/aovs.md) against closed forms: alpha of pixels inside,
// outside and cut by an edge; depth, normal, position and ids at pixel centres from the
// ray-sphere intersection; the Hall-term layers summing to the colour on scenes/glass.yaml; and
// the layers through EXR files, tiles and merge.
#include "../unit/test_scene.h"
#include "glint/image/exr_file.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

// Orthographic, 32×32 pixels over a 2×2 view looking down −z: a pixel is 1/16 wide, pixel i's
// columns span x ∈ [−1 + i/16, −1 + (i + 1)/16].
const std::string k_ortho = "glint: 1\n"
                            "camera: {type: orthographic, height: 2, position: [0, 0, 5], "
                            "look_at: [0, 0, 0]}\n"
                            "integrator: {type: whitted, ambient: 0.5}\n"
                            "materials: {m: {type: hall, color: [1, 1, 1], diffuse: 1}}\n";

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(const std::string& args, const fs::path& err) {
    const std::string cmd = std::string(GLINT_BINARY) + " " + args + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const FilmLayer* layer(const Film& f, const std::string& first_channel) {
    for (const FilmLayer& l : f.layers)
        if (l.channels.front() == first_channel) return &l;
    return nullptr;
}

} // namespace

TEST(Aov, CoverageIsOneOnTheSphereAndZeroOffItAtOneAndManySamples) {
    for (int spp : {1, 16}) {
        const RenderResult r = test::render_result(
            k_ortho + "image: {resolution: [32, 32], spp: " + std::to_string(spp) +
            "}\nshapes: [{type: sphere, radius: 0.5, material: m}]\n");
        ASSERT_EQ(r.film.alpha.size(), 32u * 32u);
        EXPECT_EQ(r.film.alpha[r.film.index(16, 16)], 1.0f) << spp;
        EXPECT_EQ(r.film.alpha[r.film.index(0, 0)], 0.0f) << spp;
        EXPECT_EQ(r.film.alpha[r.film.index(31, 16)], 0.0f) << spp;
        // The colour is the same estimator: inside, ambient 0.5 × k_dr F_dr = 0.5.
        test::expect_color(r.film.pixel(16, 16), 0.5, 0.5, 0.5);
        if (spp == 16) {
            // Pixel (21, 10) spans x, y ∈ [0.3125, 0.375]: its inner corner is 0.44 from the
            // centre, its outer one 0.53, so the sphere's edge cuts it.
            const float edge = r.film.alpha[r.film.index(21, 10)];
            EXPECT_GT(edge, 0.0f);
            EXPECT_LT(edge, 1.0f);
            EXPECT_NEAR(r.film.pixel(21, 10)[0], 0.5f * edge, 1e-6f);
        }
    }
}

TEST(Aov, CoverageOfAPixelCutByAnEdgeIsItsShareOfTheStrata) {
    // A large square whose right edge is x = 5/256 = 5/16 of pixel 16's width. With 16
    // correlated multi-jittered samples (Kensler 2013, sampler.cpp) each 1/16-wide column of a
    // pixel holds exactly one sample, so exactly 5 of 16 land left of the edge: alpha = 5/16,
    // and the colour, over a black background, is 5/16 of the square's 0.5.
    const RenderResult r = test::render_result(
        k_ortho + "image: {resolution: [32, 32], spp: 16}\n"
                  "shapes: [{type: polygon, material: m, vertices: [[-3, -3, 0], "
                  "[0.01953125, -3, 0], [0.01953125, 3, 0], [-3, 3, 0]]}]\n");
    for (int y : {0, 7, 31}) {
        EXPECT_EQ(r.film.alpha[r.film.index(16, y)], 5.0f / 16.0f) << y;
        EXPECT_NEAR(r.film.pixel(16, y)[1], 0.5f * 5.0f / 16.0f, 1e-7f) << y;
        EXPECT_EQ(r.film.alpha[r.film.index(15, y)], 1.0f) << y;
        EXPECT_EQ(r.film.alpha[r.film.index(17, y)], 0.0f) << y;
    }
}

TEST(Aov, FirstHitLayersAtPixelCentresMatchTheRaySphereIntersection) {
    // Perspective camera at z = 6; a sphere of radius 1 at (0.2, 0.1, 0) (shape 0) in front of a
    // plane z = −2 (shape 1) with another material. Depth is along the view axis −z.
    const std::string yaml =
        "glint: 1\nimage: {resolution: [32, 24], aovs: [all]}\n"
        "camera: {position: [0, 0, 6], look_at: [0, 0, 0], fov: 30}\n"
        "materials:\n"
        "  a: {type: hall, color: [0.5, 0.25, 1], diffuse: 0.8}\n"
        "  b: {type: hall, color: 1}\n"
        "shapes:\n"
        "  - {type: sphere, center: [0.2, 0.1, 0], radius: 1, material: a}\n"
        "  - {type: plane, point: [0, 0, -2], normal: [0, 0, 1], material: b}\n";
    auto scene = test::render_scene(yaml);
    const RenderResult r = render(*scene, RenderOptions{});
    const Film& f = r.film;
    const FilmLayer *z = layer(f, "Z"), *p = layer(f, "P.X"), *n = layer(f, "N.X"),
                    *ng = layer(f, "Ng.X"), *albedo = layer(f, "albedo.R"),
                    *object = layer(f, "objectId"), *material = layer(f, "materialId");
    ASSERT_TRUE(z && p && n && ng && albedo && object && material);
    const Vec3d c(0.2, 0.1, 0.0), eye(0.0, 0.0, 6.0);
    int on_sphere = 0, on_plane = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const Ray ray = scene->camera->generate(x + 0.5, y + 0.5);
            const Vec3d d = ray.precise_direction.normalized();
            const Vec3d o = ray.precise_origin + scene->render_origin;
            // |o + t d − c|² = 1: t = −b − √(b² − q), b = d·(o − c), q = |o − c|² − 1.
            const double b = d.dot(o - c), q = (o - c).dot(o - c) - 1.0, disc = b * b - q;
            if (disc > 1e-3) {
                const double t = -b - std::sqrt(disc);
                const Vec3d hit = o + d * t, normal = (hit - c).normalized();
                EXPECT_NEAR(z->at(f.width, x, y)[0], eye.z - hit.z, 1e-4) << x << "," << y;
                for (int k = 0; k < 3; ++k) {
                    EXPECT_NEAR(p->at(f.width, x, y)[k], hit[k], 1e-4);
                    EXPECT_NEAR(n->at(f.width, x, y)[k], normal[k], 1e-4);
                    EXPECT_NEAR(ng->at(f.width, x, y)[k], normal[k], 1e-4);
                }
                EXPECT_EQ(object->at(f.width, x, y)[0], 1.0f);
                EXPECT_EQ(material->at(f.width, x, y)[0], 2.0f); // after the default material
                EXPECT_FLOAT_EQ(albedo->at(f.width, x, y)[0], 0.4f);
                EXPECT_FLOAT_EQ(albedo->at(f.width, x, y)[1], 0.2f);
                EXPECT_FLOAT_EQ(albedo->at(f.width, x, y)[2], 0.8f);
                ++on_sphere;
            } else if (disc < -1e-3) {
                // The plane z = −2 behind: depth 8 along the axis, normal +z, ids of shape 1.
                EXPECT_NEAR(z->at(f.width, x, y)[0], 8.0, 1e-4);
                EXPECT_NEAR(n->at(f.width, x, y)[2], 1.0, 1e-6);
                EXPECT_EQ(object->at(f.width, x, y)[0], 2.0f);
                EXPECT_EQ(material->at(f.width, x, y)[0], 3.0f);
                ++on_plane;
            }
        }
    EXPECT_GT(on_sphere, 50);
    EXPECT_GT(on_plane, 100);
}

TEST(Aov, FirstHitLayersAreZeroWhereTheCentreRayMisses) {
    const RenderResult r = test::render_result(
        k_ortho + "image: {resolution: [32, 32], aovs: [depth, normal, object_id]}\n"
                  "shapes: [{type: sphere, radius: 0.5, material: m}]\n");
    for (const FilmLayer& l : r.film.layers)
        for (std::size_t c = 0; c < l.channels.size(); ++c)
            EXPECT_EQ(l.at(32, 0, 0)[c], 0.0f) << l.channels[c];
    // Pixel (16, 16)'s centre is (1/32, −1/32): the sphere is at z = √(1/4 − 2/32²) there.
    EXPECT_NEAR(layer(r.film, "Z")->at(32, 16, 16)[0], 5.0 - std::sqrt(0.25 - 2.0 / 1024.0), 1e-5);
}

TEST(Aov, HallTermLayersSumToTheColourOnGlassYaml) {
    // The issue's done-when: the eight layers (six Hall terms, emission, background) add up to
    // the beauty within 1e-5 relative, on the showcase scene at 64×36.
    const std::string path = std::string(GLINT_SOURCE_DIR) + "/scenes/glass.yaml";
    const std::vector<std::string> overrides = {"image.resolution=[64, 36]", "image.spp=1"};
    SceneDesc desc = load_scene(path, overrides, test::builtin_registry());
    desc.image.aovs = aov_list("hall");
    auto scene =
        build_render_scene(desc, test::builtin_registry(), accel_options_for(desc.quality));
    const RenderResult r = render(*scene, RenderOptions{});
    ASSERT_EQ(r.film.layers.size(), 8u);
    std::vector<double> peak(8, 0.0);
    double worst = 0.0;
    for (int y = 0; y < r.film.height; ++y)
        for (int x = 0; x < r.film.width; ++x)
            for (int b = 0; b < 3; ++b) {
                double sum = 0.0;
                for (std::size_t l = 0; l < 8; ++l) {
                    const float v = r.film.layers[l].at(r.film.width, x, y)[b];
                    sum += v;
                    peak[l] = std::max(peak[l], double(v));
                }
                const double beauty = r.film.pixel(x, y)[b];
                const double rel = std::fabs(sum - beauty) / std::max(std::fabs(beauty), 1e-3);
                worst = std::max(worst, rel);
                EXPECT_LE(rel, 1e-5) << x << "," << y << " band " << b;
            }
    // Every Hall term shows in this scene (its comment says so); it has no emission.
    for (std::size_t l = 0; l < 6; ++l) EXPECT_GT(peak[l], 1e-3) << r.film.layers[l].channels[0];
    EXPECT_EQ(peak[6], 0.0);
    EXPECT_GT(peak[7], 0.1); // the background seen directly
    std::printf("glass.yaml 64x36: worst relative |sum of layers - beauty| = %.3g\n", worst);

    // Asking for the layers leaves the colour bit for bit as without them.
    SceneDesc plain = desc;
    plain.image.aovs.clear();
    auto plain_scene =
        build_render_scene(plain, test::builtin_registry(), accel_options_for(plain.quality));
    const RenderResult q = render(*plain_scene, RenderOptions{});
    EXPECT_EQ(q.film.rgb, r.film.rgb);
    EXPECT_EQ(q.film.alpha, r.film.alpha);
    EXPECT_TRUE(q.film.layers.empty());
}

TEST(Aov, ExrCarriesRgbaAndLayersThroughFilesTilesAndMerge) {
    const fs::path dir = test::scratch_dir("glint_aov_", "exr");
    const fs::path scene = dir / "s.yaml", err = dir / "err.txt";
    std::ofstream(scene) << k_ortho
                         << "image: {resolution: [32, 24], spp: 4}\n"
                            "shapes: [{type: sphere, radius: 0.5, material: m}]\n";
    const std::string base = "render " + scene.string() + " -q --progress none --aov all ";
    ASSERT_EQ(run(base + "-o " + (dir / "whole.exr").string(), err), 0) << slurp(err);
    const ExrImage whole = read_exr_file((dir / "whole.exr").string());
    ASSERT_EQ(whole.film.alpha.size(), 32u * 24u);
    std::vector<std::string> names;
    for (const FilmLayer& l : whole.film.layers)
        for (const std::string& c : l.channels) names.push_back(c);
    std::vector<std::string> expected = {"Z",
                                         "P.X",
                                         "P.Y",
                                         "P.Z",
                                         "N.X",
                                         "N.Y",
                                         "N.Z",
                                         "Ng.X",
                                         "Ng.Y",
                                         "Ng.Z",
                                         "albedo.R",
                                         "albedo.G",
                                         "albedo.B",
                                         "objectId",
                                         "materialId",
                                         "ambient.R",
                                         "ambient.G",
                                         "ambient.B",
                                         "diffuse.R",
                                         "diffuse.G",
                                         "diffuse.B",
                                         "highlight.R",
                                         "highlight.G",
                                         "highlight.B",
                                         "transmitted_highlight.R",
                                         "transmitted_highlight.G",
                                         "transmitted_highlight.B",
                                         "mirror.R",
                                         "mirror.G",
                                         "mirror.B",
                                         "refraction.R",
                                         "refraction.G",
                                         "refraction.B",
                                         "emission.R",
                                         "emission.G",
                                         "emission.B",
                                         "background.R",
                                         "background.G",
                                         "background.B"};
    for (const char* type : {"CryptoObject", "CryptoMaterial"})
        for (const char* rank : {"00", "01", "02"})
            for (const char* c : {".R", ".G", ".B", ".A"})
                expected.push_back(type + (rank + std::string(c)));
    EXPECT_EQ(names, expected);
    EXPECT_EQ(whole.film.alpha[whole.film.index(16, 12)], 1.0f);
    EXPECT_EQ(whole.film.alpha[whole.film.index(0, 0)], 0.0f);

    // Two tiles merged give the whole render's every channel, bit for bit.
    ASSERT_EQ(run(base + "--tile 0/2 -o " + (dir / "t0.exr").string(), err), 0) << slurp(err);
    ASSERT_EQ(run(base + "--tile 1/2 -o " + (dir / "t1.exr").string(), err), 0) << slurp(err);
    ASSERT_EQ(run("merge -q -o " + (dir / "merged.exr").string() + " " + (dir / "t0.exr").string() +
                      " " + (dir / "t1.exr").string(),
                  err),
              0)
        << slurp(err);
    const ExrImage merged = read_exr_file((dir / "merged.exr").string());
    EXPECT_EQ(merged.film.rgb, whole.film.rgb);
    EXPECT_EQ(merged.film.alpha, whole.film.alpha);
    ASSERT_EQ(merged.film.layers.size(), whole.film.layers.size());
    for (std::size_t l = 0; l < whole.film.layers.size(); ++l)
        EXPECT_EQ(merged.film.layers[l].data, whole.film.layers[l].data)
            << whole.film.layers[l].channels[0];

    // --aov-files: the EXR keeps R, G, B, A; each layer has its own file.
    ASSERT_EQ(run(base + "--aov-files -o " + (dir / "split.exr").string(), err), 0) << slurp(err);
    const ExrImage split = read_exr_file((dir / "split.exr").string());
    EXPECT_TRUE(split.film.layers.empty());
    EXPECT_EQ(split.film.alpha, whole.film.alpha);
    const ExrImage normal = read_exr_file((dir / "split.N.exr").string());
    ASSERT_EQ(normal.film.layers.size(), 1u);
    EXPECT_EQ(normal.film.layers[0].data, layer(whole.film, "N.X")->data);
    EXPECT_TRUE(fs::exists(dir / "split.Z.exr"));
    EXPECT_TRUE(fs::exists(dir / "split.background.exr"));
}

TEST(Aov, UnknownAovNamesAreErrors) {
    try {
        (void)test::scene_desc(k_ortho + "image: {aovs: [depth, colour]}\n"
                                         "shapes: [{type: sphere, material: m}]\n");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_EQ(e.diagnostics()[0].format(),
                  "test.yaml:5:23: error: image key \"aovs\"[1]: not an AOV (expected one of: "
                  "depth, position, normal, geometric_normal, albedo, object_id, material_id, "
                  "ambient, diffuse, highlight, transmitted_highlight, mirror, refraction, "
                  "emission, background, crypto_object, crypto_material, all, hall; got "
                  "\"colour\")");
    }
    const fs::path dir = test::scratch_dir("glint_aov_", "cli");
    const fs::path scene = dir / "s.yaml", err = dir / "err.txt";
    std::ofstream(scene) << k_ortho << "shapes: [{type: sphere, material: m}]\n";
    EXPECT_EQ(run("render " + scene.string() + " --aov Z -o " + (dir / "o.exr").string(), err), 2);
    EXPECT_NE(slurp(err).find("option --aov: \"Z\" is not an AOV (expected one of: depth, "),
              std::string::npos)
        << slurp(err);
}
