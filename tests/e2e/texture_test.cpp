// Texture plugins through a material's colour parameter, against the closed-form pattern.
#include "../unit/test_scene.h"
#include "glint/geometry/transform.h"

#include <gtest/gtest.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace OCIO = OCIO_NAMESPACE;
namespace OIIO = OIIO_NAMESPACE;

using namespace glint;

namespace {

std::string plane_with(const std::string& color) {
    return "glint: 1\nimage: {resolution: [33, 33]}\n"
           "camera: {type: orthographic, height: 2, position: [0.3, 0.2, 5], look_at: [0.3, 0.2, "
           "0]}\n"
           "materials: {m: {type: hall, diffuse: 0.5, color: " +
           color +
           "}}\n"
           "shapes: [{type: plane, normal: [0, 0, 1], material: m}]\n"
           "lights: [{type: directional, direction: [0, 0, -1], intensity: 2}]\n";
}

} // namespace

TEST(Textures, SolidCheckerOnAPlane) {
    const Film f = test::render_film(
        plane_with("{type: checker, color1: [1, 0.5, 0.25], color2: [0, 0.1, 0.2], size: 0.5, "
                   "filter: point}"));
    for (int r = 0; r < 33; ++r)
        for (int c = 0; c < 33; ++c) {
            const double x = 0.3 + (c + 0.5) / 16.5 - 1.0, y = 0.2 + 1.0 - (r + 0.5) / 16.5;
            const long long cell = static_cast<long long>(
                std::floor(x / 0.5 + 1e-4) + std::floor(y / 0.5 + 1e-4) + std::floor(0.0 + 1e-4));
            const Color expected = (cell & 1) ? Color(0, 0.1f, 0.2f) : Color(1, 0.5f, 0.25f);
            // pixel = k_dr · texture · I · (N·L) = 0.5 · texture · 2
            for (int b = 0; b < 3; ++b) EXPECT_NEAR(f.pixel(c, r)[b], expected[b], 1e-6f);
        }
}

TEST(Textures, TexturesNestAndConstantIsNeutral) {
    // A checker whose first colour is itself a checker; with identical constant colours the
    // pattern disappears.
    const Film nested = test::render_film(plane_with(
        "{type: checker, size: 1, color2: 0, color1: {type: checker, size: 0.25, color1: 1, "
        "color2: 0.5}}"));
    // (0.3, 0.2): outer cell 0 (even) -> inner checker, whose cell ⌊1.2⌋ + ⌊0.8⌋ = 1 is odd -> 0.5;
    // pixel = k_dr · 0.5 · I = 0.5.
    EXPECT_NEAR(nested.pixel(16, 16)[0], 0.5f, 1e-6f);
    const Film flat = test::render_film(
        plane_with("{type: checker, color1: {type: constant, color: 0.7}, color2: 0.7}"));
    for (int c = 0; c < 33; c += 4) EXPECT_NEAR(flat.pixel(c, c)[0], 0.7f, 1e-6f);
}

TEST(Textures, OnlyTexturableParametersTakeTextures) {
    try {
        test::scene_desc("glint: 1\nlights: [{type: point, intensity: {type: checker}}]\n");
        FAIL() << "a texture on a light intensity must be rejected";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_EQ(e.diagnostics()[0].format(),
                  "test.yaml:2:35: error: lights[0] key \"intensity\": not a color (expected a "
                  "number or [r, g, b]; this parameter takes no texture)");
    }
    try {
        test::scene_desc(
            "glint: 1\nmaterials: {m: {type: hall, color: {type: checker, sise: 2}}}\n");
        FAIL() << "a misspelt texture parameter must be rejected";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_EQ(
            e.diagnostics()[0].format(),
            "test.yaml:2:52: error: material \"m\" key \"color\" key \"sise\": unknown "
            "(expected one of: color1, color2, filter, mapping, size, transform, type, warps)");
    }
}

TEST(Textures, ImageTextureIsConvertedToSceneLinearByOcio) {
    // A 2×2 sRGB PNG on the unit square of a plane: with the closest filter every pixel shows
    // its texel, decoded by the shipped OCIO config's srgb_texture -> scene_linear.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("glint_tex_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const unsigned char texels[2][2][3] = {{{255, 0, 0}, {0, 255, 0}},
                                           {{0, 0, 255}, {128, 64, 32}}};
    {
        auto out = OIIO::ImageOutput::create((dir / "t.png").string());
        ASSERT_TRUE(out);
        ASSERT_TRUE(
            out->open((dir / "t.png").string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, texels));
        out->close();
    }
    const std::string yaml =
        "glint: 1\nimage: {resolution: [32, 32]}\n"
        "camera: {type: orthographic, height: 1, position: [0.5, 0.5, 5], look_at: [0.5, 0.5, 0]}\n"
        "materials: {m: {type: hall, color: {type: image, file: " +
        (dir / "t.png").string() +
        ", filter: closest, wrap: clamp}}}\n"
        "shapes: [{type: plane, normal: [0, 0, 1], material: m}]\n"
        "lights: [{type: directional, direction: [0, 0, -1]}]\n";
    auto scene = build_render_scene(test::scene_desc(yaml), test::builtin_registry(),
                                    AccelOptions{}, GLINT_OCIO_CONFIG);
    const Film f = render(*scene, RenderOptions{}).film;
    auto config = OCIO::Config::CreateFromFile(GLINT_OCIO_CONFIG);
    auto to_linear = config->getProcessor("srgb_texture", "scene_linear")->getDefaultCPUProcessor();
    for (int r = 0; r < 32; r += 5)
        for (int c = 0; c < 32; c += 5) {
            // Plane uv = (x, y); OpenImageIO's t runs down the image.
            const double u = (c + 0.5) / 32.0, v = 1.0 - (r + 0.5) / 32.0;
            const int col = std::min(1, int(u * 2)), row = std::min(1, int(v * 2));
            float rgb[3] = {texels[row][col][0] / 255.0f, texels[row][col][1] / 255.0f,
                            texels[row][col][2] / 255.0f};
            to_linear->applyRGB(rgb);
            for (int b = 0; b < 3; ++b)
                EXPECT_NEAR(f.pixel(c, r)[b], rgb[b], 1e-5f) << c << "," << r;
        }
    // A second scene reuses the cached linear texture.
    int cached = 0;
    for (const auto& e : fs::directory_iterator(dir / "cache" / "glint" / "textures"))
        cached += e.path().extension() == ".exr" ? 1 : 0;
    EXPECT_EQ(cached, 1);
    fs::remove_all(dir);
}

TEST(Textures, MissingImageIsAMissingInputWithItsLocation) {
    try {
        auto s = test::render_scene("glint: 1\nmaterials:\n  m: {type: hall, color: {type: image, "
                                    "file: /nonexistent/t.png}}\n");
        FAIL() << "a missing image must be an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::missing_file);
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "test.yaml:3:26: error: image texture \"/nonexistent/t.png\": does not exist");
    }
}

// The sky (POV-Ray's sky_sphere): rays that hit nothing see the texture at their unit
// direction. A 90° camera at the origin looking down −z: the pixel (c, r) looks along
// normalize(2(c + ½)/33 − 1, 1 − 2(r + ½)/33, −1); a solid checker of size ½ on that point.
TEST(Textures, SkyIsTheTextureAtTheRayDirection) {
    const Film f = test::render_film(
        "glint: 1\nimage: {resolution: [33, 33]}\n"
        "camera: {position: [0, 0, 0], look_at: [0, 0, -1], fov: 90}\n"
        "background: [1, 0, 0]\n"
        "sky: {type: checker, size: 0.5, color1: [0.1, 0.2, 0.3], color2: [0.9, 0.8, 0.7]}\n");
    int checked = 0;
    for (int r = 0; r < 33; ++r)
        for (int c = 0; c < 33; ++c) {
            const Vec3d d = Vec3d(2.0 * (c + 0.5) / 33.0 - 1.0, 1.0 - 2.0 * (r + 0.5) / 33.0, -1.0)
                                .normalized();
            const Vec3d cell_point = d / 0.5;
            bool near_edge = false;
            for (int i = 0; i < 3; ++i)
                near_edge =
                    near_edge || std::fabs(cell_point[i] - std::round(cell_point[i])) < 1e-3;
            if (near_edge) continue;
            const long long cell = static_cast<long long>(
                std::floor(cell_point.x) + std::floor(cell_point.y) + std::floor(cell_point.z));
            const float expected = (cell & 1) ? 0.9f : 0.1f;
            ASSERT_NEAR(f.pixel(c, r)[0], expected, 1e-6f) << c << "," << r;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
    // Without a sky, the background colour.
    const Film plain = test::render_film("glint: 1\nimage: {resolution: [4, 4]}\n"
                                         "background: [0.25, 0.5, 0.75]\n");
    EXPECT_EQ(plain.pixel(1, 1)[2], 0.75f);
}

namespace {

// Pixel (c, r) of plane_with()'s 33×33 view: the point of the plane z = 0 it sees.
Vec3d plane_point(int c, int r) {
    return Vec3d(0.3 + (c + 0.5) / 16.5 - 1.0, 0.2 + 1.0 - (r + 0.5) / 16.5, 0.0);
}

} // namespace

// Every pixel of a 33x33 render of plane_with() a checker of 1 and 0.25 is the colour of the
// unit cell `pattern(c, r)` lies in; pixels within 1e-4 of a cell edge are left out (rounding of
// the hit point), and over 1000 must be checked.
template <class PatternPoint> void expect_checker_cells(const Film& f, PatternPoint pattern) {
    int checked = 0;
    for (int r = 0; r < 33; ++r)
        for (int c = 0; c < 33; ++c) {
            const Vec3d q = pattern(c, r);
            const double fx = q.x - std::floor(q.x), fy = q.y - std::floor(q.y);
            if (std::min({fx, 1 - fx, fy, 1 - fy}) < 1e-4) continue;
            const long long cell = static_cast<long long>(std::floor(q.x) + std::floor(q.y));
            EXPECT_NEAR(f.pixel(c, r)[0], (cell & 1) ? 0.25f : 1.0f, 1e-6f) << c << "," << r;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
}

TEST(Textures, ACheckerIsEvaluatedAtTheInverseOfItsTransform) {
    // Turned 30° about z and stretched along x: cell of inverse(T)·p, T = scale then rotate.
    const Film f =
        test::render_film(plane_with("{type: checker, color1: 1, color2: 0.25, size: 0.5, filter: "
                                     "point, transform: [{scale: [2, 1, 1]}, "
                                     "{rotate: [0, 0, 30]}]}"));
    const Mat4d t = scaling(Vec3d(2, 1, 1)) * rotation(Vec3d(0, 0, 1), 30.0);
    const Mat4d inv = t.inverse();
    expect_checker_cells(
        f, [&](int c, int r) { return transform_point(inv, plane_point(c, r)) / 0.5; });
}

TEST(Textures, ACheckerThroughARepeatWarpAndATransform) {
    // warps: [scale 0.25, repeat 0.7 along x with offset (0, 0.1, 0) and y mirrored in odd
    // copies], then transform: rotate 20° about z. The point goes through the inverse rotation,
    // then the repeat (the manual's rule, §3.4.7.5.5.2, computed here on its own), then the
    // inverse scale; the cell is that of the solid checker of size 1.
    const Film f = test::render_film(
        plane_with("{type: checker, color1: 1, color2: 0.25, filter: point, "
                   "warps: [{type: transform, transform: [{scale: 0.25}]}, {type: repeat, "
                   "direction: [0.7, 0, 0], offset: [0, 0.1, 0], flip: [0, 1, 0]}], "
                   "transform: [{rotate: [0, 0, 20]}]}"));
    const Mat4d unrotate = rotation(Vec3d(0, 0, 1), 20.0).inverse();
    expect_checker_cells(f, [&](int c, int r) {
        Vec3d q = transform_point(unrotate, plane_point(c, r));
        const double n = std::floor(q.x / 0.7);
        q.x -= n * 0.7;
        if (static_cast<long long>(n) % 2 != 0) q.y = -q.y;
        q.y += 0.1 * n;
        return q / 0.25;
    });
}

TEST(Textures, WarpsOnAUvCheckerAreAnErrorAtTheTexture) {
    try {
        auto s = test::render_scene("glint: 1\nmaterials:\n  m: {type: hall, color: {type: "
                                    "checker, mapping: uv, warps: [{type: cubic}]}}\n");
        FAIL() << "warps on a uv checker must be an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "test.yaml:3:26: error: checker texture: warps move the point of the solid "
                  "checker (mapping solid), not uv");
    }
}

TEST(Textures, GradientThroughAColorMapWithWaveFrequencyAndTransform) {
    // gradient along (1, 1, 0) (normalised), scaled by 2: v = frac((x + y)/√2 / 2), then
    // frequency 3 and the triangle wave, then [0.25 → 0.2] … [0.75 → 1] clamped outside.
    const Film f = test::render_film(plane_with(
        "{type: gradient, direction: [1, 1, 0], transform: [{scale: 2}], frequency: 3, wave: "
        "triangle, color_map: [[0.25, 0.2], [0.75, 1]]}"));
    for (int r = 0; r < 33; r += 2)
        for (int c = 0; c < 33; c += 2) {
            const Vec3d p = plane_point(c, r) / 2.0;
            double v = (p.x + p.y) / std::sqrt(2.0);
            v -= std::floor(v);
            v = std::fmod(v * 3.0, 1.0);
            v = v < 0.5 ? 2 * v : 2 - 2 * v;
            const double expected = v < 0.25 ? 0.2 : v > 0.75 ? 1.0 : 0.2 + (v - 0.25) / 0.5 * 0.8;
            EXPECT_NEAR(f.pixel(c, r)[0], expected, 2e-5) << c << "," << r;
        }
}

TEST(Textures, HexagonAndBrickCellsAreTheMeasuredOnes) {
    // hexagon on the x-z plane seen from above: centres (1.5 i, √3 (j + i/2)), colour (j − i)
    // mod 3.
    const std::string hex =
        "glint: 1\nimage: {resolution: [48, 48]}\n"
        "camera: {type: orthographic, height: 6, position: [0, 5, 0], look_at: [0, 0, 0], up: [0, "
        "0, -1]}\nmaterials: {m: {type: hall, diffuse: 1, color: {type: hexagon, color1: 0.1, "
        "color2: 0.5, color3: 0.9}}}\nshapes: [{type: plane, material: m}]\n"
        "lights: [{type: directional, direction: [0, -1, 0]}]\n";
    const Film f = test::render_film(hex);
    // Centres: (0, 0) colour 1; (0, √3) colour 2; (1.5, √3/2) colour 3; (1.5, −√3/2) → (i, j) =
    // (1, −1): (−2) mod 3 = 1 → colour 2. Pixel of (x, z): c = (x + 3)·8, r = (z + 3)·8.
    auto at = [&](double x, double z) {
        return f.pixel(static_cast<int>((x + 3) * 8), static_cast<int>((z + 3) * 8))[0];
    };
    EXPECT_NEAR(at(0.05, 0.05), 0.1f, 1e-6f);
    EXPECT_NEAR(at(0.05, 1.75), 0.5f, 1e-6f);
    EXPECT_NEAR(at(1.55, 0.9), 0.9f, 1e-6f);
    EXPECT_NEAR(at(1.55, -0.85), 0.5f, 1e-6f);
    // brick, default sizes <8, 3, 4.5> and mortar 0.5, on the plane z = 0 (plane_with's view,
    // scaled by 1/8 through the texture's transform): mortar where a coordinate's offset in its
    // cell is in [size − mortar, size), odd courses shifted by half a brick along x.
    const Film b = test::render_film(
        plane_with("{type: brick, color1: 1, color2: 0.3, transform: [{scale: 0.125}]}"));
    for (int r = 0; r < 33; ++r)
        for (int c = 0; c < 33; ++c) {
            const Vec3d q = plane_point(c, r) * 8.0;
            const bool odd = static_cast<long long>(std::floor(q.y / 3)) & 1;
            auto in = [](double t, double size, double shift) {
                const double u = t / size + shift;
                return (u - std::floor(u)) * size >= size - 0.5;
            };
            const bool mortar =
                in(q.y, 3, 0) || in(q.x, 8, odd ? 0.5 : 0) || in(0.0, 4.5, odd ? 0 : 0.5);
            EXPECT_NEAR(b.pixel(c, r)[0], mortar ? 1.0f : 0.3f, 1e-6f) << c << "," << r;
        }
}

TEST(Textures, ColorMapsAndTransformsAreValidatedWithPositions) {
    try {
        test::scene_desc("glint: 1\nmaterials: {m: {type: hall, color: {type: gradient, "
                         "color_map: [[0.5, 1], [0.2, 0]], transform: [{scale: 0}]}}}\n");
        FAIL() << "an out-of-order colour map and a zero scale must be rejected";
    } catch (const Error& e) {
        std::vector<std::string> got;
        for (const auto& d : e.diagnostics()) got.push_back(d.format());
        EXPECT_EQ(got, (std::vector<std::string>{
                           "test.yaml:2:106: error: material \"m\" key \"color\" key "
                           "\"transform\"[0] scale: zero scale (expected non-zero factors; the "
                           "shape would vanish)",
                           "test.yaml:2:76: error: material \"m\" key \"color\" key "
                           "\"color_map\"[1] value: smaller than the entry before it (expected "
                           "values in non-decreasing order, got 0.2 after 0.5)"}));
    }
}
