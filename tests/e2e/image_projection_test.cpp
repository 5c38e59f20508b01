// The image texture's POV-Ray projections (POV-Ray's image_map, reference manual §3.4.7.6–7): the
// colour at chosen points against the values POV-Ray 3.7 itself printed for the same image and
// points (`#debug` of a pigment function `function { pigment { image_map { png "grid.png"
// gamma 1.0 … } } }`, 8-bit values ×255 as printed; docs/povray-compat.md "Image maps"), so
// the expectations come from POV-Ray, not from glint's formulas.
#include "../unit/test_scene.h"
#include "glint/core/error.h"
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>

namespace OIIO = OIIO_NAMESPACE;

using namespace glint;

namespace {

namespace fs = std::filesystem;

constexpr double k_deg = 3.14159265358979323846 / 180.0;

void write_png(const fs::path& file, int width, int height, int channels,
               const std::vector<unsigned char>& bytes) {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(
        out->open(file.string(), OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
    out->close();
}

class ImageProjection : public ::testing::Test {
  protected:
    void SetUp() override {
        m_dir = test::scratch_dir("glint_image_projection_", "");
        // 8 x 4: pixel (column i, row j from the top) is (32 i + 16, 64 j + 32, 0).
        std::vector<unsigned char> grid;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 8; ++i)
                for (int v : {32 * i + 16, 64 * j + 32, 0})
                    grid.push_back(static_cast<unsigned char>(v));
        write_png(m_dir / "grid.png", 8, 4, 3, grid);
        // 2 x 2 RGBA, one colour, alpha 255, 128 (top row), 0, 64 (bottom row).
        std::vector<unsigned char> alpha;
        for (int a : {255, 128, 0, 64})
            for (int v : {200, 100, 50, a}) alpha.push_back(static_cast<unsigned char>(v));
        write_png(m_dir / "alpha.png", 2, 2, 4, alpha);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    // The image texture of the YAML flow map `params` (its file relative to the scratch folder).
    TexturePtr texture(const std::string& params) {
        const SceneDesc s = validate_scene(
            *parse_yaml_text("glint: 1\nmaterials: {m: {type: povray, pigment: {type: image, " +
                                 params + "}}}\n",
                             (m_dir / "t.yaml").string()),
            test::builtin_registry());
        const auto& desc = std::get<TextureDescPtr>(s.materials.at(1).params.value("pigment"));
        CreateContext ctx;
        ctx.scene_directory = m_dir.string();
        ctx.ocio_config = GLINT_OCIO_CONFIG;
        ctx.texture_cache_bytes = 0; // converted for this test only
        return TexturePtr(test::builtin_registry()
                              .find(PluginKind::texture, desc->type)
                              ->make_texture(desc->params, ctx));
    }

    fs::path m_dir;
};

Color at(const Texture& t, double x, double y, double z) {
    TextureContext c;
    c.position = Vec3d(x, y, z);
    return t.eval(c);
}

// POV-Ray's printed red and green (0–255) at a point.
void expect_rg(const Texture& t, double x, double y, double z, double red, double green) {
    const Color c = at(t, x, y, z);
    EXPECT_NEAR(c[0] * 255.0, red, 2e-3) << x << ", " << y << ", " << z;
    EXPECT_NEAR(c[1] * 255.0, green, 2e-3) << x << ", " << y << ", " << z;
}

} // namespace

TEST_F(ImageProjection, PlanarNearestAndBilinearAreTheMeasuredPixels) {
    const TexturePtr nearest =
        texture("file: grid.png, colorspace: data, projection: planar, filter: closest, "
                "mipmap: none");
    EXPECT_FALSE(nearest->uses_uv());
    expect_rg(*nearest, 0.0125, 0.3, 0, 16, 160);
    expect_rg(*nearest, -0.05, 0.3, 0, 240, 160); // repeats
    expect_rg(*nearest, 0.3, -0.05, 0, 80, 32);
    expect_rg(*nearest, 0.3, 1.075, 0, 80, 224);
    expect_rg(*nearest, 0.3, 0.3, 7, 80, 160); // rods along z
    const TexturePtr bilinear =
        texture("file: grid.png, colorspace: data, projection: planar, filter: bilinear, "
                "mipmap: none");
    expect_rg(*bilinear, 0, 0.3, 0, 128, 179.2); // blends across the repeat
    expect_rg(*bilinear, 0.09375, 0.3, 0, 24, 179.2);
    expect_rg(*bilinear, 0.03, 0, 0, 74.24, 128);
}

TEST_F(ImageProjection, CubicAndNormalizedDistanceAreTheMeasuredKernels) {
    // POV-Ray's interpolate 3 is Keys' cubic convolution (a = -1/2), its interpolate 4 the 2 x 2
    // pixels around the point weighted by 1/d² (values printed by POV-Ray 3.7).
    const std::string common = "file: grid.png, colorspace: data, projection: planar, mipmap: none";
    const TexturePtr cubic = texture(common + ", filter: catmull_rom");
    expect_rg(*cubic, 0.078125, 0.375, 0, 7.75, 160); // the wrapped last column pulls it down
    expect_rg(*cubic, 0.09375, 0.375, 0, 6, 160);
    expect_rg(*cubic, 0.1, 0.3, 0, 6.784, 187.264);
    expect_rg(*cubic, 0.15, 0.2, 0, 30.336, 223.61601);
    expect_rg(*cubic, 0.17, 0.45, 0, 41.36243, 140.8);
    const TexturePtr distance = texture(common + ", filter: inverse_distance");
    expect_rg(*distance, 0.0625, 0.375, 0, 16, 160); // on a pixel centre: that pixel
    expect_rg(*distance, 0.078125, 0.375, 0, 16.89624, 158.5153);
    expect_rg(*distance, 0.125, 0.375, 0, 32, 149.33334); // the row above is the second row
    expect_rg(*distance, 0.1, 0.3, 0, 24.76131, 177.52263);
    expect_rg(*distance, 0.15, 0.2, 0, 39.23869, 206.47738);
    expect_rg(*distance, 0.17, 0.45, 0, 43.0708, 146.4451);
}

TEST_F(ImageProjection, SphericalCylindricalAndTorusAreTheMeasuredOnes) {
    const std::string common = "file: grid.png, colorspace: data, filter: bilinear, mipmap: none, ";
    const TexturePtr sphere = texture(common + "projection: spherical");
    // Latitude 10° (v linear in the angle), on +x: the seam, blending the first and last columns.
    expect_rg(*sphere, 2 * std::cos(10 * k_deg), 2 * std::sin(10 * k_deg), 0, 128, 113.7778);
    expect_rg(*sphere, 2.988584, 0.5, 0.261467, 103.1111, 114.5425); // 5° from +x towards +z
    expect_rg(*sphere, 1.5, 0.5, 2.598076, 42.6667, 114.5425);       // 60°, the same latitude
    const TexturePtr cylinder = texture(common + "projection: cylindrical");
    expect_rg(*cylinder, 2.988584, 0.5, 0.261467, 103.1111, 128);
    expect_rg(*cylinder, 2.364032, 0.5, 1.846984, 27.0222, 128);
    const TexturePtr torus = texture(common + "projection: torus");
    expect_rg(*torus, 2, 0.5, 0, 128, 109.1093);
    expect_rg(*torus, 1.133975, 0.25, 0, 128, 84.0439);
    expect_rg(*torus, 1.5, -0.433013, 0, 128, 157.0798);
}

TEST_F(ImageProjection, OnceIsTransparentWhiteOutsideAndClampsAtEveryEdge) {
    const TexturePtr planar = texture(
        "file: grid.png, colorspace: data, projection: planar, once: true, filter: closest, "
        "mipmap: none");
    expect_rg(*planar, 0.52, 0.52, 0, 144, 96);
    for (const Vec3d& p : {Vec3d(1.5, 0.5, 0), Vec3d(-0.5, 0.5, 0), Vec3d(0.5, 1.2, 0)})
        test::expect_color(at(*planar, p.x, p.y, p.z), 1, 1, 1, 0);
    const TexturePtr ft = texture(
        "file: grid.png, colorspace: data, projection: planar, once: true, filter: closest, "
        "mipmap: none, channels: filter_transmit, filter_all: 0.3, transmit_all: 0.2");
    test::expect_color(at(*ft, 0.5, 0.5, 0), 0.3, 0.2, 0, 1e-7);
    test::expect_color(at(*ft, 1.5, 0.5, 0), 0, 1, 0, 0);
    const TexturePtr cylinder =
        texture("file: grid.png, colorspace: data, projection: cylindrical, once: true, filter: "
                "bilinear, mipmap: none");
    expect_rg(*cylinder, 1, 0.99, 0, 16, 32); // the top row, not blended with the bottom one
    expect_rg(*cylinder, 0.999048, 0.5, -0.043619, 240, 128); // the seam clamps too
    test::expect_color(at(*cylinder, 1, 1.5, 0), 1, 1, 1, 0);
    test::expect_color(at(*cylinder, 1, -0.2, 0), 1, 1, 1, 0);
}

TEST_F(ImageProjection, FilterAndTransmitAddTheAlphaChannel) {
    // POV-Ray 3.7: transmit = transmit all + 1 - alpha (over 1 where both are given), filter =
    // filter all.
    const TexturePtr ft =
        texture("file: alpha.png, projection: planar, filter: closest, mipmap: none, channels: "
                "filter_transmit, transmit_all: 0.3, filter_all: 0.1");
    const struct {
        double x, y, transmit;
    } cases[] = {{0.25, 0.75, 0.3},
                 {0.75, 0.75, 0.3 + 127.0 / 255.0},
                 {0.25, 0.25, 1.3},
                 {0.75, 0.25, 0.3 + 191.0 / 255.0}};
    for (const auto& c : cases) test::expect_color(at(*ft, c.x, c.y, 0), 0.1, c.transmit, 0, 1e-6);
    const TexturePtr colour =
        texture("file: alpha.png, colorspace: data, projection: planar, filter: closest, mipmap: "
                "none");
    test::expect_color(at(*colour, 0.25, 0.25, 0), 200.0 / 255, 100.0 / 255, 50.0 / 255, 1e-6);
}

TEST_F(ImageProjection, GammaIsAPowerLawAndTheDefaultIsSrgb) {
    const std::string common = "file: grid.png, projection: planar, filter: closest, mipmap: none";
    expect_rg(*texture(common + ", colorspace: data, gamma: 2.2"), 0.01, 0.01, 0, 0.002263 * 255,
              0.751895 * 255);
    expect_rg(*texture(common + ", colorspace: srgb_encoded"), 0.01, 0.01, 0, 0.005182 * 255,
              0.745404 * 255);
    try {
        texture(common + ", gamma: 2.2");
        FAIL() << "gamma without colorspace data was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostics().front().message,
                  "image texture \"" + (m_dir / "grid.png").string() +
                      "\": gamma 2.2 needs colorspace data (the power law replaces the "
                      "colour-space conversion)");
    }
}
