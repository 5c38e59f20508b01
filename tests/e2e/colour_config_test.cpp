// Colour management by OCIO (docs/colour.md): one scene under the shipped config (rendering space
// linear Rec.709) and under tests/data/ocio/acescg.ocio (rendering space ACEScg) gives the same
// display output; EXR chromaticities and oiio:ColorSpace come from the config; a config without
// an sRGB texture role gives its error; --exposure and --look against closed forms.
#include "../unit/gltf_builder.h"
#include "../unit/test_scene.h"
#include "glint/image/colour_config.h"
#include "glint/image/output.h"
#include "run_glint.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace glint;
namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {

const std::string k_shipped = GLINT_OCIO_CONFIG;
const std::string k_acescg = std::string(GLINT_SOURCE_DIR) + "/tests/data/ocio/acescg.ocio";

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The ACEScg test config without the lines that contain any of `drop` (roles it then lacks).
std::string config_without(const fs::path& dir, const std::vector<std::string>& drop,
                           const std::string& name) {
    std::istringstream in(read_text(k_acescg));
    std::string text, line;
    while (std::getline(in, line))
        if (std::none_of(drop.begin(), drop.end(),
                         [&](const std::string& d) { return line.find(d) != std::string::npos; }))
            text += line + "\n";
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
}

// Scene: a red hall sphere (YAML colour), a sphere with an sRGB PNG texture (tint 0.8), a glTF
// quad with a coloured baseColorFactor, a background colour and a grey ambient, lit by a white
// directional light; 32×24. Each product of colours has at most one non-grey factor, so the
// result does not depend on the primaries it is computed in (a white light is white in both).
std::string two_config_scene(const fs::path& dir) {
    const unsigned char texels[2][2][3] = {{{200, 30, 10}, {20, 180, 40}},
                                           {{10, 40, 220}, {128, 64, 32}}};
    auto out = OIIO::ImageOutput::create((dir / "tex.png").string());
    EXPECT_TRUE(out);
    out->open((dir / "tex.png").string(), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8));
    out->write_image(OIIO::TypeDesc::UINT8, texels);
    out->close();

    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx, 0.3f);
    const int m = b.add_material("Green", {0.2, 0.6, 0.3, 1.0}, 0.0, 1.0);
    b.model.materials[m].extensions["KHR_materials_specular"] =
        test::object_value({{"specularFactor", test::number_value(0.0)}});
    b.use_extension("KHR_materials_specular");
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, uv, idx, m);
    node.translation = {0.0, -0.5, 0.0};
    b.add_node(node);
    EXPECT_TRUE(b.write((dir / "quad.glb").string(), false, true));

    return "glint: 1\nimage: {resolution: [32, 24]}\n"
           "colors: {colorspace: lin_rec709}\n"
           "integrator: {ambient: 0.1}\n"
           "camera: {type: orthographic, height: 2, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
           "background: [0.05, 0.1, 0.2]\n"
           "materials:\n"
           "  red: {type: hall, color: [0.9, 0.3, 0.1]}\n"
           "  tex: {type: hall, color: {type: image, file: " +
           (dir / "tex.png").string() +
           ", filter: closest, tint: 0.8}}\n"
           "shapes:\n"
           "  - {type: sphere, center: [-0.8, 0.4, 0], radius: 0.35, material: red}\n"
           "  - {type: sphere, center: [0.8, 0.4, 0], radius: 0.35, material: tex}\n"
           "  - {type: gltf, file: " +
           (dir / "quad.glb").string() +
           "}\n"
           "lights: [{type: directional, direction: [0, 0, -1], intensity: 1}]\n";
}

Film render_with(const std::string& yaml, const std::string& config) {
    const SceneDesc desc = test::scene_desc(yaml);
    auto scene = build_render_scene(desc, test::builtin_registry(), AccelOptions{}, config);
    return render(*scene, RenderOptions{}).film;
}

using CliRun = glint::test::CliOutput;

// `glint ARGS`: its stdout and stderr together, and the exit code.
CliRun run_glint(const std::string& args) {
    return glint::test::run_capturing_stdout(glint::test::glint_command() + args + " 2>&1");
}

// IEC 61966-2-1 §5.2 sRGB encoding of a linear value (clipped to [0, 1]).
double srgb_encode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

Film one_pixel(float r, float g, float b) {
    Film f(1, 1);
    f.set_pixel(0, 0, Color(r, g, b));
    return f;
}

} // namespace

TEST(ColourConfig, TwoRenderingSpacesGiveTheSameDisplayOutput) {
    const fs::path dir = test::scratch_dir("glint_colour_", "two_configs");
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const std::string yaml = two_config_scene(dir);
    const Film rec709 = render_with(yaml, k_shipped);
    const Film acescg = render_with(yaml, k_acescg);
    // The films really are in different spaces: the red sphere's centre differs by far more than
    // the tolerance below.
    const int red_x = 16 - 6, red_y = 12 - 5; // (-0.8, 0.4) at 12 pixels per unit
    double film_difference = 0.0;
    for (int c = 0; c < 3; ++c)
        film_difference = std::max(
            film_difference,
            double(std::abs(rec709.pixel(red_x, red_y)[c] - acescg.pixel(red_x, red_y)[c])));
    EXPECT_GT(film_difference, 0.05);

    ColorSettings shipped{k_shipped, "sRGB", "Standard"}, aces{k_acescg, "sRGB", "Standard"};
    const std::vector<float> a = display_transform(rec709, shipped);
    const std::vector<float> b = display_transform(acescg, aces);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, double(std::abs(a[i] - b[i])));
    EXPECT_LE(worst, 1e-3) << "largest display difference";
    std::printf("largest display difference between the two configs: %.3g\n", worst);
    // Every element of the scene is in view (display values of its four parts).
    const auto near = [&](int x, int y, double r, double g, double bl) {
        const std::size_t i = (static_cast<std::size_t>(y) * 32 + x) * 3;
        return std::abs(a[i] - r) < 1e-3 && std::abs(a[i + 1] - g) < 1e-3 &&
               std::abs(a[i + 2] - bl) < 1e-3;
    };
    EXPECT_TRUE(near(0, 0, srgb_encode(0.05), srgb_encode(0.1), srgb_encode(0.2)));
    // The glTF quad's centre (0, -0.5) is green-dominated (factor 0.2, 0.6, 0.3), the textured
    // sphere's (0.8, 0.4) is not the background.
    const auto at = [&](int x, int y, int c) {
        return a[(static_cast<std::size_t>(y) * 32 + x) * 3 + c];
    };
    EXPECT_GT(at(16, 18, 1), at(16, 18, 0) + 0.1f);
    EXPECT_GT(at(16, 18, 1), at(16, 18, 2) + 0.1f);
    EXPECT_FALSE(near(25, 7, srgb_encode(0.05), srgb_encode(0.1), srgb_encode(0.2)));

    // The PNG files agree to the 8-bit code value.
    OutputSettings s709, sap1;
    s709.color = shipped;
    sap1.color = aces;
    write_image(rec709, (dir / "rec709.png").string(), s709);
    write_image(acescg, (dir / "acescg.png").string(), sap1);
    std::vector<unsigned char> pa(32 * 24 * 3), pb(32 * 24 * 3);
    for (auto [file, pixels] : {std::pair{"rec709.png", &pa}, std::pair{"acescg.png", &pb}}) {
        auto in = OIIO::ImageInput::open((dir / file).string());
        ASSERT_TRUE(in);
        ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels->data()));
    }
    int worst_code = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        worst_code = std::max(worst_code, std::abs(pa[i] - pb[i]));
    EXPECT_LE(worst_code, 1);
    std::printf("largest PNG code difference: %d\n", worst_code);
    fs::remove_all(dir);
}

TEST(ColourConfig, ExrChromaticitiesAndColourSpaceComeFromTheConfig) {
    const fs::path dir = test::scratch_dir("glint_colour_", "exr");
    const Film film = one_pixel(0.5f, 0.25f, 0.125f);
    // The header as OpenImageIO reads it: `chromaticities` (8 floats, or absent) and the name.
    struct Header {
        std::vector<float> chromaticities;
        std::string colour_space;
    };
    const auto header_of = [&](const std::string& config, const std::string& name) {
        OutputSettings s;
        s.color.ocio_config = config;
        write_image(film, (dir / name).string(), s);
        auto in = OIIO::ImageInput::open((dir / name).string());
        Header h;
        EXPECT_TRUE(in);
        if (!in) return h;
        const OIIO::ImageSpec& spec = in->spec();
        if (const OIIO::ParamValue* c = spec.find_attribute("chromaticities")) {
            const auto* v = static_cast<const float*>(c->data());
            h.chromaticities.assign(v, v + 8);
        }
        h.colour_space = spec.get_string_attribute("oiio:ColorSpace");
        return h;
    };
    // ACES AP1 and the ACES white (Academy S-2014-004 §4.1).
    const Header ap1 = header_of(k_acescg, "acescg.exr");
    ASSERT_EQ(ap1.chromaticities.size(), 8u);
    const double expected[8] = {0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767};
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(ap1.chromaticities[i], expected[i], 1e-5) << i;
    EXPECT_EQ(ap1.colour_space, "ACEScg");

    // The shipped config: ITU-R BT.709-6 primaries, D65.
    const Header rec709 = header_of(k_shipped, "shipped.exr");
    ASSERT_EQ(rec709.chromaticities.size(), 8u);
    const double bt709[8] = {0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290};
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(rec709.chromaticities[i], bt709[i], 1e-5) << i;
    EXPECT_EQ(rec709.colour_space, "lin_rec709");

    // Without either interchange role the primaries cannot be known: no attribute at all.
    const std::string no_interchange =
        config_without(dir, {"aces_interchange", "cie_xyz_d65_interchange"}, "no_interchange.ocio");
    EXPECT_TRUE(header_of(no_interchange, "unknown.exr").chromaticities.empty());
    fs::remove_all(dir);
}

TEST(ColourConfig, AConfigWithoutAnSrgbRoleNamesItAndTheRoles) {
    const fs::path dir = test::scratch_dir("glint_colour_", "no_srgb_role");
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const std::string config = config_without(dir, {"color_picking"}, "no_srgb.ocio");
    const std::string yaml = two_config_scene(dir);
    const std::string expected =
        "test.yaml:9:28: error: OCIO config \"" + config +
        "\": neither a color_picking nor a texture_paint role (image texture \"" +
        (dir / "tex.png").string() +
        "\" is sRGB-encoded; add one of those roles naming the config's sRGB texture space, or "
        "give the texture a colorspace: key)";
    try {
        render_with(yaml, config);
        FAIL() << "a config without an sRGB texture role must be refused";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        EXPECT_EQ(e.diagnostics().at(0).format(), expected);
    }
    // The CLI: exit 2 with the same text (the file named scene.yaml there).
    std::ofstream(dir / "scene.yaml") << yaml;
    const CliRun run = run_glint("render " + (dir / "scene.yaml").string() + " -q --ocio " +
                                 config + " -o " + (dir / "out.exr").string());
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(expected.substr(std::string("test.yaml").size())), std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
    // A colorspace: key on the texture does without the role.
    std::string keyed = yaml;
    keyed.replace(keyed.find("filter: closest"), 15, "filter: closest, colorspace: sRGB - Texture");
    EXPECT_NO_THROW(render_with(keyed, config));
    fs::remove_all(dir);
}

TEST(ColourConfig, ExposureDoublesPerStopBeforeTheView) {
    const Film f = one_pixel(0.1f, 0.25f, 0.4f);
    ColorSettings raw{k_shipped, "sRGB", "Raw"};
    raw.exposure = 1.0;
    std::vector<float> out = display_transform(f, raw);
    EXPECT_EQ(out, (std::vector<float>{0.2f, 0.5f, 0.8f})); // 2^1, exact in binary
    raw.exposure = -1.5;
    out = display_transform(f, raw);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], f.rgb[c] * std::pow(2.0, -1.5), 1e-7);
    // Through the Standard view: the sRGB curve of the doubled value (IEC 61966-2-1).
    ColorSettings standard{k_shipped, "sRGB", "Standard"};
    standard.exposure = 1.0;
    out = display_transform(f, standard);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], srgb_encode(2.0 * f.rgb[c]), 1e-4) << c;
    // The ACEScg config's rendering space is scaled the same way.
    ColorSettings aces_raw{k_acescg, "sRGB", "Raw"};
    aces_raw.exposure = 2.0;
    EXPECT_EQ(display_transform(f, aces_raw), (std::vector<float>{0.4f, 1.0f, 1.6f}));
}

TEST(ColourConfig, LookIsAppliedAndUnknownLooksAreListed) {
    // The shipped look "Half saturation": ASC CDL saturation 0.5 around Rec.709 luma
    // (ASC CDL v1.2: out = L + s·(in − L), L = 0.2126 R + 0.7152 G + 0.0722 B).
    const Film f = one_pixel(0.8f, 0.4f, 0.1f);
    ColorSettings raw{k_shipped, "sRGB", "Raw"};
    raw.look = "Half saturation";
    const std::vector<float> out = display_transform(f, raw);
    const double luma = 0.2126 * 0.8 + 0.7152 * 0.4 + 0.0722 * 0.1;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], luma + 0.5 * (f.rgb[c] - luma), 1e-6) << c;
    // Exposure first, then the look: L scales with the values.
    raw.exposure = 1.0;
    const std::vector<float> both = display_transform(f, raw);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(both[c], 2.0 * out[c], 2e-6) << c;

    try {
        ColorSettings bad{k_shipped, "sRGB", "Standard"};
        bad.look = "Vivid";
        display_transform(f, bad);
        FAIL() << "an unknown look must be refused";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "error: look \"Vivid\": not in the OCIO config \"" + k_shipped +
                      "\" (expected one of: Half saturation)");
    }
    try {
        ColorSettings bad{k_acescg, "sRGB", "Standard"};
        bad.look = "Half saturation";
        display_transform(f, bad);
        FAIL() << "a look the config lacks must be refused";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostics().at(0).format(),
                  "error: look \"Half saturation\": not in the OCIO config \"" + k_acescg +
                      "\" (it has no looks)");
    }
}

TEST(ColourConfig, SceneAndMaterialColourSpacesAreConvertedOnce) {
    // Background written in CIE XYZ (D65): the Rec.709 white (xy 0.3127, 0.3290, Y = 1) is
    // linear Rec.709 (1, 1, 1); the sRGB red primary's XYZ (IEC 61966-2-1 §5.2 matrix, first
    // column) is (1, 0, 0).
    const double xw = 0.3127 / 0.3290, zw = (1.0 - 0.3127 - 0.3290) / 0.3290;
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "glint: 1\nimage: {resolution: [2, 2]}\ncolors: {colorspace: cie_xyz_d65}\n"
         << "background: [" << xw << ", 1, " << zw << "]\n";
    const Film white = render_with(yaml.str(), k_shipped);
    test::expect_color(white.pixel(0, 0), 1.0, 1.0, 1.0, 1e-5);

    // A material's own colorspace beats the scene's: a head-on lit diffuse plane shows the
    // converted colour (pixel = k_dr · colour · I).
    const std::string plane =
        "glint: 1\nimage: {resolution: [2, 2]}\ncolors: {colorspace: aces2065_1}\n"
        "integrator: {ambient: 0}\n"
        "camera: {type: orthographic, height: 1, position: [0, 0, 5], look_at: [0, 0, 0]}\n"
        "materials: {m: {type: hall, colorspace: cie_xyz_d65, diffuse: 1, color: [0.4124, "
        "0.2126, 0.0193]}}\n"
        "shapes: [{type: plane, normal: [0, 0, 1], material: m}]\n"
        "lights: [{type: directional, direction: [0, 0, -1], intensity: 1, colorspace: "
        "lin_rec709}]\n";
    const Film red = render_with(plane, k_shipped);
    test::expect_color(red.pixel(0, 0), 1.0, 0.0, 0.0, 2e-4);

    try {
        render_with("glint: 1\ncolors: {colorspace: Rec.2020}\n", k_shipped);
        FAIL() << "an unknown colour space must be refused";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::scene);
        EXPECT_EQ(e.diagnostics().at(0).format(), "test.yaml:2:22: error: OCIO config \"" +
                                                      k_shipped +
                                                      "\": no colour space or role \"Rec.2020\"");
    }
}

TEST(ColourConfig, ExportPovWritesRenderingSpaceColours) {
    // POV-Ray has no colour management: export-pov writes the values glint renders with. The
    // D65 white written in CIE XYZ is (1, 1, 1) in the shipped config's linear Rec.709.
    const fs::path dir = test::scratch_dir("glint_colour_", "export_pov");
    std::ostringstream yaml;
    yaml.precision(17);
    yaml << "glint: 1\ncolors: {colorspace: cie_xyz_d65}\nbackground: [" << 0.3127 / 0.3290
         << ", 1, " << (1.0 - 0.3127 - 0.3290) / 0.3290 << "]\n";
    std::ofstream(dir / "scene.yaml") << yaml.str();
    const CliRun run = run_glint("export-pov " + (dir / "scene.yaml").string() + " -q --ocio " +
                                 k_shipped + " -o " + (dir / "scene.pov").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::string pov = read_text((dir / "scene.pov").string());
    const std::size_t at = pov.find("background { rgb <");
    ASSERT_NE(at, std::string::npos) << pov;
    double rgb[3] = {0, 0, 0};
    ASSERT_EQ(std::sscanf(pov.c_str() + at, "background { rgb <%lf, %lf, %lf>", &rgb[0], &rgb[1],
                          &rgb[2]),
              3);
    for (double v : rgb) EXPECT_NEAR(v, 1.0, 1e-5);
    fs::remove_all(dir);
}
