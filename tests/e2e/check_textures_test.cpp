// Issue 17: `glint check` finds every image texture a scene uses and refuses what `render` would
// refuse before decoding one (README "What `glint check` checks, and what it does not"): a
// missing file (exit 3), a header OpenImageIO cannot read (exit 2), a texture past the pixel
// limit (exit 2, tests/unit/texture_limits_test.cpp). Each case runs both commands: the same
// message at the texture's file:line:col and the same exit code.
#include "../unit/hostile_input.h"

#include <gtest/gtest.h>

using namespace glint;
using namespace glint::test;

namespace {

// `glint check` and `glint render` of dir/scene.yaml: the exit code and stderr of each.
struct Both {
    Cli check, render;
};
Both check_and_render(const fs::path& dir) {
    return {run_glint_in(dir, "check scene.yaml"),
            run_glint_in(dir, "render scene.yaml -o out.exr --width 8 --height 8")};
}

const std::string k_rest = "lights: [{type: point, position: [0, 5, 5]}]\n"
                           "shapes: [{type: sphere, material: m}]\n";

} // namespace

TEST(CheckTextures, AMissingTextureOfAMaterialIsExitThreeAsAtRender) {
    const fs::path dir = hostile_dir("check-missing");
    write_text(dir / "scene.yaml", "glint: 1\nmaterials:\n  m: {type: hall, color: {type: image, "
                                   "file: wood.png}}\n" +
                                       k_rest);
    const Both r = check_and_render(dir);
    const std::string expected = "scene.yaml:3:26: error: image texture \"wood.png\": does not "
                                 "exist\n";
    EXPECT_EQ(r.check.exit_code, 3);
    EXPECT_EQ(r.check.stderr_text, expected);
    EXPECT_EQ(r.render.exit_code, 3);
    EXPECT_EQ(r.render.stderr_text, expected);
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
}

TEST(CheckTextures, AMissingTextureInAColourMapEntryIsFoundAtTheEntry) {
    const fs::path dir = hostile_dir("check-colour-map");
    write_text(dir / "scene.yaml", "glint: 1\n"
                                   "materials:\n"
                                   "  m:\n"
                                   "    type: povray\n"
                                   "    pigment:\n"
                                   "      type: gradient\n"
                                   "      color_map:\n"
                                   "        - [0, [1, 0, 0]]\n"
                                   "        - [1, {type: checker, color2: {type: image, file: "
                                   "tiles/t.png}}]\n" +
                                       k_rest);
    const Both r = check_and_render(dir);
    const std::string expected = "scene.yaml:9:39: error: image texture \"tiles/t.png\": does not "
                                 "exist\n";
    EXPECT_EQ(r.check.exit_code, 3);
    EXPECT_EQ(r.check.stderr_text, expected);
    EXPECT_EQ(r.render.exit_code, 3);
    EXPECT_EQ(r.render.stderr_text, expected);
}

TEST(CheckTextures, AFileOpenImageIOCannotReadIsExitTwoAsAtRender) {
    const fs::path dir = hostile_dir("check-unreadable");
    write_text(dir / "t.png", "this is not a PNG file at all");
    write_text(dir / "scene.yaml",
               "glint: 1\nmaterials:\n  m: {type: hall, color: {type: image, file: t.png}}\n" +
                   k_rest);
    const Both r = check_and_render(dir);
    // OpenImageIO 2.4's PNG reader's words, through ImageBuf::init_spec as the plugin reads it.
    const std::string expected = "scene.yaml:3:26: error: image texture \"t.png\": cannot be read "
                                 "(Invalid image file \"t.png\": Not a PNG file)\n";
    EXPECT_EQ(r.check.exit_code, 2);
    EXPECT_EQ(r.check.stderr_text, expected);
    EXPECT_EQ(r.render.exit_code, 2);
    EXPECT_EQ(r.render.stderr_text, expected);
}

TEST(CheckTextures, LayersAndTheSkyAreLookedAtAndEveryProblemIsListed) {
    // Render stops at the first texture it builds (materials, then the sky); check lists them
    // all, the first one first, and exits with that one's code.
    const fs::path dir = hostile_dir("check-layers");
    write_text(dir / "bad.png", "not a PNG");
    write_text(dir / "scene.yaml",
               "glint: 1\n"
               "materials:\n"
               "  m:\n"
               "    type: povray\n"
               "    layers:\n"
               "      - [0, {type: povray_layer, pigment: {type: image, file: layer.png}}]\n"
               "  n: {type: hall, color: {type: image, file: bad.png}}\n"
               "sky: {type: sky_layers, layers: [[0, {type: povray_layer, pigment: {type: image, "
               "file: sky.png}}]]}\n" +
                   k_rest);
    const Both r = check_and_render(dir);
    EXPECT_EQ(r.check.exit_code, 3);
    EXPECT_EQ(r.check.stderr_text,
              "scene.yaml:6:43: error: image texture \"layer.png\": does not exist\n"
              "scene.yaml:7:26: error: image texture \"bad.png\": cannot be read (Invalid image "
              "file \"bad.png\": Not a PNG file)\n"
              "scene.yaml:8:68: error: image texture \"sky.png\": does not exist\n"
              "3 errors\n");
    EXPECT_EQ(r.render.exit_code, 3);
    EXPECT_EQ(r.render.stderr_text,
              "scene.yaml:6:43: error: image texture \"layer.png\": does not exist\n");
}

TEST(CheckTextures, OnlyTheHeaderIsRead) {
    // A PNG whose header is whole and whose pixels are cut off passes check (it decodes
    // nothing) and fails render: README says so.
    const fs::path dir = hostile_dir("check-header-only");
    // The start of the zlib stream in its IDAT, and then the file ends.
    const std::string png = png_up_to_idat_data(4, 4);
    write_text(dir / "cut.png", png);
    write_text(dir / "scene.yaml",
               "glint: 1\nmaterials:\n  m: {type: hall, color: {type: image, file: cut.png}}\n" +
                   k_rest);
    const Cli check = run_glint_in(dir, "check scene.yaml");
    // Under the ASan suite LeakSanitizer reports 31 bytes allocated in OpenImageIO 2.4's
    // ImageInput::geterror after this failed PNG read, and turns the exit code into 1: most
    // likely the per-thread error string OpenImageIO keeps, reachable only from dynamic TLS,
    // which the suite does not scan (intercept_tls_get_addr=0, tools/dev asan says why). Not
    // glint's memory, so the leak check is off for this one run.
    const Cli render = run_glint_in(dir, "render scene.yaml -o out.exr --width 8 --height 8",
                                    "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\"");
    const Both r{check, render};
    EXPECT_EQ(r.check.exit_code, 0) << r.check.stderr_text;
    EXPECT_EQ(r.check.stderr_text, "");
    EXPECT_EQ(r.render.exit_code, 2) << r.render.stderr_text;
    // (libpng also prints its own "libpng error: ..." line on stderr first, outside glint.)
    EXPECT_NE(r.render.stderr_text.find(
                  "scene.yaml:3:26: error: image texture \"cut.png\": cannot be read ("),
              std::string::npos)
        << r.render.stderr_text;
}

TEST(CheckTextures, AMissingImageOfAGltfFileIsFoundByTheGltfChecks) {
    // glTF textures are image textures with absolute names, and the importer already looks for
    // external images: check reports a missing one as render does.
    const fs::path dir = hostile_dir("check-gltf");
    GltfBuilder b = quad_model();
    b.model.materials.push_back({});
    b.model.meshes[0].primitives[0].material = 0;
    tinygltf::Image image;
    image.uri = "base.png";
    b.model.images.push_back(image);
    tinygltf::Texture tex;
    tex.source = 0;
    b.model.textures.push_back(tex);
    b.model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    ASSERT_TRUE(b.write((dir / "m.gltf").string(), false, false));
    write_text(dir / "scene.yaml", "glint: 1\nshapes: [{type: gltf, file: m.gltf}]\n");
    const Both r = check_and_render(dir);
    // The glTF file as the scene names it, resolved against the scene's folder; the image by
    // the absolute name the importer looked for.
    const std::string expected = "m.gltf: error: /images/0/uri: \"base.png\" does not exist "
                                 "(looked for " +
                                 (dir / "base.png").string() + ")\n";
    EXPECT_EQ(r.check.exit_code, 3);
    EXPECT_EQ(r.check.stderr_text, expected);
    EXPECT_EQ(r.render.exit_code, 3);
    EXPECT_EQ(r.render.stderr_text, expected);
}
