// The plugin trust model (docs/plugins.md, "Trust"; issue 17 deliverable 4): a shared library
// that is not a glint plugin never runs (neither for a scene naming its type nor for listing
// the plugins), and folders or files other users can write are refused with exact messages.
#include "glint/plugin/registry.h"
#include "glint/scene/loader.h"
#include "hostile_input.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

using namespace glint;
using namespace glint::test;

namespace {

const std::string k_test_plugins = GLINT_TEST_PLUGIN_DIR;
const std::string k_plugins = GLINT_PLUGIN_DIR;
const std::string k_rule = "glint loads plugins only from files and folders that no user but you "
                           "and root can write (docs/plugins.md, \"Trust\")";

std::vector<std::string> errors_of(const std::string& yaml, const PluginRegistry& registry) {
    try {
        validate_scene(*parse_yaml_text(yaml, "p.yaml"), registry);
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {};
}

// A plugin folder holding planted.so under the type name `velvet` and a copy of hall.so.
fs::path planted_folder(const std::string& name) {
    const fs::path dir = hostile_dir(name) / "plugins";
    fs::create_directories(dir);
    fs::copy_file(k_test_plugins + "/planted.so", dir / "velvet.so");
    fs::copy_file(k_plugins + "/hall.so", dir / "hall.so");
    return dir;
}

} // namespace

TEST(PluginTrust, APlantedLibraryNeverRunsForASceneOrForTheList) {
    const fs::path dir = planted_folder("planted");
    const fs::path marker = dir.parent_path() / "constructor-ran";
    ::setenv("GLINT_TEST_PLANTED_MARKER", marker.c_str(), 1);
    PluginRegistry registry({dir.string(), k_plugins});
    // The scene names the planted file's type: refused from its section table, before dlopen.
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: velvet}}\n", registry),
              std::vector<std::string>{"p.yaml:2:23: error: material \"a\" key \"type\": material "
                                       "type \"velvet\": plugin \"" +
                                       (dir / "velvet.so").string() +
                                       "\": not a glint plugin (no .note.glint section; it was "
                                       "not loaded)"});
    // A misspelt type lists the working types from the notes alone: nothing is loaded.
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: velvte}}\n", registry),
              std::vector<std::string>{"p.yaml:2:23: error: material \"a\" key \"type\": unknown "
                                       "material type \"velvte\" (expected one of: hall, pbr, "
                                       "povray)"});
    for (const std::string& file : registry.loaded_files())
        EXPECT_NE(fs::path(file).parent_path(), dir) << file; // only the default integrator
    // Listing every plugin (glint plugins) loads the glint plugins only.
    EXPECT_FALSE(registry.all().empty());
    EXPECT_EQ(registry.broken_files().at((dir / "velvet.so").string()),
              "plugin \"" + (dir / "velvet.so").string() +
                  "\": not a glint plugin (no .note.glint section; it was not loaded)");
    EXPECT_FALSE(fs::exists(marker));
    // The CLI's list, through GLINT_PLUGIN_PATH.
    const std::string command = "GLINT_PLUGIN_PATH='" + dir.string() + "' '" + GLINT_BINARY +
                                "' plugins > '" + (dir.parent_path() / "list.txt").string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0);
    std::ifstream list(dir.parent_path() / "list.txt");
    const std::string text((std::istreambuf_iterator<char>(list)), {});
    EXPECT_NE(text.find("material hall (" + (dir / "hall.so").string() + ")"), std::string::npos);
    EXPECT_NE(text.find("not loaded: plugin \"" + (dir / "velvet.so").string() +
                        "\": not a glint plugin (no .note.glint section; it was not loaded)"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(marker));
    ::unsetenv("GLINT_TEST_PLANTED_MARKER");
}

TEST(PluginTrust, AFolderOthersCanWriteIsRefused) {
    const fs::path dir = planted_folder("world-writable");
    ASSERT_EQ(::chmod(dir.c_str(), 0777), 0);
    PluginRegistry registry({dir.string(), k_plugins});
    const std::string refusal =
        "plugin folder \"" + dir.string() + "\": writable by every user (mode 0777); " + k_rule;
    EXPECT_EQ(
        errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", registry),
        (std::vector<std::string>{
            "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": " + refusal,
            "error: integrator key \"type\": integrator type \"whitted\": " + refusal}));
    EXPECT_TRUE(registry.loaded_files().empty());

    // The same through the CLI: exit 2, no output.
    write_text(dir.parent_path() / "s.yaml",
               "glint: 1\nimage: {resolution: [4, 4]}\nmaterials: {a: {type: hall}}\n"
               "shapes: [{type: sphere, material: a}]\n");
    const std::string out = (dir.parent_path() / "out.exr").string();
    const std::string command = "GLINT_PLUGIN_PATH='" + dir.string() + "' '" + GLINT_BINARY +
                                "' render '" + (dir.parent_path() / "s.yaml").string() + "' -o '" +
                                out + "' 2>&1 >/dev/null";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        text.append(buffer, n);
    const int status = ::pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 2);
    const std::string scene = (dir.parent_path() / "s.yaml").string();
    EXPECT_EQ(text,
              scene +
                  ":3:23: error: material \"a\" key \"type\": material type \"hall\": " + refusal +
                  "\nerror: integrator key \"type\": integrator type \"whitted\": " + refusal +
                  "\n" + scene +
                  ":4:35: error: shapes[0] key \"material\": unknown material \"a\" "
                  "(expected one of: <none defined>)\n3 errors\n");
    EXPECT_FALSE(fs::exists(out));

    ASSERT_EQ(::chmod(dir.c_str(), 0775), 0);
    PluginRegistry group({dir.string()});
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", group)[0],
              "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": plugin "
              "folder \"" +
                  dir.string() + "\": writable by its group (mode 0775); " + k_rule);
}

TEST(PluginTrust, AFolderAboveOthersCanWriteIsRefused) {
    const fs::path dir = planted_folder("parent-writable");
    ASSERT_EQ(::chmod(dir.parent_path().c_str(), 0777), 0);
    PluginRegistry registry({dir.string()});
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", registry)[0],
              "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": plugin "
              "folder \"" +
                  dir.string() + "\": the folder above it, \"" + dir.parent_path().string() +
                  "\", is writable by every user (mode 0777); " + k_rule);
    // Sticky, like /tmp: other users cannot rename what they do not own, so it is trusted.
    ASSERT_EQ(::chmod(dir.parent_path().c_str(), 01777), 0);
    PluginRegistry sticky({dir.string(), k_plugins});
    EXPECT_TRUE(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", sticky).empty());
    ASSERT_EQ(::chmod(dir.parent_path().c_str(), 0755), 0);
}

TEST(PluginTrust, AFileOthersCanWriteOrOwnIsRefused) {
    const fs::path dir = planted_folder("file-writable");
    ASSERT_EQ(::chmod((dir / "hall.so").c_str(), 0666), 0);
    PluginRegistry registry({dir.string()});
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", registry)[0],
              "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": plugin \"" +
                  (dir / "hall.so").string() + "\": writable by every user (mode 0666); " + k_rule);
    EXPECT_TRUE(registry.loaded_files().empty());
    if (::geteuid() != 0) GTEST_SKIP() << "giving a file to another user needs root";
    ASSERT_EQ(::chmod((dir / "hall.so").c_str(), 0644), 0);
    ASSERT_EQ(::chown((dir / "hall.so").c_str(), 4321, 4321), 0);
    PluginRegistry owned({dir.string()});
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", owned)[0],
              "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": plugin \"" +
                  (dir / "hall.so").string() + "\": owned by user 4321, not by you or root; " +
                  k_rule);
    ASSERT_EQ(::chown(dir.c_str(), 4321, 4321), 0);
    PluginRegistry folder({dir.string()});
    EXPECT_EQ(errors_of("glint: 1\nmaterials: {a: {type: hall}}\n", folder)[0],
              "p.yaml:2:23: error: material \"a\" key \"type\": material type \"hall\": plugin "
              "folder \"" +
                  dir.string() + "\": owned by user 4321, not by you or root; " + k_rule);
}

TEST(PluginTrust, ListingLoadsEachTypeFromTheFirstFolderInSearchOrder) {
    // A folder searched first whose path sorts after the built-in one: listing every plugin must
    // load its copy of hall, as a scene naming hall would (a sort over all folders' files once
    // let the built-in copy win whenever its path sorted first, as in a CI clone under /tmp).
    const fs::path first = fs::path(k_plugins).parent_path() / "zz-searched-first";
    fs::remove_all(first);
    fs::create_directories(first);
    fs::permissions(first, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
    fs::copy_file(k_plugins + "/hall.so", first / "hall.so");
    PluginRegistry listing({first.string(), k_plugins});
    const std::vector<const PluginInfo*> all = listing.all();
    std::string file;
    for (const PluginInfo* info : all)
        if (info->kind == PluginKind::material && info->type == "hall") file = info->file;
    EXPECT_EQ(file, (first / "hall.so").string());
    PluginRegistry scene({first.string(), k_plugins});
    EXPECT_EQ(scene.find(PluginKind::material, "hall")->file, (first / "hall.so").string());
    fs::remove_all(first);
}
