// `glint render model.glb` on its own (docs/gltf.md "On its own"): the default framing against
// its closed form, the default lights' value on a flat model, `--camera NAME|INDEX` and its error,
// `--set camera...` winning over the defaults, the all-background warning; and a glTF file placed
// many times (docs/gltf.md "Placed many times"): one mesh, instances, the same pixels as copies.
#include "../unit/gltf_builder.h"
#include "../unit/test_scene.h"
#include "run_glint.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
    const fs::path dir = test::gltf_temp_root() / "standalone" / name;
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

using CliRun = glint::test::CliOutput;

// `glint ARGS`: its stdout and stderr together, and the exit code.
CliRun run_glint(const std::string& args) {
    return glint::test::run_capturing_stdout(glint::test::glint_command() + args + " 2>&1");
}

struct Rgba {
    int width = 0, height = 0;
    std::vector<float> px; // 4 floats per pixel, row 0 at the top
    const float* at(int x, int y) const {
        return &px[(static_cast<std::size_t>(y) * width + x) * 4];
    }
};

Rgba read_rgba(const std::string& file) {
    Rgba img;
    auto in = OIIO::ImageInput::open(file);
    if (!in) return img;
    img.width = in->spec().width;
    img.height = in->spec().height;
    img.px.resize(static_cast<std::size_t>(img.width) * img.height * 4);
    in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, img.px.data());
    return img;
}

// A white diffuse (specularFactor 0) box of half sizes h centred at the origin, or a quad of half
// size h.x in z = 0 facing +z when `quad`.
test::GltfBuilder white_model(Vec3d h, bool quad = false) {
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    if (quad)
        test::quad(p, n, uv, idx, static_cast<float>(h.x));
    else
        test::box(p, n, uv, idx, static_cast<float>(h.x), static_cast<float>(h.y),
                  static_cast<float>(h.z));
    const int m = b.add_material("White", {1, 1, 1, 1}, 0.0, 1.0);
    b.model.materials[m].extensions["KHR_materials_specular"] =
        test::object_value({{"specularFactor", test::number_value(0.0)}});
    b.use_extension("KHR_materials_specular");
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, uv, idx, m);
    b.add_node(node);
    return b;
}

// The documented default view (docs/gltf.md "On its own"): from the centre c of the bounds at
// azimuth 45°, elevation 30°, distance 1.05·R/sin(φ/2), φ the narrower field of view.
struct View {
    Vec3d position, u, v, w; // w towards the viewer
    double tan_half = 0, aspect = 1;
};

View default_view(const Vec3d& centre, double radius, double fov_degrees, int width, int height) {
    View view;
    view.aspect = double(width) / height;
    const double half_v = fov_degrees * k_pi / 360.0;
    const double half_h = std::atan(view.aspect * std::tan(half_v));
    const double distance = 1.05 * radius / std::sin(std::min(half_v, half_h));
    const double az = k_pi / 4, el = k_pi / 6;
    view.w = Vec3d(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    view.position = centre + distance * view.w;
    view.u = (-view.w).cross(Vec3d(0, 1, 0)).normalized();
    view.v = view.w.cross(view.u);
    view.tan_half = std::tan(half_v);
    return view;
}

// The camera ray through pixel (x, y)'s centre hits the axis-aligned box |p| <= h (slab test).
bool ray_hits_box(const View& view, int x, int y, int width, int height, const Vec3d& h) {
    const double sx = (2.0 * (x + 0.5) / width - 1.0) * view.aspect * view.tan_half;
    const double sy = (1.0 - 2.0 * (y + 0.5) / height) * view.tan_half;
    const Vec3d d = -view.w + sx * view.u + sy * view.v;
    double t0 = 0.0, t1 = 1e30;
    for (int k = 0; k < 3; ++k) {
        const double a = (-h[k] - view.position[k]) / d[k], b = (h[k] - view.position[k]) / d[k];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The number after `"key": ` in a JSON text (first occurrence).
double json_number(const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return -1.0;
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

} // namespace

TEST(GltfStandalone, DefaultViewFramesTheBoundingSphereFromThreeQuarters) {
    // A 2×1×0.5 box: its bounding sphere (radius |h| = 1.146) fits the 45° vertical view of a
    // 32×24 image; every pixel's coverage is the closed-form slab test of its centre ray, and
    // the outermost rows and columns stay background (the 5 % margin).
    const fs::path dir = temp_dir("framing");
    const Vec3d h(1.0, 0.5, 0.25);
    ASSERT_TRUE(white_model(h).write((dir / "box.glb").string(), false, true));
    const std::string out = (dir / "box.exr").string();
    const CliRun r = run_glint("render " + (dir / "box.glb").string() + " -o " + out +
                               " --width 32 --height 24");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("box.glb: no camera; a default camera (fov 45) looks at the centre of "
                            "the model's bounds from above front right (azimuth 45, elevation "
                            "30), the bounding sphere in frame"),
              std::string::npos)
        << r.output;
    const Rgba img = read_rgba(out);
    ASSERT_EQ(img.width, 32);
    const View view = default_view(Vec3d(0.0), h.length(), 45.0, 32, 24);
    int covered = 0, mismatched = 0, on_border = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool hit = img.at(x, y)[3] > 0.5f;
            covered += hit;
            mismatched += hit != ray_hits_box(view, x, y, 32, 24, h);
            on_border += hit && (x == 0 || y == 0 || x == 31 || y == 23);
        }
    EXPECT_GT(covered, 100); // the box is large in the frame, not a speck
    EXPECT_EQ(mismatched, 0);
    EXPECT_EQ(on_border, 0);
}

TEST(GltfStandalone, FlatModelIsLitByTheKeyFillAndAmbient) {
    // A white diffuse quad facing +z (like TwoSidedPlane) seen from the default view: the pixel
    // at the image centre (the quad's centre) is 0.75·(n·k) + 0.3·(n·f) + 0.15 with the key
    // k ∝ w + 0.6v − 0.5u and the fill f ∝ w + 0.7u − 0.2v in the camera's frame; never black.
    const fs::path dir = temp_dir("flat");
    ASSERT_TRUE(white_model(Vec3d(1.0), true).write((dir / "plane.glb").string(), false, true));
    const std::string out = (dir / "plane.exr").string();
    const CliRun r = run_glint("render " + (dir / "plane.glb").string() + " -o " + out +
                               " --width 32 --height 32");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("plane.glb: no lights; a default key light (intensity 0.75) from above "
                            "left of the camera and a fill light (0.3) from its right"),
              std::string::npos)
        << r.output;
    const View view = default_view(Vec3d(0.0), std::sqrt(2.0), 45.0, 32, 32);
    const Vec3d n(0, 0, 1);
    const Vec3d key = (view.w + 0.6 * view.v - 0.5 * view.u).normalized();
    const Vec3d fill = (view.w + 0.7 * view.u - 0.2 * view.v).normalized();
    const double expected =
        0.75 * std::max(0.0, n.dot(key)) + 0.3 * std::max(0.0, n.dot(fill)) + 0.15;
    const Rgba img = read_rgba(out);
    ASSERT_EQ(img.width, 32);
    // Pixels (15, 15) to (16, 16) surround the centre; a diffuse plane under directional lights
    // is uniform, so any of them has the value.
    EXPECT_NEAR(img.at(16, 16)[0], expected, 1e-4);
    EXPECT_NEAR(img.at(15, 15)[1], expected, 1e-4);
    EXPECT_GT(expected, 0.5);
    // The background is the documented 18 % grey.
    EXPECT_NEAR(img.at(0, 0)[0], 0.18, 1e-6);
}

TEST(GltfStandalone, SetCameraWinsOverTheDefaults) {
    // --set camera.position/look_at on a standalone file: a head-on view from 4 units, where the
    // quad (half size 1) covers 2·12·(1/4)/tan(22.5°) = 14.5 rows of 24.
    const fs::path dir = temp_dir("set_camera");
    ASSERT_TRUE(white_model(Vec3d(1.0), true).write((dir / "plane.glb").string(), false, true));
    const std::string out = (dir / "plane.exr").string();
    const CliRun r = run_glint("render " + (dir / "plane.glb").string() + " -o " + out +
                               " --width 32 --height 24 --set 'camera.position=[0, 0, 4]' "
                               "--set 'camera.look_at=[0, 0, 0]'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("plane.glb: the camera keys written replace the default camera's"),
              std::string::npos)
        << r.output;
    const Rgba img = read_rgba(out);
    ASSERT_EQ(img.width, 32);
    int rows = 0, columns = 0;
    for (int y = 0; y < 24; ++y) rows += img.at(16, y)[3] > 0.5f;
    for (int x = 0; x < 32; ++x) columns += img.at(x, 12)[3] > 0.5f;
    const double half = 12.0 * 0.25 / std::tan(k_pi / 8);
    EXPECT_NEAR(rows, 2 * half, 1.0);
    EXPECT_NEAR(columns, 2 * half, 1.0); // square pixels
    // A fov alone keeps the default view and refits the distance to it: at 30° the box still
    // fits (coverage equals the slab test with the 30° view).
    const std::string box_out = (dir / "box.exr").string();
    const Vec3d h(1.0, 0.5, 0.25);
    ASSERT_TRUE(white_model(h).write((dir / "box.glb").string(), false, true));
    const CliRun f = run_glint("render " + (dir / "box.glb").string() + " -o " + box_out +
                               " --width 32 --height 24 --set camera.fov=30");
    ASSERT_EQ(f.exit_code, 0) << f.output;
    const Rgba box = read_rgba(box_out);
    ASSERT_EQ(box.width, 32);
    const View view = default_view(Vec3d(0.0), h.length(), 30.0, 32, 24);
    int mismatched = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x)
            mismatched += (box.at(x, y)[3] > 0.5f) != ray_hits_box(view, x, y, 32, 24, h);
    EXPECT_EQ(mismatched, 0);
}

TEST(GltfStandalone, AllBackgroundWarnsNamingTheFrame) {
    const fs::path dir = temp_dir("background");
    ASSERT_TRUE(white_model(Vec3d(1.0), true).write((dir / "plane.glb").string(), false, true));
    const std::string out = (dir / "plane.exr").string();
    const CliRun r = run_glint("render " + (dir / "plane.glb").string() + " -o " + out +
                               " --width 8 --height 8 --set 'camera.look_at=[0, 0, 100]'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("glint: warning: frame 0: every pixel is background (no camera ray "
                            "hit a shape; check the camera)"),
              std::string::npos)
        << r.output;
    // A frame that shows the model does not warn.
    const CliRun ok = run_glint("render " + (dir / "plane.glb").string() + " -o " + out +
                                " --width 8 --height 8");
    ASSERT_EQ(ok.exit_code, 0) << ok.output;
    EXPECT_EQ(ok.output.find("every pixel is background"), std::string::npos) << ok.output;
}

TEST(GltfStandalone, CameraOptionPicksAGltfCameraByNameOrIndex) {
    // Two cameras on the axis of a white quad (half size 1): Near at z = 3, Far at z = 8; the
    // quad covers 2·12·(1/z)/tan(22.5°) rows of 24.
    const fs::path dir = temp_dir("camera_option");
    test::GltfBuilder b = white_model(Vec3d(1.0), true);
    for (const auto& [name, z] : {std::pair<const char*, double>{"Near", 3.0}, {"Far", 8.0}}) {
        tinygltf::Camera cam;
        cam.type = "perspective";
        cam.name = name;
        cam.perspective.yfov = k_pi / 4;
        cam.perspective.znear = 0.1;
        b.model.cameras.push_back(cam);
        tinygltf::Node node;
        node.camera = static_cast<int>(b.model.cameras.size()) - 1;
        node.translation = {0, 0, z};
        b.add_node(node);
    }
    const std::string file = (dir / "two.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const auto rows_of = [&](const std::string& option, double z) {
        const std::string out = (dir / "two.exr").string();
        const CliRun r =
            run_glint("render " + file + " -o " + out + " --width 32 --height 24 " + option);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const Rgba img = read_rgba(out);
        int rows = 0;
        for (int y = 0; y < img.height; ++y) rows += img.at(16, y)[3] > 0.5f;
        EXPECT_NEAR(rows, 24.0 / z / std::tan(k_pi / 8), 1.0) << option;
        return r.output;
    };
    rows_of("", 3.0); // the first camera by default
    EXPECT_NE(rows_of("--camera Far", 8.0).find("two.glb: using its camera \"Far\""),
              std::string::npos);
    rows_of("--camera 1", 8.0);
    rows_of("--camera 0", 3.0);
    // --set camera keys still apply after --camera.
    rows_of("--camera Near --set 'camera.position=[0, 0, 8]' --set 'camera.look_at=[0, 0, 0]'",
            8.0);

    const CliRun bad =
        run_glint("render " + file + " -o " + (dir / "x.exr").string() + " --camera Nope");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--camera Nope: error: camera key \"gltf\": no camera \"Nope\" in "
                              "the scene's glTF files (expected one of: Near, Far, or an index 0 "
                              "to 1)"),
              std::string::npos)
        << bad.output;
    EXPECT_FALSE(fs::exists(dir / "x.exr"));

    // From a YAML scene with its own camera: --camera replaces it with the glTF file's.
    const fs::path yaml = dir / "scene.yaml";
    std::ofstream(yaml) << "glint: 1\nimage: {resolution: [32, 24]}\n"
                           "camera: {position: [0, 0, 30], look_at: [0, 0, 0]}\n"
                           "lights: [{type: directional, direction: [0, 0, -1]}]\n"
                           "shapes: [{type: gltf, file: two.glb}]\n";
    const std::string out = (dir / "scene.exr").string();
    const CliRun y = run_glint("render " + yaml.string() + " -o " + out + " --camera Near");
    ASSERT_EQ(y.exit_code, 0) << y.output;
    const Rgba img = read_rgba(out);
    int rows = 0;
    for (int yy = 0; yy < img.height; ++yy) rows += img.at(16, yy)[3] > 0.5f;
    EXPECT_NEAR(rows, 24.0 / 3.0 / std::tan(k_pi / 8), 1.0);
}

TEST(GltfStandalone, FilePlacedManyTimesIsOneMeshPlacedByInstances) {
    // Three placements of one file against three copies of it (three files, each placed once
    // and baked): the same pixels, and --stats shows 1 mesh and 3 instances against 3 meshes.
    const fs::path dir = temp_dir("placements");
    const Vec3d h(0.5, 0.5, 0.5);
    test::GltfBuilder b = white_model(h);
    for (const char* name : {"a.glb", "b.glb", "c.glb"})
        ASSERT_TRUE(b.write((dir / name).string(), false, true));
    const auto scene = [&](const fs::path& yaml, const std::vector<std::string>& files) {
        std::ofstream s(yaml);
        s << "glint: 1\nimage: {resolution: [32, 24]}\n"
             "camera: {position: [1, 2, 6], look_at: [1, 0, 0]}\n"
             "lights: [{type: directional, direction: [-0.3, -1, -0.5]}]\nshapes:\n";
        for (std::size_t i = 0; i < files.size(); ++i)
            s << "  - {type: gltf, file: " << files[i] << ", transform: [{rotate: [0, " << 20 * i
              << ", 0]}, {translate: [" << 1.25 * double(i) << ", 0, 0]}]}\n";
    };
    scene(dir / "shared.yaml", {"a.glb", "a.glb", "a.glb"});
    scene(dir / "copies.yaml", {"a.glb", "b.glb", "c.glb"});
    for (const char* name : {"shared", "copies"}) {
        const std::string base = (dir / name).string();
        const CliRun r =
            run_glint("render " + base + ".yaml -o " + base + ".exr --stats " + base + ".json");
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const std::string shared = read_text(dir / "shared.json");
    const std::string copies = read_text(dir / "copies.json");
    EXPECT_NE(shared.find("\"geometry\": {\"shapes\": 3, \"meshes\": 1, \"definitions\": 1, "
                          "\"instances\": 3}"),
              std::string::npos)
        << shared;
    EXPECT_NE(copies.find("\"geometry\": {\"shapes\": 3, \"meshes\": 3, \"definitions\": 0, "
                          "\"instances\": 0}"),
              std::string::npos)
        << copies;
    // total is the whole wall time: at least the sum of its stages.
    const double total = json_number(shared, "total");
    EXPECT_GE(total, json_number(shared, "load") + json_number(shared, "build") +
                         json_number(shared, "render") + json_number(shared, "write"));
    const Rgba a = read_rgba((dir / "shared.exr").string());
    const Rgba c = read_rgba((dir / "copies.exr").string());
    ASSERT_EQ(a.px.size(), c.px.size());
    ASSERT_FALSE(a.px.empty());
    int covered = 0, different = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < a.px.size(); ++i) {
        covered += i % 4 == 3 && a.px[i] > 0.5f;
        different += a.px[i] != c.px[i];
        worst = std::max(worst, double(std::fabs(a.px[i] - c.px[i])));
    }
    EXPECT_GT(covered, 50);
    EXPECT_EQ(different, 0) << "largest difference " << worst;
}

TEST(GltfStandalone, GpuInstancingIsOneMeshPlacedByInstancesLikeNodes) {
    // EXT_mesh_gpu_instancing (its README, "Transformation Order"): a node with three instances
    // (T·R·S each, under the node's own transform) against the same three placements written
    // as three child nodes of a node with that transform. Both are one mesh placed by three
    // Embree instances with bit-identical matrices, so the pixels are identical.
    const fs::path dir = temp_dir("gpu_instancing");
    const float q = 0.70710678f; // 90° about y, the same float in both files
    const std::vector<float> t = {0, 0, 0, 1.25f, 0, 0, 2.5f, 0, 0};
    const std::vector<float> r = {0, 0, 0, 1, 0, q, 0, q, 0.5f, 0.5f, 0.5f, 0.5f};
    const std::vector<float> s = {1, 1, 1, 0.5f, 1, 1, 1, 0.5f, 1};
    const auto model = [&](bool instanced) {
        test::GltfBuilder b = white_model(Vec3d(0.5, 0.3, 0.15));
        tinygltf::Node& node = b.model.nodes[0];
        node.translation = {-1, 0.25, 0};
        node.rotation = {0, 0, 0.25, 0.9682458365518543}; // tilted about z
        if (instanced) {
            node.extensions["EXT_mesh_gpu_instancing"] = test::object_value(
                {{"attributes",
                  test::object_value(
                      {{"TRANSLATION", tinygltf::Value(b.add_floats(t, TINYGLTF_TYPE_VEC3, 3))},
                       {"ROTATION", tinygltf::Value(b.add_floats(r, TINYGLTF_TYPE_VEC4, 4))},
                       {"SCALE", tinygltf::Value(b.add_floats(s, TINYGLTF_TYPE_VEC3, 3))}})}});
            b.use_extension("EXT_mesh_gpu_instancing");
            return b;
        }
        const int mesh = node.mesh;
        node.mesh = -1;
        for (std::size_t i = 0; i < 3; ++i) {
            tinygltf::Node child;
            child.mesh = mesh;
            child.translation = {t[3 * i], t[3 * i + 1], t[3 * i + 2]};
            child.rotation = {r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]};
            child.scale = {s[3 * i], s[3 * i + 1], s[3 * i + 2]};
            const int index = b.add_node(child, false); // reallocates b.model.nodes
            b.model.nodes[0].children.push_back(index);
        }
        return b;
    };
    ASSERT_TRUE(model(true).write((dir / "instanced.gltf").string(), true, false));
    ASSERT_TRUE(model(false).write((dir / "nodes.gltf").string(), true, false));
    for (const char* name : {"instanced", "nodes"}) {
        const std::string base = (dir / name).string();
        std::ofstream(base + ".yaml")
            << "glint: 1\nimage: {resolution: [32, 24]}\n"
               "camera: {position: [0.6, 1.5, 3.5], look_at: [0.6, 0.6, 0]}\n"
               "lights: [{type: directional, direction: [-0.3, -1, -0.5]}]\n"
               "shapes: [{type: gltf, file: "
            << name << ".gltf}]\n";
        const CliRun run =
            run_glint("render " + base + ".yaml -o " + base + ".exr --stats " + base + ".json");
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.output.find("EXT_mesh_gpu_instancing"), std::string::npos) << run.output;
        const std::string stats = read_text(base + ".json");
        EXPECT_NE(stats.find("\"geometry\": {\"shapes\": 3, \"meshes\": 1, \"definitions\": 1, "
                             "\"instances\": 3}"),
                  std::string::npos)
            << name << ": " << stats;
    }
    const Rgba a = read_rgba((dir / "instanced.exr").string());
    const Rgba c = read_rgba((dir / "nodes.exr").string());
    ASSERT_EQ(a.px.size(), c.px.size());
    ASSERT_FALSE(a.px.empty());
    int covered = 0, different = 0;
    for (std::size_t i = 0; i < a.px.size(); ++i) {
        covered += i % 4 == 3 && a.px[i] > 0.5f;
        different += a.px[i] != c.px[i];
    }
    EXPECT_GT(covered, 40) << "pixels covered";
    EXPECT_EQ(different, 0);
}
