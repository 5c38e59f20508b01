// Scene files past the loader's limits (issue 17, README "Limits"): YAML nested too deep, alias
// bombs, include bombs, an include of a file that is no scene (its content must not be echoed).
// Each is exit 2 with the limit named.
#include "hostile_input.h"

using namespace glint;
namespace fs = std::filesystem;

TEST(SceneLimits, DeeplyNestedYamlIsALimit) {
    const fs::path dir = test::hostile_dir("yaml-depth");
    const fs::path file = dir / "nested.yaml";
    test::write_text(file, "glint: 1\nimage: {x: " + std::string(300, '[') + std::string(300, ']') +
                               "}\n");
    const test::Outcome o = test::load_through_commit(file.string());
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{file.string() +
                                        ":2:267: error: nesting: maps and lists nested deeper "
                                        "than 256 levels (a limit, see the README's "
                                        "\"Limits\")"}));
    // Far deeper: yaml-cpp's own guard, still a located error (exit 2), not a crash.
    test::write_text(file, "glint: 1\nimage: {x: " + std::string(100000, '[') + "\n");
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text.rfind(file.string() + ":", 0), 0u) << r.stderr_text;
}

TEST(SceneLimits, YamlAliasBombIsALimitNotBadAlloc) {
    // 10 levels of 10 aliases: 10^10 nodes from a few hundred bytes.
    const fs::path dir = test::hostile_dir("alias");
    std::string text = "glint: 1\nbomb:\n  a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
    for (int level = 1; level <= 10; ++level) {
        text += "  a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(level - 1);
        text += "]\n";
    }
    const fs::path file = dir / "bomb.yaml";
    test::write_text(file, text);
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() + ":8:47: error: alias: the file's aliases expand to "
                                             "more than 1000000 nodes (a limit, see the "
                                             "README's \"Limits\")\n");
    // Ordinary aliases still work.
    EXPECT_NO_THROW(test::scene_desc("glint: 1\nmaterials:\n  a: &red {type: hall, color: [1, 0, "
                                     "0]}\n  b: *red\nshapes: [{type: sphere, material: b}]\n"));
}

TEST(SceneLimits, IncludeBombIsALimit) {
    // Each of 30 files includes the next twice: 2^30 reads, well under the depth limit of 32.
    const fs::path dir = test::hostile_dir("include-bomb");
    for (int i = 0; i < 30; ++i) {
        const std::string next = "f" + std::to_string(i + 1) + ".yaml";
        test::write_text(dir / ("f" + std::to_string(i) + ".yaml"),
                         i == 0 ? "glint: 1\ninclude: [" + next + ", " + next + "]\n"
                                : "include: [" + next + ", " + next + "]\n");
    }
    test::write_text(dir / "f30.yaml", "materials: {}\n");
    const fs::path file = dir / "f0.yaml";
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, (dir / "f28.yaml").string() + ":1:11: error: include \"" +
                                 (dir / "f29.yaml").string() +
                                 "\": the scene reads more than 1000 files through includes (a "
                                 "limit, see the README's \"Limits\")\n");
}

TEST(SceneLimits, IncludeOfANonSceneFileDoesNotEchoIt) {
    const fs::path dir = test::hostile_dir("passwd");
    test::write_text(dir / "secret.txt", "root:x:0:0:secret-content:/root:/bin/bash\n");
    const fs::path file = dir / "scene.yaml";
    test::write_text(file, "glint: 1\ninclude: secret.txt\n");
    test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() + ":2:10: error: included file \"secret.txt\": expected "
                                             "a map of scene sections, got text\n");
    // As the scene file itself, too.
    r = test::run_glint("check '" + (dir / "secret.txt").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find("secret-content"), std::string::npos) << r.stderr_text;
}

TEST(SceneLimits, IncludeSymlinkLoopIsASceneError) {
    // std::filesystem threw out of the loader: "internal: filesystem error" (exit 1).
    const fs::path dir = test::hostile_dir("symlink-loop");
    fs::create_symlink("loop_b.yaml", dir / "loop_a.yaml");
    fs::create_symlink("loop_a.yaml", dir / "loop_b.yaml");
    const fs::path file = dir / "scene.yaml";
    test::write_text(file, "glint: 1\ninclude: loop_a.yaml\n");
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() + ":2:10: error: included file \"" +
                                 (dir / "loop_a.yaml").string() +
                                 "\": cannot be resolved (Too many levels of symbolic links)\n");
}
