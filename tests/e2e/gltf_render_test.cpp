// glTF scenes rendered end to end, against closed forms: a head-on lit diffuse quad, the
// silhouette of a quad seen through a glTF camera, the KHR_materials_volume slab, a textured quad,
// and `glint render model.glb` on its own.
#include "../unit/gltf_builder.h"
#include "../unit/pbr_reference.h"
#include "../unit/test_scene.h"
#include "run_glint.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
    const fs::path dir = test::gltf_temp_root() / "render" / name;
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

// A diffuse (specularFactor 0) quad of half size `half` at z = 0 facing +z.
test::GltfBuilder diffuse_quad(const std::vector<double>& base, float half = 1.0f) {
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx, half);
    const int m = b.add_material("Matte", base, 0.0, 1.0);
    b.model.materials[m].extensions["KHR_materials_specular"] =
        test::object_value({{"specularFactor", test::number_value(0.0)}});
    b.use_extension("KHR_materials_specular");
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, uv, idx, m);
    b.add_node(node);
    return b;
}

void add_light(test::GltfBuilder& b, const std::string& type, double intensity,
               std::vector<double> translation) {
    tinygltf::Light l;
    l.type = type;
    l.intensity = intensity;
    l.color = {1, 1, 1};
    b.model.lights.push_back(l);
    tinygltf::Node node;
    node.translation = std::move(translation);
    node.extensions["KHR_lights_punctual"] = test::object_value(
        {{"light", tinygltf::Value(static_cast<int>(b.model.lights.size()) - 1)}});
    b.add_node(node);
    b.use_extension("KHR_lights_punctual");
}

using CliRun = glint::test::CliOutput;

// `glint ARGS`: its stdout and stderr together, and the exit code.
CliRun run_glint(const std::string& args) {
    return glint::test::run_capturing_stdout(glint::test::glint_command() + args + " 2>&1");
}

constexpr const char* k_no_ambient = "integrator: {ambient: 0}\n";

} // namespace

TEST(GltfRender, HeadOnLitDiffuseQuadHasTheClosedFormValue) {
    const fs::path dir = temp_dir("lambert");
    // A point light of 4π cd at distance 2 on the axis: glint I = 4π/π = 4, E = I/d² = 1, so the
    // centre pixel is k_dr·F_dr·E·cosθ = base colour. A directional light of 2π lux instead:
    // 2·base.
    test::GltfBuilder point = diffuse_quad({0.6, 0.3, 0.15, 1.0});
    add_light(point, "point", 4.0 * k_pi, {0, 0, 2});
    test::GltfBuilder sun = diffuse_quad({0.6, 0.3, 0.15, 1.0});
    add_light(sun, "directional", 2.0 * k_pi, {0, 0, 2});
    ASSERT_TRUE(point.write((dir / "point.glb").string(), false, true));
    ASSERT_TRUE(sun.write((dir / "sun.glb").string(), false, true));
    for (const auto& [file, scale] : {std::pair{"point.glb", 1.0}, std::pair{"sun.glb", 2.0}}) {
        const Film f = test::render_film(
            std::string("glint: 1\nimage: {resolution: [9, 9]}\n") + k_no_ambient +
            "camera: {type: orthographic, height: 1, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
            "shapes: [{type: gltf, file: " +
            (dir / file).string() + "}]\n");
        test::expect_color(f.pixel(4, 4), 0.6 * scale, 0.3 * scale, 0.15 * scale, 1e-5);
        if (scale == 1.0) {
            // Off-axis pixels follow the inverse square law and cosθ: E = I·(2/r)/r² = 4·2/r³.
            const double x = (0 + 0.5) / 9.0 - 0.5, y = 0.5 - (0 + 0.5) / 9.0;
            const double r = std::sqrt(x * x + y * y + 4.0);
            test::expect_color(f.pixel(0, 0), 0.6 * 8 / (r * r * r), 0.3 * 8 / (r * r * r),
                               0.15 * 8 / (r * r * r), 1e-5);
        }
    }
}

TEST(GltfRender, SilhouetteThroughAGltfCameraIsWhereTheProjectionSaysSo) {
    const fs::path dir = temp_dir("silhouette");
    // Quad of half size 1 at distance 5, yfov 0.5 rad: its edges project to ±(1/5)/tan(0.25) of
    // the half image, i.e. rows and columns 100 ± 78.33 of a 200×200 image.
    test::GltfBuilder b = diffuse_quad({1, 1, 1, 1});
    add_light(b, "directional", k_pi, {0, 0, 1});
    tinygltf::Camera cam;
    cam.type = "perspective";
    cam.name = "Front";
    cam.perspective.yfov = 0.5;
    cam.perspective.aspectRatio = 1.0;
    cam.perspective.znear = 0.1;
    b.model.cameras.push_back(cam);
    tinygltf::Node cam_node;
    cam_node.camera = 0;
    cam_node.translation = {0, 0, 5};
    b.add_node(cam_node);
    ASSERT_TRUE(b.write((dir / "cam.gltf").string(), true, false));
    const Film f = test::render_film(std::string("glint: 1\nimage: {resolution: [200, 200]}\n") +
                                     k_no_ambient +
                                     "camera: {gltf: Front}\n"
                                     "shapes: [{type: gltf, file: " +
                                     (dir / "cam.gltf").string() + "}]\n");
    int lo_x = 1000, hi_x = -1, lo_y = 1000, hi_y = -1;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            if (f.pixel(x, y)[0] > 0.5f) {
                lo_x = std::min(lo_x, x);
                hi_x = std::max(hi_x, x);
                lo_y = std::min(lo_y, y);
                hi_y = std::max(hi_y, y);
            }
    const double half = 100.0 * (1.0 / 5.0) / std::tan(0.25);
    // Pixel centres inside the edge: first x with x + 0.5 > 100 − half, last with x + 0.5 < 100 +
    // half.
    const int first = static_cast<int>(std::ceil(100.0 - half - 0.5));
    const int last = static_cast<int>(std::floor(100.0 + half - 0.5));
    EXPECT_EQ(lo_x, first);
    EXPECT_EQ(hi_x, last);
    EXPECT_EQ(lo_y, first);
    EXPECT_EQ(hi_y, last);
}

namespace {

// A closed box of half sizes (1, 1, thickness/2), outward normals, with `material`.
void add_box(test::GltfBuilder& b, double thickness, int material) {
    const float h = static_cast<float>(thickness / 2);
    std::vector<float> p;
    std::vector<std::uint16_t> idx;
    const float s[8][3] = {{-1, -1, -h}, {1, -1, -h}, {1, 1, -h}, {-1, 1, -h},
                           {-1, -1, h},  {1, -1, h},  {1, 1, h},  {-1, 1, h}};
    for (const auto& v : s) p.insert(p.end(), v, v + 3);
    idx = {4, 5, 6, 4, 6, 7, 1, 0, 3, 1, 3, 2, 0, 4, 7, 0, 7, 3,
           5, 1, 2, 5, 2, 6, 3, 7, 6, 3, 6, 2, 0, 1, 5, 0, 5, 4};
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, {}, {}, idx, material);
    b.add_node(node);
}

} // namespace

TEST(GltfRender, VolumeAttenuationOfASlabMatchesBeerLambert) {
    const fs::path dir = temp_dir("slab");
    // Transmission 1, ior 1 (no Fresnel reflection, no bending): seen head-on against a white
    // background, a slab of thickness d transmits exp(−d·(−ln c)/attenuationDistance) per band.
    const double c[3] = {0.5, 0.8, 0.2}, distance = 1.5;
    for (double d : {0.25, 1.0, 3.0}) {
        test::GltfBuilder b;
        const int m = b.add_material("Glass", {1, 1, 1, 1}, 0.0, 0.0);
        auto& ext = b.model.materials[m].extensions;
        ext["KHR_materials_transmission"] =
            test::object_value({{"transmissionFactor", test::number_value(1.0)}});
        ext["KHR_materials_ior"] = test::object_value({{"ior", test::number_value(1.0)}});
        ext["KHR_materials_volume"] =
            test::object_value({{"attenuationColor", test::array3(c[0], c[1], c[2])},
                                {"attenuationDistance", test::number_value(distance)},
                                {"thicknessFactor", test::number_value(d)}});
        for (const char* e :
             {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume"})
            b.use_extension(e);
        add_box(b, d, m);
        const std::string file = (dir / ("slab" + std::to_string(d) + ".glb")).string();
        ASSERT_TRUE(b.write(file, false, true));
        const Film f = test::render_film(
            std::string("glint: 1\nimage: {resolution: [5, 5]}\nbackground: 1\n") + k_no_ambient +
            "camera: {type: orthographic, height: 1, position: [0, 0, 10], look_at: [0, 0, 0]}\n"
            "shapes: [{type: gltf, file: " +
            file + "}]\n");
        for (int band = 0; band < 3; ++band) {
            const double expected = std::exp(-d * (-std::log(c[band]) / distance));
            // Float colours, and float hit points whose offset origins shorten the path by ~1e-5:
            // 1e-4 relative (measured: 2.2e-5 at worst).
            EXPECT_NEAR(f.pixel(2, 2)[band], expected, 1e-4 * expected)
                << "d = " << d << ", band " << band;
        }
    }
}

namespace {

// A 2×2 PNG, red green / blue white, on the quad with uv (0,0) at the top left, base colour
// factor 0.5, nearest filtering, `wrap`, an optional KHR_texture_transform; lit head-on by π lux
// (glint I = 1), seen by a 4×4 orthographic view whose pixel centres are at u, v = 1/8, 3/8, 5/8,
// 7/8. Pixel = 0.5 · linear(texel).
Film textured_quad(const fs::path& dir, int wrap, const tinygltf::Value* transform,
                   int wrap_t = -1) {
    const fs::path png = dir / "tex.png";
    {
        auto out = OIIO::ImageOutput::create(png.string());
        const unsigned char pixels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
        out->open(png.string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8));
        out->write_image(OIIO::TypeDesc::UINT8, pixels);
        out->close();
    }
    std::ifstream in(png, std::ios::binary);
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>()};
    test::GltfBuilder b = diffuse_quad({0.5, 0.5, 0.5, 1.0});
    add_light(b, "directional", k_pi, {0, 0, 1});
    tinygltf::Image image;
    image.bufferView = b.add_view(bytes.data(), bytes.size());
    image.mimeType = "image/png";
    b.model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
    sampler.wrapS = wrap;
    sampler.wrapT = wrap_t < 0 ? wrap : wrap_t;
    b.model.samplers.push_back(sampler);
    tinygltf::Texture tex;
    tex.source = 0;
    tex.sampler = 0;
    b.model.textures.push_back(tex);
    b.model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    if (transform) {
        b.model.materials[0]
            .pbrMetallicRoughness.baseColorTexture.extensions["KHR_texture_transform"] = *transform;
        b.use_extension("KHR_texture_transform");
    }
    const std::string file = (dir / "tex.glb").string();
    EXPECT_TRUE(b.write(file, false, true));
    const SceneDesc desc = test::scene_desc(
        std::string("glint: 1\nimage: {resolution: [4, 4]}\n") + k_no_ambient +
        "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: gltf, file: " +
        file + "}]\n");
    auto scene =
        build_render_scene(desc, test::builtin_registry(), AccelOptions{}, GLINT_OCIO_CONFIG);
    return render(*scene, RenderOptions{}).film;
}

const Color k_red(0.5f, 0, 0), k_green(0, 0.5f, 0), k_blue(0, 0, 0.5f), k_white(0.5f);

void expect_texel(const Film& f, int x, int y, const Color& c) {
    test::expect_color(f.pixel(x, y), c[0], c[1], c[2], 1e-4);
}

} // namespace

TEST(GltfRender, TexturedQuadShowsTheEmbeddedImageTimesBaseColor) {
    const Film f = textured_quad(temp_dir("texture"), TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE, nullptr);
    // Top left quarter red, top right green, bottom left blue, bottom right white (sRGB 1 = 1).
    expect_texel(f, 0, 0, k_red);
    expect_texel(f, 3, 0, k_green);
    expect_texel(f, 0, 3, k_blue);
    expect_texel(f, 3, 3, k_white);
}

TEST(GltfRender, SamplerWrapsEachAxisMirroredOrClamped) {
    // wrapS MIRRORED_REPEAT, wrapT CLAMP_TO_EDGE (glTF 2.0 §3.8.4) with uv' = 2·uv: texel
    // centres u = 1/8 .. 7/8 read u' = 1/4, 3/4, 5/4 → 3/4, 7/4 → 1/4 (red green green red, not
    // repeat's red green red green); v' = 5/4 and 7/4 clamp to the bottom row (blue white).
    const tinygltf::Value scale = test::object_value(
        {{"scale",
          tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(2.0), tinygltf::Value(2.0)})}});
    const Film f = textured_quad(temp_dir("wrap_axes"), TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT,
                                 &scale, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE);
    expect_texel(f, 0, 0, k_red);
    expect_texel(f, 1, 0, k_green);
    expect_texel(f, 2, 0, k_green);
    expect_texel(f, 3, 0, k_red);
    expect_texel(f, 0, 2, k_blue);
    expect_texel(f, 2, 2, k_white);
    expect_texel(f, 3, 3, k_blue);
}

TEST(GltfRender, TextureTransformOffsetRotationScale) {
    // KHR_texture_transform: uv' = T·R·S·uv, R = [cos r, sin r; −sin r, cos r]; repeat wrap.
    const tinygltf::Value offset = test::object_value(
        {{"offset",
          tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(0.5), tinygltf::Value(0.0)})}});
    Film f = textured_quad(temp_dir("offset"), TINYGLTF_TEXTURE_WRAP_REPEAT, &offset);
    // u' = u + 1/2: the columns swap.
    expect_texel(f, 0, 0, k_green);
    expect_texel(f, 3, 0, k_red);
    expect_texel(f, 0, 3, k_white);

    const tinygltf::Value rotation =
        test::object_value({{"rotation", test::number_value(k_pi / 2)}});
    f = textured_quad(temp_dir("rotation"), TINYGLTF_TEXTURE_WRAP_REPEAT, &rotation);
    // r = π/2: (u, v)' = (v, −u). (1/8, 1/8) → (1/8, 7/8) blue; (7/8, 1/8) → (1/8, 1/8) red;
    // (1/8, 7/8) → (7/8, 7/8) white; (7/8, 7/8) → (7/8, 1/8) green.
    expect_texel(f, 0, 0, k_blue);
    expect_texel(f, 3, 0, k_red);
    expect_texel(f, 0, 3, k_white);
    expect_texel(f, 3, 3, k_green);

    const tinygltf::Value scale = test::object_value(
        {{"scale",
          tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(2.0), tinygltf::Value(1.0)})}});
    f = textured_quad(temp_dir("scale"), TINYGLTF_TEXTURE_WRAP_REPEAT, &scale);
    // u' = 2u: red, green, red, green along the top row.
    expect_texel(f, 0, 0, k_red);
    expect_texel(f, 1, 0, k_green);
    expect_texel(f, 2, 0, k_red);
    expect_texel(f, 3, 0, k_green);
}

// The default camera and lights of a file on its own: tests/e2e/gltf_standalone_test.cpp.

TEST(GltfRender, GlbOnItsOwnUsesItsCameraAndAspectRatio) {
    const fs::path dir = temp_dir("standalone_camera");
    // Camera 4 units in front of a white quad of half size 1, yfov 0.5, aspectRatio 2: the image
    // is 640×320, and the quad's half height covers 160·(1/4)/tan(0.25) = 156.6 rows.
    test::GltfBuilder b = diffuse_quad({1, 1, 1, 1});
    add_light(b, "directional", k_pi, {0, 0, 1});
    tinygltf::Camera cam;
    cam.type = "perspective";
    cam.name = "Wide";
    cam.perspective.yfov = 0.5;
    cam.perspective.aspectRatio = 2.0;
    cam.perspective.znear = 0.1;
    b.model.cameras.push_back(cam);
    tinygltf::Node cam_node;
    cam_node.camera = 0;
    cam_node.translation = {0, 0, 4};
    b.add_node(cam_node);
    const std::string file = (dir / "wide.gltf").string();
    ASSERT_TRUE(b.write(file, true, false));
    const std::string out = (dir / "wide.exr").string();
    const CliRun r = run_glint("render " + file + " -o " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("wide.gltf: using its camera \"Wide\" (640x320)"), std::string::npos)
        << r.output;
    auto image = OIIO::ImageInput::open(out);
    ASSERT_TRUE(image) << r.output;
    ASSERT_EQ(image->spec().width, 640);
    ASSERT_EQ(image->spec().height, 320);
    std::vector<float> px(640 * 320 * 3);
    ASSERT_TRUE(image->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
    int lit_rows = 0, lit_columns = 0;
    for (int y = 0; y < 320; ++y) lit_rows += px[(y * 640 + 320) * 3] > 0.5f;
    for (int x = 0; x < 640; ++x) lit_columns += px[(160 * 640 + x) * 3] > 0.5f;
    const double half = 160.0 * 0.25 / std::tan(0.25);
    // Square pixels: the quad is as wide as it is tall (±1 pixel at each edge).
    EXPECT_NEAR(lit_rows, 2 * half, 2.0);
    EXPECT_NEAR(lit_columns, 2 * half, 2.0);

    // A resolution given with --set wins over the camera's aspect ratio.
    const std::string square = (dir / "square.exr").string();
    const CliRun s =
        run_glint("render " + file + " -o " + square + " --set image.resolution=[50,50]");
    EXPECT_EQ(s.exit_code, 0) << s.output;
    auto square_image = OIIO::ImageInput::open(square);
    ASSERT_TRUE(square_image) << s.output;
    EXPECT_EQ(square_image->spec().width, 50);
    EXPECT_EQ(square_image->spec().height, 50);
}

TEST(GltfRender, CheckedInFileWithTheDefaultSpecularTerm) {
    // tests/data/gltf/lamp_quad.gltf: a grey (0.5) dielectric quad, roughness 1, ior 1.5 by
    // default, and a 4π cd point light 2 units in front: I = 4, E = 4/2² = 1 at the centre, seen
    // head-on (N·L = N·V = N·H = V·H = 1). glTF Appendix B with α = 1: D = 1/π, V = 1/4,
    // F = F0 = ((1.5−1)/(1.5+1))² = 0.04, so the highlight π·F·D·V = 0.01; the coupled diffuse
    // term is 0.5·(1 − E(1))²/(1 − Ē) (pbr_reference.h). No mirror ray at roughness 1.
    const std::string file = std::string(GLINT_SOURCE_DIR) + "/tests/data/gltf/lamp_quad.gltf";
    const Film f = test::render_film(
        std::string("glint: 1\nimage: {resolution: [9, 9]}\n") + k_no_ambient +
        "camera: {type: orthographic, height: 0.5, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: gltf, file: " +
        file + "}]\n");
    const double expected = 0.01 + 0.5 * test::coupled_diffuse(0.04, 1.0, 1.0, 1.0, 1.0);
    test::expect_color(f.pixel(4, 4), expected, expected, expected, 1e-5);
}

namespace {

// A 2×2 PNG of 8-bit texels, rows top to bottom, as bytes.
std::vector<unsigned char> png_2x2(const fs::path& file, const unsigned char (&texels)[12]) {
    auto out = OIIO::ImageOutput::create(file.string());
    out->open(file.string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8));
    out->write_image(OIIO::TypeDesc::UINT8, texels);
    out->close();
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Texture `image` of `b` as a glTF texture with nearest filtering; returns its index.
int add_texture(test::GltfBuilder& b, const std::vector<unsigned char>& png) {
    tinygltf::Image image;
    image.bufferView = b.add_view(png.data(), png.size());
    image.mimeType = "image/png";
    b.model.images.push_back(image);
    if (b.model.samplers.empty()) {
        tinygltf::Sampler sampler;
        sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
        sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        b.model.samplers.push_back(sampler);
    }
    tinygltf::Texture tex;
    tex.source = static_cast<int>(b.model.images.size()) - 1;
    tex.sampler = 0;
    b.model.textures.push_back(tex);
    return static_cast<int>(b.model.textures.size()) - 1;
}

// `b` rendered by a 4×4 orthographic view of the unit quad (pixel centres at u, v = 1/8, 3/8,
// 5/8, 7/8), without ambient light.
Film render_quad(const test::GltfBuilder& b, const fs::path& dir) {
    const std::string file = (dir / "quad.glb").string();
    EXPECT_TRUE(const_cast<test::GltfBuilder&>(b).write(file, false, true));
    const SceneDesc desc = test::scene_desc(
        std::string("glint: 1\nimage: {resolution: [4, 4]}\n") + k_no_ambient +
        "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: gltf, file: " +
        file + "}]\n");
    auto scene =
        build_render_scene(desc, test::builtin_registry(), AccelOptions{}, GLINT_OCIO_CONFIG);
    return render(*scene, RenderOptions{}).film;
}

} // namespace

TEST(GltfRender, MetallicRoughnessTextureIsReadPerTexel) {
    // The white mirrors: metallicFactor 1 (glTF's default) × a texture whose blue
    // channel says where the metal is. Texels (R, G, B) = (0, G, B), linear (§3.9.3): roughness
    // G/255, metalness B/255. Lit and seen head-on (π lux, glint I = 1; N·L = N·V = N·H = 1)
    // against black, base colour b = (0.8, 0.4, 0.2):
    // - metal (B = 255): F = F0 = b, D = 1/(πα²), V = 1/4, so the pixel is π·F·D·V = b/(4α²),
    //   α = roughness²; no diffuse term under a metal;
    // - dielectric (B = 0) with specularFactor 0 (F0_d = F90_d = 0): Lambert's b.
    // An sRGB-decoded G = 128 would be roughness 0.216, α² = 0.0022: 115·b instead of 3.94·b.
    const fs::path dir = temp_dir("metal_rough");
    const unsigned char texels[12] = {0, 255, 255, 0, 128, 255, 0, 255, 0, 0, 128, 0};
    test::GltfBuilder b = diffuse_quad({0.8, 0.4, 0.2, 1.0});
    add_light(b, "directional", k_pi, {0, 0, 1});
    tinygltf::Material& m = b.model.materials[0];
    m.pbrMetallicRoughness.metallicFactor = 1.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0;
    m.pbrMetallicRoughness.metallicRoughnessTexture.index =
        add_texture(b, png_2x2(dir / "mr.png", texels));
    const Film f = render_quad(b, dir);
    const double half = 128.0 / 255.0, a2_rough = 1.0, a2_half = std::pow(half, 4.0);
    const double b0[3] = {0.8, 0.4, 0.2};
    for (int band = 0; band < 3; ++band) {
        const double rough_metal = b0[band] / (4.0 * a2_rough);
        const double half_metal = b0[band] / (4.0 * a2_half);
        EXPECT_NEAR(f.pixel(0, 0)[band], rough_metal, 1e-5 * rough_metal) << band;
        EXPECT_NEAR(f.pixel(3, 0)[band], half_metal, 1e-4 * half_metal) << band;
        EXPECT_NEAR(f.pixel(0, 3)[band], b0[band], 1e-5) << band;
        EXPECT_NEAR(f.pixel(3, 3)[band], b0[band], 1e-5) << band;
    }
}

TEST(GltfRender, EmissionIsFactorTimesTextureTimesStrength) {
    // emissive = emissiveFactor × emissiveTexture (sRGB, §3.9.5) × emissiveStrength
    // (KHR_materials_emissive_strength), seen directly: no light, black base colour.
    const fs::path dir = temp_dir("emission");
    const unsigned char texels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    test::GltfBuilder b = diffuse_quad({0, 0, 0, 1.0});
    tinygltf::Material& m = b.model.materials[0];
    m.emissiveFactor = {1.0, 0.5, 0.25};
    m.emissiveTexture.index = add_texture(b, png_2x2(dir / "e.png", texels));
    m.extensions["KHR_materials_emissive_strength"] =
        test::object_value({{"emissiveStrength", test::number_value(8.0)}});
    b.use_extension("KHR_materials_emissive_strength");
    const Film f = render_quad(b, dir);
    test::expect_color(f.pixel(0, 0), 8.0, 0.0, 0.0, 1e-5);
    test::expect_color(f.pixel(3, 0), 0.0, 4.0, 0.0, 1e-5);
    test::expect_color(f.pixel(0, 3), 0.0, 0.0, 2.0, 1e-5);
    test::expect_color(f.pixel(3, 3), 8.0, 4.0, 2.0, 1e-5);
}

TEST(GltfRender, SpotConeFollowsKhrLightsPunctual) {
    const fs::path dir = temp_dir("spot");
    // Spot 2 above a white diffuse quad, aimed down its node's −Z at it; 4π cd (glint I = 4),
    // inner 0.1 rad, outer 0.4 rad. At a point r away, cosθ = 2/r and the pixel is
    // I·t²·cosθ/r² with t = clamp((cosθ − cos 0.4)/(cos 0.1 − cos 0.4), 0, 1) (the extension's
    // README, "Inner and Outer Cone Angles").
    test::GltfBuilder b = diffuse_quad({1, 1, 1, 1}, 2.0f);
    tinygltf::Light spot;
    spot.type = "spot";
    spot.intensity = 4.0 * k_pi;
    spot.color = {1, 1, 1};
    spot.spot.innerConeAngle = 0.1;
    spot.spot.outerConeAngle = 0.4;
    b.model.lights.push_back(spot);
    tinygltf::Node node;
    node.translation = {0, 0, 2};
    node.extensions["KHR_lights_punctual"] = test::object_value({{"light", tinygltf::Value(0)}});
    b.add_node(node);
    b.use_extension("KHR_lights_punctual");
    const std::string file = (dir / "spot.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const Film f = test::render_film(
        std::string("glint: 1\nimage: {resolution: [41, 41]}\n") + k_no_ambient +
        "camera: {type: orthographic, height: 4, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: gltf, file: " +
        file + "}]\n");
    int between = 0;
    for (int x = 0; x < 41; ++x) {
        const double px = (x + 0.5) / 41.0 * 4.0 - 2.0, py = 2.0 - 20.5 / 41.0 * 4.0;
        const double r = std::sqrt(px * px + py * py + 4.0), cos_theta = 2.0 / r;
        const double t =
            std::clamp((cos_theta - std::cos(0.4)) / (std::cos(0.1) - std::cos(0.4)), 0.0, 1.0);
        between += t > 0.0 && t < 1.0;
        const double expected = 4.0 * t * t * cos_theta / (r * r);
        EXPECT_NEAR(f.pixel(x, 20)[0], expected, 1e-5) << "x = " << x;
    }
    EXPECT_GT(between, 6); // the blend region is sampled, not only the two plateaus
}

TEST(GltfRender, AlphaBlendShowsTheBackgroundThrough) {
    // BLEND (§3.9.4) with baseColorFactor alpha 0.25 on a Lambertian quad (specularFactor 0)
    // of colour b lit head-on (I = 1), against background 1: 0.25·b + 0.75·1.
    const fs::path dir = temp_dir("blend");
    test::GltfBuilder b = diffuse_quad({0.8, 0.4, 0.2, 0.25});
    add_light(b, "directional", k_pi, {0, 0, 1});
    b.model.materials[0].alphaMode = "BLEND";
    const std::string file = (dir / "blend.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const Film f = test::render_film(
        std::string("glint: 1\nimage: {resolution: [4, 4]}\nbackground: 1\n") + k_no_ambient +
        "camera: {type: orthographic, height: 1, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "shapes: [{type: gltf, file: " +
        file + "}]\n");
    test::expect_color(f.pixel(1, 2), 0.25 * 0.8 + 0.75, 0.25 * 0.4 + 0.75, 0.25 * 0.2 + 0.75,
                       1e-6);
}

TEST(GltfRender, AlphaMaskCutsOutTheSurfaceAndItsShadow) {
    // MASK with the base colour texture's alpha: the left texel column covered (255), the right
    // one cut (0), cutoff 0.5. The quad (colour b, Lambertian) at z = 1 above a grey floor (0.5)
    // at z = 0, both lit head-on by π lux (I = 1) and seen head-on: the left half shows b, the
    // right half the floor, lit through the cut (its shadow ray passes there): 0.5.
    const fs::path dir = temp_dir("mask");
    test::GltfBuilder b = diffuse_quad({0.8, 0.4, 0.2, 1.0});
    add_light(b, "directional", k_pi, {0, 0, 3});
    tinygltf::Material& m = b.model.materials[0];
    m.alphaMode = "MASK";
    m.alphaCutoff = 0.5;
    const fs::path png = dir / "alpha.png";
    {
        auto out = OIIO::ImageOutput::create(png.string());
        const unsigned char texels[16] = {255, 255, 255, 255, 255, 255, 255, 0,
                                          255, 255, 255, 255, 255, 255, 255, 0};
        out->open(png.string(), OIIO::ImageSpec(2, 2, 4, OIIO::TypeDesc::UINT8));
        out->write_image(OIIO::TypeDesc::UINT8, texels);
        out->close();
    }
    std::ifstream in(png, std::ios::binary);
    m.pbrMetallicRoughness.baseColorTexture.index =
        add_texture(b, {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
    b.model.nodes[0].translation = {0, 0, 1};
    // The floor: a second Lambertian quad of grey 0.5 at z = 0.
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx, 1.0f);
    const int floor = b.add_material("Floor", {0.5, 0.5, 0.5, 1.0}, 0.0, 1.0);
    b.model.materials[floor].extensions["KHR_materials_specular"] =
        test::object_value({{"specularFactor", test::number_value(0.0)}});
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, uv, idx, floor);
    b.add_node(node);
    const Film f = render_quad(b, dir);
    for (int y = 0; y < 4; ++y) {
        test::expect_color(f.pixel(0, y), 0.8, 0.4, 0.2, 1e-5);
        test::expect_color(f.pixel(1, y), 0.8, 0.4, 0.2, 1e-5);
        test::expect_color(f.pixel(2, y), 0.5, 0.5, 0.5, 1e-5);
        test::expect_color(f.pixel(3, y), 0.5, 0.5, 0.5, 1e-5);
    }
}

TEST(GltfRender, VertexColoursMultiplyTheBaseColour) {
    // COLOR_0 (§3.7.2.1) multiplies the base colour. Per-vertex colours linear in position,
    // (r, g, b) = ((x + 1)/2, 1, (y + 1)/2) on the quad [−1, 1]², which barycentric interpolation
    // reproduces exactly on any triangulation; a Lambertian quad (specularFactor 0) of base
    // colour b lit and seen head-on (I = 1): pixel = b·c(x, y) at the pixel centres
    // x, y = ±0.25, ±0.75. As normalized UNSIGNED_BYTE VEC4 (alpha unused) the same colours
    // are c = k/255.
    const fs::path dir = temp_dir("vertex_colours");
    test::GltfBuilder b = diffuse_quad({0.8, 0.4, 0.2, 1.0});
    add_light(b, "directional", k_pi, {0, 0, 1});
    const std::vector<float> colours = {0, 1, 0, 1, 1, 0, 1, 1, 1, 0, 1, 1};
    b.model.meshes[0].primitives[0].attributes["COLOR_0"] =
        b.add_floats(colours, TINYGLTF_TYPE_VEC3, 3);
    const Film f = render_quad(b, dir);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const double px = -0.75 + 0.5 * x, py = 0.75 - 0.5 * y;
            test::expect_color(f.pixel(x, y), 0.8 * (px + 1) / 2, 0.4, 0.2 * (py + 1) / 2, 1e-5);
        }

    test::GltfBuilder q = diffuse_quad({1, 1, 1, 1.0});
    add_light(q, "directional", k_pi, {0, 0, 1});
    const unsigned char bytes[16] = {51, 255, 0, 7, 102, 255, 0, 7, 153, 255, 0, 7, 204, 255, 0, 7};
    const int view = q.add_view(bytes, sizeof bytes);
    const int acc =
        q.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 4);
    q.model.accessors[acc].normalized = true;
    q.model.meshes[0].primitives[0].attributes["COLOR_0"] = acc;
    const Film g = render_quad(q, temp_dir("vertex_colours_u8"));
    // Red 51/255 = 0.2, 0.4, 0.6, 0.8 at vertices 0 (−1, −1), 1 (1, −1), 2 (1, 1), 3 (−1, 1):
    // linear on each triangle, 0.4 + 0.1x + 0.1y on (0, 1, 2) (y ≤ x) and 0.4 − 0.1x + 0.3y on
    // (0, 2, 3); green 255/255 = 1, blue 0.
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const double px = -0.75 + 0.5 * x, py = 0.75 - 0.5 * y;
            const double red = py <= px ? 0.4 + 0.1 * px + 0.1 * py : 0.4 - 0.1 * px + 0.3 * py;
            test::expect_color(g.pixel(x, y), red, 1.0, 0.0, 1e-5);
        }
}
