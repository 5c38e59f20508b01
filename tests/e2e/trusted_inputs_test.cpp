// Issue 17, files and trust: outputs may not replace a glTF file or a texture the scene reads;
// corrupt inputs are bad input (exit 2), missing ones missing input (exit 3); the texture cache
// is private and trusts an entry by its content key (README, "Texture cache").
#include "../unit/hostile_input.h"
#include "../unit/test_scene.h"
#include "texture_files.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <sys/stat.h>
#include <unistd.h>

namespace OIIO = OIIO_NAMESPACE;

using namespace glint;
using namespace glint::test;

namespace {

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A valid MIP-mapped texture file of linear magenta: what an attacker would plant.
void write_magenta_texture(const fs::path& path) {
    OIIO::ImageBuf magenta(OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT));
    const float m[3] = {1.0f, 0.0f, 1.0f};
    OIIO::ImageBufAlgo::fill(magenta, m);
    OIIO::ImageSpec config(magenta.spec());
    ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, magenta,
                                                 path.string(), config));
}

std::string textured_plane(const fs::path& png) {
    return "glint: 1\nimage: {resolution: [8, 8]}\n"
           "camera: {type: orthographic, height: 1, position: [0.5, 0.5, 5], look_at: [0.5, 0.5, "
           "0]}\n"
           "materials: {m: {type: hall, color: {type: image, file: " +
           png.string() +
           ", filter: closest, wrap: clamp}}}\n"
           "shapes: [{type: plane, normal: [0, 0, 1], material: m}]\n"
           "lights: [{type: directional, direction: [0, 0, -1]}]\n";
}

struct Rendered {
    Color centre;
    std::vector<std::string> warnings;
};

Rendered render_plane(const fs::path& png) {
    auto scene = build_render_scene(scene_desc(textured_plane(png)), builtin_registry(),
                                    AccelOptions{}, GLINT_OCIO_CONFIG);
    Rendered r;
    r.warnings = scene->warnings;
    r.centre = render(*scene, RenderOptions{}).film.pixel(4, 4);
    return r;
}

void expect_colour(const Color& got, const Color& expected) {
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(got[b], expected[b], 1e-5f) << "band " << b;
}

int entries(const fs::path& folder) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec)) n += e.is_regular_file() ? 1 : 0;
    return n;
}

} // namespace

TEST(TrustedInputs, OutputsMayNotReplaceAGltfFileOrATexture) {
    const fs::path dir = hostile_dir("inputs-texture");
    quad_model().write((dir / "m.gltf").string(), true, false);
    write_text(dir / "t.png", "not read before the refusal");
    write_text(dir / "scene.yaml",
               "glint: 1\nimage: {resolution: [8, 8], spp: 1}\n"
               "materials: {m: {type: hall, color: {type: checker, color1: {type: image, file: "
               "t.png}}}}\nshapes: [{type: gltf, file: m.gltf}, {type: sphere, material: m}]\n");
    const std::string canonical = fs::canonical(dir).string();
    const std::string gltf_before = read_all(dir / "m.gltf");
    const Cli stats = run_glint_in(dir, "render scene.yaml -o out.exr --stats m.gltf");
    EXPECT_EQ(stats.exit_code, 2);
    EXPECT_EQ(stats.stderr_text, "error: option --stats \"m.gltf\": is an input of the scene (" +
                                     canonical +
                                     "/m.gltf); refusing to replace it (expected a file the "
                                     "render does not read)\n");
    const Cli output = run_glint_in(dir, "render scene.yaml -o t.png");
    EXPECT_EQ(output.exit_code, 2);
    EXPECT_EQ(output.stderr_text, "error: output \"t.png\": is an input of the scene (" +
                                      canonical +
                                      "/t.png); refusing to replace it (expected a file the "
                                      "render does not read)\n");
    EXPECT_EQ(read_all(dir / "m.gltf"), gltf_before);
    EXPECT_EQ(read_all(dir / "t.png"), "not read before the refusal");
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
}

TEST(TrustedInputs, CorruptInputsAreExitTwoMissingOnesExitThree) {
    const fs::path dir = hostile_dir("corrupt");
    write_text(dir / "t.png", "this is not a PNG file at all");
    write_text(dir / "scene.yaml", textured_plane(dir / "t.png"));
    const Cli texture = run_glint_in(dir, "render scene.yaml -o out.exr");
    EXPECT_EQ(texture.exit_code, 2) << texture.stderr_text;
    EXPECT_EQ(texture.stderr_text.rfind("scene.yaml:4:36: error: image texture \"" +
                                            (dir / "t.png").string() + "\": cannot be read (",
                                        0),
              0u)
        << texture.stderr_text;
    fs::remove(dir / "t.png");
    const Cli missing = run_glint_in(dir, "render scene.yaml -o out.exr");
    EXPECT_EQ(missing.exit_code, 3);
    EXPECT_EQ(missing.stderr_text, "scene.yaml:4:36: error: image texture \"" +
                                       (dir / "t.png").string() + "\": does not exist\n");
    // A farm tile that is not an EXR, and one that is not there.
    write_text(dir / "tile.exr", "truncated");
    const Cli tile = run_glint_in(dir, "merge -o merged.exr tile.exr");
    EXPECT_EQ(tile.exit_code, 2) << tile.stderr_text;
    EXPECT_EQ(tile.stderr_text.rfind("error: image \"tile.exr\": cannot be read (", 0), 0u)
        << tile.stderr_text;
    const Cli absent = run_glint_in(dir, "merge -o merged.exr absent.exr");
    EXPECT_EQ(absent.exit_code, 3) << absent.stderr_text;
    EXPECT_EQ(absent.stderr_text.rfind("error: image \"absent.exr\": cannot be read (", 0), 0u)
        << absent.stderr_text;
    EXPECT_FALSE(fs::exists(dir / "out.exr"));
    EXPECT_FALSE(fs::exists(dir / "merged.exr"));
}

// The old cache fell back to /tmp/glint-textures-<uid> (any user can create it first) and took
// any file under the entry's name: a planted texture turned the render magenta.
TEST(TextureCache, APlantedFileInTheOldTemporaryFolderIsNotUsed) {
    const fs::path dir = hostile_dir("planted-tmp");
    write_png(dir / "t.png", 64, 128, 192);
    // The name the old code gave the entry (plugins/texture/image.cpp before issue 17).
    const fs::path source = dir / "t.png";
    const std::size_t old_key = std::hash<std::string>{}(
        fs::weakly_canonical(source).string() + "|" + std::to_string(fs::file_size(source)) + "|" +
        std::to_string(fs::last_write_time(source).time_since_epoch().count()) + "|" +
        "srgb_texture" + "|" + GLINT_OCIO_CONFIG);
    const fs::path old_folder =
        fs::temp_directory_path() / ("glint-textures-" + std::to_string(::getuid()));
    fs::create_directories(old_folder);
    const fs::path planted = old_folder / (std::to_string(old_key) + ".exr");
    write_magenta_texture(planted);
    const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
    ::unsetenv("XDG_CACHE_HOME");
    ::unsetenv("HOME");
    const Rendered r = render_plane(source);
    if (!home.empty()) ::setenv("HOME", home.c_str(), 1);
    fs::remove(planted);
    std::error_code ec;
    fs::remove(old_folder, ec); // only if it is empty: it may be another render's
    expect_colour(r.centre, linear_of(64, 128, 192));
    EXPECT_EQ(r.warnings,
              std::vector<std::string>{"no texture cache (neither XDG_CACHE_HOME nor HOME is set)" +
                                       k_for_this_render});
}

TEST(TextureCache, AFolderOthersCanWriteIsRefusedWithAWarning) {
    const fs::path dir = hostile_dir("cache-world-writable"); // XDG_CACHE_HOME = dir/cache
    write_png(dir / "t.png", 64, 128, 192);
    const fs::path folder = dir / "cache" / "glint" / "textures";
    fs::create_directories(folder);
    ASSERT_EQ(::chmod(folder.c_str(), 0777), 0);
    const Rendered r = render_plane(dir / "t.png");
    expect_colour(r.centre, linear_of(64, 128, 192));
    EXPECT_EQ(r.warnings, std::vector<std::string>{"texture cache \"" + folder.string() +
                                                   "\": writable by every user (mode 0777)" +
                                                   k_for_this_render});
    EXPECT_EQ(entries(folder), 0);
    if (::geteuid() != 0) GTEST_SKIP() << "giving a folder to another user needs root";
    ASSERT_EQ(::chmod(folder.c_str(), 0700), 0);
    ASSERT_EQ(::chown(folder.c_str(), 4321, 4321), 0);
    const Rendered owned = render_plane(dir / "t.png");
    expect_colour(owned.centre, linear_of(64, 128, 192));
    EXPECT_EQ(owned.warnings,
              std::vector<std::string>{"texture cache \"" + folder.string() +
                                       "\": owned by user 4321, not by you" + k_for_this_render});
    EXPECT_EQ(entries(folder), 0);
}

TEST(TextureCache, AnEntryIsTrustedByItsContentKeyNotItsName) {
    const fs::path dir = hostile_dir("cache-content");
    write_png(dir / "t.png", 64, 128, 192);
    const fs::path folder = dir / "cache" / "glint" / "textures";
    const Rendered first = render_plane(dir / "t.png");
    expect_colour(first.centre, linear_of(64, 128, 192));
    EXPECT_TRUE(first.warnings.empty());
    struct stat st {};
    ASSERT_EQ(::stat(folder.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u); // created private
    ASSERT_EQ(entries(folder), 1);
    // The one converted texture (the cache also holds its records' folders, meta/ and sources/).
    fs::path entry;
    for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file()) entry = e.path();
    ASSERT_FALSE(entry.empty());
    // A magenta texture under the entry's name (a damaged or planted file): not used.
    fs::remove(entry);
    write_magenta_texture(entry);
    expect_colour(render_plane(dir / "t.png").centre, linear_of(64, 128, 192));
    EXPECT_EQ(entries(folder), 1);
    // The source changed, same name, size and modification time: a new entry, the new colour.
    const auto time = fs::last_write_time(dir / "t.png");
    const auto size = fs::file_size(dir / "t.png");
    write_png(dir / "t.png", 200, 40, 10);
    fs::last_write_time(dir / "t.png", time);
    ASSERT_EQ(fs::file_size(dir / "t.png"), size);
    expect_colour(render_plane(dir / "t.png").centre, linear_of(200, 40, 10));
    EXPECT_EQ(entries(folder), 2);
}

TEST(TextureCache, AnUnwritableCacheIsAWarningAndTheRenderGoesOn) {
    const fs::path dir = hostile_dir("cache-unwritable");
    write_png(dir / "t.png", 64, 128, 192);
    write_text(dir / "scene.yaml", textured_plane(dir / "t.png"));
    write_text(dir / "not-a-folder", "XDG_CACHE_HOME names this file");
    const Cli r = run_glint_in(dir, "render scene.yaml -o out.exr",
                               "XDG_CACHE_HOME='" + (dir / "not-a-folder").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("warning: texture cache \"" +
                                 (dir / "not-a-folder" / "glint" / "textures").string() +
                                 "\": cannot be created (Not a directory)" + k_for_this_render +
                                 "\n"),
              std::string::npos)
        << r.stderr_text;
    EXPECT_TRUE(fs::exists(dir / "out.exr"));
}
