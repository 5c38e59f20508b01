// The texture cache as a farm uses it (issue 14 deliverable 6, README "Texture cache"): one
// entry per image content, entries trusted by the recorded SHA-256 of their bytes, a size limit
// with least-recently-used eviction, a cache that cannot be written still renders with one
// warning, --texture-cache-size 0, two processes on one cache, and a stop during a conversion.
// Every case runs the real glint binary (eviction and the last-use protection are per process).
#include "../unit/hostile_input.h"
#include "texture_files.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <chrono>
#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace OIIO = OIIO_NAMESPACE;

using namespace glint;
using namespace glint::test;

namespace {

// An 8x8 orthographic view of a plane coloured by `png`; a small sphere in a corner carries a
// second image texture when `second` is given.
std::string scene_text(const fs::path& png, const fs::path& second = {}) {
    std::string s = "glint: 1\nimage: {resolution: [8, 8]}\n"
                    "camera: {type: orthographic, height: 1, position: [0.5, 0.5, 5], look_at: "
                    "[0.5, 0.5, 0]}\n"
                    "materials:\n  m: {type: hall, color: {type: image, file: " +
                    png.string() + ", filter: closest, wrap: clamp}}\n";
    if (!second.empty())
        s += "  n: {type: hall, color: {type: image, file: " + second.string() + "}}\n";
    s += "shapes:\n  - {type: plane, normal: [0, 0, 1], material: m}\n";
    if (!second.empty())
        s += "  - {type: sphere, center: [0.05, 0.05, 1], radius: 0.02, material: n}\n";
    s += "lights: [{type: directional, direction: [0, 0, -1]}]\n";
    return s;
}

// `glint ARGS -q` in `dir` with XDG_CACHE_HOME=dir/cache (and `env`).
Cli glint_in(const fs::path& dir, const std::string& args, const std::string& env = "") {
    return run_glint_command("cd '" + dir.string() + "' && XDG_CACHE_HOME='" +
                             (dir / "cache").string() + "' " + env + " '" + GLINT_BINARY + "' " +
                             args + " -q");
}

void expect_centre(const fs::path& exr, const Color& expected) {
    OIIO::ImageBuf image(exr.string());
    ASSERT_TRUE(image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << exr;
    float px[4] = {};
    image.getpixel(4, 4, px, 4);
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(px[b], expected[b], 1e-5f) << exr << " band " << b;
}

fs::path cache_folder(const fs::path& dir) {
    return dir / "cache" / "glint" / "textures";
}

// The converted textures (regular files directly in the folder; records live in sub-folders).
std::vector<fs::path> entries(const fs::path& folder) {
    std::vector<fs::path> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec))
        if (e.is_regular_file()) found.push_back(e.path());
    std::sort(found.begin(), found.end());
    return found;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(TextureCacheEntries, TwoPathsToOneImageShareOneEntryAndAChangedFileGetsANewOne) {
    const fs::path dir = hostile_dir("cache-shared");
    write_png(dir / "a.png", 64, 128, 192);
    fs::copy_file(dir / "a.png", dir / "b.png");
    write_text(dir / "a.yaml", scene_text(dir / "a.png"));
    write_text(dir / "b.yaml", scene_text(dir / "b.png"));
    const Cli a = glint_in(dir, "render a.yaml -o a.exr");
    ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
    const Cli b = glint_in(dir, "render b.yaml -o b.exr");
    ASSERT_EQ(b.exit_code, 0) << b.stderr_text;
    expect_centre(dir / "b.exr", linear_of(64, 128, 192));
    EXPECT_EQ(entries(cache_folder(dir)).size(), 1u);
    // Each entry has its record (meta/), each source version its content hash (sources/).
    EXPECT_EQ(entries(cache_folder(dir) / "meta").size(), 1u);
    EXPECT_EQ(entries(cache_folder(dir) / "sources").size(), 2u);
    write_png(dir / "b.png", 200, 40, 10);
    const Cli changed = glint_in(dir, "render b.yaml -o b.exr");
    ASSERT_EQ(changed.exit_code, 0) << changed.stderr_text;
    expect_centre(dir / "b.exr", linear_of(200, 40, 10));
    EXPECT_EQ(entries(cache_folder(dir)).size(), 2u);
}

// A valid texture that holds the entry's own key (glint:texture_key) but other pixels: only
// the recorded hash of the entry's bytes can tell it from the real one.
TEST(TextureCacheEntries, ATamperedEntryIsRebuiltNotShown) {
    const fs::path dir = hostile_dir("cache-tamper");
    write_png(dir / "t.png", 64, 128, 192);
    write_text(dir / "t.yaml", scene_text(dir / "t.png"));
    ASSERT_EQ(glint_in(dir, "render t.yaml -o t.exr").exit_code, 0);
    const std::vector<fs::path> made = entries(cache_folder(dir));
    ASSERT_EQ(made.size(), 1u);
    const fs::path entry = made.front();
    std::string key;
    {
        auto in = OIIO::ImageInput::open(entry.string());
        ASSERT_TRUE(in);
        key = in->spec().get_string_attribute("glint:texture_key");
    }
    ASSERT_EQ(key + ".exr", entry.filename().string());
    OIIO::ImageBuf magenta(OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT));
    const float m[3] = {1.0f, 0.0f, 1.0f};
    OIIO::ImageBufAlgo::fill(magenta, m);
    magenta.specmod().attribute("glint:texture_key", key);
    OIIO::ImageSpec config(magenta.spec());
    const fs::path forged = dir / "forged.exr";
    ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, magenta,
                                                 forged.string(), config));
    fs::rename(forged, entry);
    ASSERT_EQ(glint_in(dir, "render t.yaml -o again.exr").exit_code, 0);
    expect_centre(dir / "again.exr", linear_of(64, 128, 192));
    // Rebuilt in place: the entry holds the real texture again.
    OIIO::ImageBuf rebuilt(entry.string());
    ASSERT_TRUE(rebuilt.read(0, 0, true, OIIO::TypeDesc::FLOAT));
    float px[3] = {};
    rebuilt.getpixel(0, 0, px, 3);
    EXPECT_NEAR(px[0], linear_of(64, 128, 192)[0], 1e-6f);
}

// Last use is the record's modification time (meta/NAME): set here to fixed past times, so the
// order does not depend on how fast three processes follow each other.
TEST(TextureCacheEntries, ALimitThatHoldsTwoOfThreeEvictsTheLeastRecentlyUsed) {
    const fs::path dir = hostile_dir("cache-lru");
    const unsigned char colours[3][3] = {{64, 128, 192}, {200, 40, 10}, {10, 220, 90}};
    const char* names[3] = {"a", "b", "c"};
    for (int i = 0; i < 3; ++i) {
        write_png(dir / (std::string(names[i]) + ".png"), colours[i][0], colours[i][1],
                  colours[i][2]);
        write_text(dir / (std::string(names[i]) + ".yaml"),
                   scene_text(dir / (std::string(names[i]) + ".png")));
    }
    ASSERT_EQ(glint_in(dir, "render a.yaml -o a.exr").exit_code, 0);
    const fs::path entry_a = entries(cache_folder(dir)).at(0);
    ASSERT_EQ(glint_in(dir, "render b.yaml -o b.exr").exit_code, 0);
    std::vector<fs::path> two = entries(cache_folder(dir));
    ASSERT_EQ(two.size(), 2u);
    const fs::path entry_b = two[0] == entry_a ? two[1] : two[0];
    long long bytes = 0;
    for (const fs::path& e : two)
        bytes += static_cast<long long>(fs::file_size(e) +
                                        fs::file_size(cache_folder(dir) / "meta" / e.filename()));
    // b was used before a (a rendered "later" than b): b is the least recently used.
    const auto now = fs::file_time_type::clock::now();
    fs::last_write_time(cache_folder(dir) / "meta" / entry_b.filename(),
                        now - std::chrono::hours(2));
    fs::last_write_time(cache_folder(dir) / "meta" / entry_a.filename(),
                        now - std::chrono::hours(1));
    // Room for two entries and half of a third.
    const long long limit = bytes + bytes / 4;
    const Cli c =
        glint_in(dir, "render c.yaml -o c.exr --texture-cache-size " + std::to_string(limit));
    ASSERT_EQ(c.exit_code, 0) << c.stderr_text;
    expect_centre(dir / "c.exr", linear_of(10, 220, 90));
    const std::vector<fs::path> left = entries(cache_folder(dir));
    ASSERT_EQ(left.size(), 2u);
    EXPECT_TRUE(std::find(left.begin(), left.end(), entry_a) != left.end());
    EXPECT_TRUE(std::find(left.begin(), left.end(), entry_b) == left.end());
    EXPECT_FALSE(fs::exists(cache_folder(dir) / "meta" / entry_b.filename()));
    // Using an entry makes it the most recent: a's record is touched by this render.
    ASSERT_EQ(glint_in(dir, "render a.yaml -o a2.exr").exit_code, 0);
    EXPECT_GT(fs::last_write_time(cache_folder(dir) / "meta" / entry_a.filename()),
              now - std::chrono::minutes(1));
}

TEST(TextureCacheEntries, SizeZeroConvertsForThisRenderOnlyWithoutAWarning) {
    const fs::path dir = hostile_dir("cache-zero");
    write_png(dir / "t.png", 64, 128, 192);
    write_text(dir / "t.yaml", scene_text(dir / "t.png"));
    const Cli r = glint_in(dir, "render t.yaml -o t.exr --texture-cache-size 0");
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, "");
    expect_centre(dir / "t.exr", linear_of(64, 128, 192));
    EXPECT_TRUE(entries(cache_folder(dir)).empty());
    const Cli bad = glint_in(dir, "render t.yaml -o t.exr --texture-cache-size -1");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.stderr_text.find("option --texture-cache-size \"-1\""), std::string::npos)
        << bad.stderr_text;
}

// A 0500 cache folder. Root writes through permission bits, so as root the render runs as
// user nobody (setpriv), for whom 0500 is read-only as for any user.
TEST(TextureCacheEntries, AReadOnlyCacheFolderRendersWithOneWarning) {
    const fs::path dir = hostile_dir("cache-readonly");
    write_png(dir / "a.png", 64, 128, 192);
    write_png(dir / "b.png", 200, 40, 10);
    write_text(dir / "s.yaml", scene_text(dir / "a.png", dir / "b.png"));
    const fs::path folder = cache_folder(dir);
    fs::create_directories(folder);
    std::string as_user;
    if (::geteuid() == 0) {
        if (::access("/usr/bin/setpriv", X_OK) != 0) GTEST_SKIP() << "root without setpriv";
        // nobody (65534) owns the scene folder and the cache; every folder above must let it in.
        for (fs::path p = dir; p != p.root_path(); p = p.parent_path()) {
            struct stat st {};
            ASSERT_EQ(::stat(p.c_str(), &st), 0);
            if (!(st.st_mode & S_IXOTH)) GTEST_SKIP() << p << " is closed to other users";
        }
        for (const auto& e : fs::recursive_directory_iterator(dir))
            ASSERT_EQ(::chown(e.path().c_str(), 65534, 65534), 0);
        ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
        as_user = "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups ";
    }
    ASSERT_EQ(::chmod(folder.c_str(), 0500), 0);
    const Cli r = run_glint_command("cd '" + dir.string() + "' && XDG_CACHE_HOME='" +
                                    (dir / "cache").string() + "' " + as_user + "'" + GLINT_BINARY +
                                    "' render s.yaml -o out.exr -q");
    ::chmod(folder.c_str(), 0700);
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    const std::string warning = "warning: texture cache \"" + folder.string() +
                                "\": cannot be written (Permission denied)" + k_for_this_render +
                                "\n";
    EXPECT_EQ(count(r.stderr_text, "texture cache"), 1u) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(warning), std::string::npos) << r.stderr_text;
    expect_centre(dir / "out.exr", linear_of(64, 128, 192));
    EXPECT_TRUE(entries(folder).empty());
}

// Two processes convert the same textures into one cache at once: both render right, and the
// entries they leave are complete and trusted (a third render converts nothing: it leaves the
// records' content hashes as they were).
TEST(TextureCacheEntries, TwoProcessesShareOneCache) {
    const fs::path dir = hostile_dir("cache-concurrent");
    write_png(dir / "a.png", 64, 128, 192);
    write_png(dir / "b.png", 200, 40, 10);
    write_text(dir / "ab.yaml", scene_text(dir / "a.png", dir / "b.png"));
    write_text(dir / "ba.yaml", scene_text(dir / "b.png", dir / "a.png"));
    const std::string cache = "XDG_CACHE_HOME='" + (dir / "cache").string() + "' ";
    const Cli both =
        run_glint_command("cd '" + dir.string() + "' && (" + cache + "'" + GLINT_BINARY +
                          "' render ab.yaml -o ab.exr -q & " + cache + "'" + GLINT_BINARY +
                          "' render ba.yaml -o ba.exr -q & wait %1 && wait %2)");
    ASSERT_EQ(both.exit_code, 0) << both.stderr_text;
    EXPECT_EQ(both.stderr_text, "");
    expect_centre(dir / "ab.exr", linear_of(64, 128, 192));
    expect_centre(dir / "ba.exr", linear_of(200, 40, 10));
    ASSERT_EQ(entries(cache_folder(dir)).size(), 2u);
    for (const auto& e : fs::directory_iterator(cache_folder(dir)))
        EXPECT_NE(e.path().filename().string()[0], '.') << "a temporary is left: " << e.path();
}

// A farm converts once: glint maketx fills the cache, and the render that follows finds the
// entry without converting (the entry's inode and modification time stay as maketx left them,
// no other entry appears). -o writes the converted texture to a file of its own.
TEST(TextureCacheEntries, MaketxConvertsAheadOfTheRender) {
    const fs::path dir = hostile_dir("cache-maketx");
    write_png(dir / "t.png", 64, 128, 192);
    write_text(dir / "t.yaml", scene_text(dir / "t.png"));
    const Cli made = glint_in(dir, "maketx t.png");
    ASSERT_EQ(made.exit_code, 0) << made.stderr_text;
    const std::vector<fs::path> before = entries(cache_folder(dir));
    ASSERT_EQ(before.size(), 1u);
    struct stat was {};
    ASSERT_EQ(::stat(before[0].c_str(), &was), 0);
    const Cli r = glint_in(dir, "render t.yaml -o t.exr");
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    expect_centre(dir / "t.exr", linear_of(64, 128, 192));
    ASSERT_EQ(entries(cache_folder(dir)), before);
    struct stat is {};
    ASSERT_EQ(::stat(before[0].c_str(), &is), 0);
    EXPECT_EQ(is.st_ino, was.st_ino);
    EXPECT_EQ(is.st_mtim.tv_sec, was.st_mtim.tv_sec);
    EXPECT_EQ(is.st_mtim.tv_nsec, was.st_mtim.tv_nsec);

    const Cli to_file = glint_in(dir, "maketx t.png --colorspace data -o t.tx.exr");
    ASSERT_EQ(to_file.exit_code, 0) << to_file.stderr_text;
    OIIO::ImageBuf tx((dir / "t.tx.exr").string());
    ASSERT_TRUE(tx.read(0, 0, true, OIIO::TypeDesc::FLOAT));
    EXPECT_GT(tx.nmiplevels(), 1);
    float px[3] = {};
    tx.getpixel(0, 0, px, 3);
    EXPECT_NEAR(px[0], 64 / 255.0f, 1e-6f);        // data: not colour-converted
    EXPECT_EQ(entries(cache_folder(dir)), before); // -o leaves the cache alone
    const Cli two = glint_in(dir, "maketx t.png t.png -o x.exr");
    EXPECT_EQ(two.exit_code, 2);
    EXPECT_EQ(two.stderr_text, "error: glint maketx -o FILE: exactly one input\n");
}

// Issue 14: "a texture that the mapping never reads, when missing, is fatal too". The glTF
// mapping does not read occlusionTexture (a Whitted model has no ambient occlusion term): its
// file is never opened, so a missing one is the mapping's warning, not exit 3. The base colour
// texture it does read is still exit 3 when missing.
TEST(TextureCacheEntries, ATextureTheMappingNeverReadsIsNotOpened) {
    const fs::path dir = hostile_dir("cache-unread");
    GltfBuilder b = quad_model();
    b.add_material("m", {1, 1, 1, 1}, 0.0, 1.0);
    b.model.meshes[0].primitives[0].material = 0;
    tinygltf::Image image;
    image.uri = "missing-occlusion.png";
    b.model.images.push_back(image);
    tinygltf::Texture tex;
    tex.source = 0;
    b.model.textures.push_back(tex);
    b.model.materials[0].occlusionTexture.index = 0;
    ASSERT_TRUE(b.write((dir / "m.gltf").string(), false, false));
    const Cli r = glint_in(dir, "render m.gltf -o m.exr --width 32 --height 24");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("/materials/0/occlusionTexture: ignored"), std::string::npos)
        << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find("error"), std::string::npos) << r.stderr_text;
    EXPECT_TRUE(fs::exists(dir / "m.exr"));
    b.model.materials[0].occlusionTexture.index = -1;
    b.model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    ASSERT_TRUE(b.write((dir / "m.gltf").string(), false, false));
    EXPECT_EQ(glint_in(dir, "render m.gltf -o m2.exr --width 32 --height 24").exit_code, 3);
}
