// Meshes through the fast reader (src/scene/fast_lists.h, issue 17): lists of number tuples
// under vertices, normals, uvs, triangles and faces are packed, not made into a node per number.
// The same text read by yaml-cpp alone (an empty FastLists) must give the same mesh, the same
// place for every number and tuple, and the same messages; what the fast reader declines (a
// non-number, "1.5" as an index, tuples of mixed lengths) is yaml-cpp's, with its usual errors.
#include "both_readers.h"
#include "glint/scene/ir_yaml.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

using namespace glint;

namespace {

const std::string k_head = "glint: 1\n"
                           "camera: {position: [0, 0, 4], look_at: [0, 0, 0], fov: 40}\n"
                           "shapes:\n"; // the mesh starts on line 4

using test::both_errors;
using test::col;
using test::errors_of;
using test::key_of;
using test::mesh_text;
using test::outcome;
using test::read;

const std::string k_mesh = "  - type: mesh\n"
                           "    vertices: [[-1, -1, 0], [ 1, -1, 0.25],\n"
                           "               [1, 1, +0.5], [-1, 1, 1e-3]]\n"
                           "    triangles: [[0, 1, 2],\n"
                           "      [0, 2, 3]]\n"
                           "    normals: [[0, 0, 1], [0, 0.6, 0.8], [0, 0, 2], [1, 0, 0]]\n"
                           "    uvs: [[0, 0], [1, 0],\n"
                           "          [1, 1], [0, 1]]\n";

TEST(MeshFastList, BothReadersGiveTheSameMesh) {
    const ir::NodePtr fast = read(k_head + k_mesh, true);
    const ir::NodePtr slow = read(k_head + k_mesh, false);
    for (const char* key : {"vertices", "triangles", "normals", "uvs"}) {
        EXPECT_TRUE(is_fast_list(key_of(*fast, key))) << key;
        EXPECT_FALSE(is_fast_list(key_of(*slow, key))) << key;
    }
    const SceneDesc a = validate_scene(*fast, test::builtin_registry());
    const SceneDesc b = validate_scene(*slow, test::builtin_registry());
    ASSERT_EQ(a.shapes.size(), 1u);
    ASSERT_EQ(b.shapes.size(), 1u);
    const ShapeDesc &s = a.shapes[0], &t = b.shapes[0];
    EXPECT_EQ(s.vertices, t.vertices);
    EXPECT_EQ(s.indices, t.indices);
    EXPECT_EQ(s.normals, t.normals);
    EXPECT_EQ(s.uvs, t.uvs);
    EXPECT_EQ(s.vertices.at(2), Vec3d(1, 1, 0.5));
    EXPECT_EQ(s.vertices.at(3), Vec3d(-1, 1, 1e-3));
    EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(s.uvs, (std::vector<double>{0, 0, 1, 0, 1, 1, 0, 1}));
}

TEST(MeshFastList, FacesReadByBothReadersGiveTheSameTriangles) {
    const std::string yaml = k_head + "  - type: mesh\n"
                                      "    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],\n"
                                      "               [2, 0, 0], [2, 1, 0]]\n"
                                      "    faces: [[0, 1, 2, 3], [1, 4, 5, 2]]\n";
    const ir::NodePtr fast = read(yaml, true);
    EXPECT_TRUE(is_fast_list(key_of(*fast, "faces")));
    EXPECT_EQ(fast_list_arity(key_of(*fast, "faces")), 4u);
    const SceneDesc a = validate_scene(*fast, test::builtin_registry());
    const SceneDesc b = validate_scene(*read(yaml, false), test::builtin_registry());
    EXPECT_EQ(a.shapes.at(0).indices, b.shapes.at(0).indices);
    EXPECT_EQ(a.shapes.at(0).indices.size(), 12u); // two quads, two triangles each
}

TEST(MeshFastList, EveryNumberAndTupleKeepsItsPlace) {
    // Materialised, the packed list is the list yaml-cpp builds: the same kinds, texts (the
    // numbers here are written in their shortest form) and file:line:col for every node.
    const std::string line5 = "      [ 0,  1,\t0 ]], triangles: [[0, 1, 2]], uvs: [";
    const std::string yaml = k_head + "  - {type: mesh, vertices: [[0, 0, 0], [1, 0.5, 0],\n" +
                             line5 + "\n   [0, 0], [1, 0], [0, 1] ] }\n";
    const ir::NodePtr fast = read(yaml, true);
    const ir::NodePtr slow = read(yaml, false);
    for (const char* key : {"vertices", "triangles", "uvs"}) {
        ir::Node packed = key_of(*fast, key);
        ASSERT_TRUE(is_fast_list(packed)) << key;
        materialise_fast_list(packed);
        const ir::Node& want = key_of(*slow, key);
        EXPECT_EQ(packed.loc.to_string(), want.loc.to_string()) << key;
        ASSERT_EQ(packed.items.size(), want.items.size()) << key;
        for (std::size_t i = 0; i < want.items.size(); ++i) {
            const ir::Node &p = *packed.items[i], &w = *want.items[i];
            EXPECT_EQ(p.loc.to_string(), w.loc.to_string()) << key << "[" << i << "]";
            ASSERT_EQ(p.items.size(), w.items.size());
            for (std::size_t j = 0; j < w.items.size(); ++j) {
                EXPECT_EQ(p.items[j]->scalar, w.items[j]->scalar);
                EXPECT_EQ(p.items[j]->loc.to_string(), w.items[j]->loc.to_string())
                    << key << "[" << i << "][" << j << "]";
            }
        }
    }
    // And the map's other keys, after the lists on their lines, keep the file's columns.
    const ir::Node& shape = *fast->find("shapes")->value->items.at(0);
    EXPECT_EQ(shape.find("triangles")->key_loc.to_string(),
              "test.yaml:5:" + col(line5, "triangles"));
    EXPECT_EQ(shape.find("uvs")->key_loc.to_string(), "test.yaml:5:" + col(line5, "uvs"));
}

TEST(MeshFastList, IndexOutOfRangeIsReportedAtTheNumber) {
    const std::string line6 = "      [2, 1, 7], [0, 2, 100000000000000]]";
    const std::string yaml = k_head +
                             "  - type: mesh\n"
                             "    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                             "    triangles: [[0, 1, 2],\n" +
                             line6 + "\n";
    EXPECT_TRUE(is_fast_list(key_of(*read(yaml, true), "triangles")));
    EXPECT_EQ(both_errors(yaml),
              (std::vector<std::string>{
                  "test.yaml:7:" + col(line6, "7") +
                      ": error: shapes[0] key \"triangles\"[1]: vertex index out of range "
                      "(expected an integer in [0, 3), got 7)",
                  "test.yaml:7:" + col(line6, "1000") +
                      ": error: shapes[0] key \"triangles\"[2]: vertex index out of range "
                      "(expected an integer in [0, 3), got 100000000000000)"}));
}

TEST(MeshFastList, FaceIndexOutOfRangeIsReportedAtTheNumber) {
    const std::string line6 = "    faces: [[0, 1, 2, 3], [3, 2, 9, 0]]";
    const std::string yaml = k_head +
                             "  - type: mesh\n"
                             "    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n" +
                             line6 + "\n";
    EXPECT_TRUE(is_fast_list(key_of(*read(yaml, true), "faces")));
    EXPECT_EQ(both_errors(yaml),
              (std::vector<std::string>{
                  "test.yaml:6:" + col(line6, "9") +
                  ": error: shapes[0] key \"faces\"[1]: vertex index out of range (expected "
                  "an integer in [0, 4), got 9)"}));
}

TEST(MeshFastList, IndicesThatAreNotPlainIntegersAreYamlCppsWithTheSameMessages) {
    // 1.5, 1e20, -1 and 01 are not taken by the fast reader (an index's message quotes its
    // text); the list is yaml-cpp's, and the messages are the ones it always gave.
    for (const std::string bad : {"1.5", "1e20", "-1", "01", "x"}) {
        const std::string line6 = "    triangles: [[0, 1, 2], [2, " + bad + ", 0]]";
        const std::string yaml = k_head +
                                 "  - type: mesh\n"
                                 "    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n" +
                                 line6 + "\n";
        EXPECT_FALSE(is_fast_list(key_of(*read(yaml, true), "triangles"))) << bad;
        const std::string problem =
            bad == "x" ? "not a number (expected a finite number, got \"x\")"
            : bad == "01"
                ? "" // 1 is in range: no error
                : "vertex index out of range (expected an integer in [0, 3), got " + bad + ")";
        const auto errors = both_errors(yaml);
        if (problem.empty()) {
            EXPECT_EQ(errors, std::vector<std::string>{"(no error)"});
            continue;
        }
        EXPECT_EQ(errors,
                  (std::vector<std::string>{"test.yaml:6:" + col(line6, bad, 20) +
                                            ": error: shapes[0] key \"triangles\"[1]: " + problem}))
            << bad;
    }
}

TEST(MeshFastList, NonNumbersAreYamlCppsAtTheirPlace) {
    const std::string line5 = "    vertices: [[0, 0, 0], [1, .nan, 0],";
    const std::string line6 = "      [0, 1, 0]]";
    const std::string line8 = "    uvs: [[0, 0], [1, 0], [0, \"1\"]]";
    const std::string yaml = k_head + "  - type: mesh\n" + line5 + "\n" + line6 +
                             "\n"
                             "    triangles: [[0, 1, 2]]\n" +
                             line8 + "\n";
    const ir::NodePtr fast = read(yaml, true);
    EXPECT_FALSE(is_fast_list(key_of(*fast, "vertices")));
    EXPECT_TRUE(is_fast_list(key_of(*fast, "triangles")));
    EXPECT_FALSE(is_fast_list(key_of(*fast, "uvs")));
    EXPECT_EQ(both_errors(yaml),
              (std::vector<std::string>{"test.yaml:5:" + col(line5, ".nan") +
                                        ": error: shapes[0] key \"vertices\"[1][1]: not a number "
                                        "(expected a finite number, got \".nan\")"}));
    // With the vertices right, the uv's quoted number is reported.
    std::string fixed = yaml;
    fixed.replace(fixed.find(".nan"), 4, "0.5 ");
    EXPECT_EQ(both_errors(fixed),
              (std::vector<std::string>{"test.yaml:8:" + col(line8, "\"1\"") +
                                        ": error: shapes[0] key \"uvs\"[2][1]: not a number "
                                        "(expected a finite number, got \"1\")"}));
}

TEST(MeshFastList, TuplesOfTheWrongLengthAreReportedAtTheirBracket) {
    // Tuples of one length are packed even when it is the wrong one: every tuple is reported.
    const std::string line5 = "    vertices: [[0, 0], [1, 0], [0, 1]]";
    const std::string yaml = k_head + "  - type: mesh\n" + line5 +
                             "\n"
                             "    triangles: [[0, 1, 2]]\n";
    EXPECT_TRUE(is_fast_list(key_of(*read(yaml, true), "vertices")));
    std::vector<std::string> want;
    for (int i = 0; i < 3; ++i)
        want.push_back("test.yaml:5:" + col(line5, "[", 15 + 8 * i) +
                       ": error: shapes[0] key \"vertices\"[" + std::to_string(i) +
                       "]: not a vector (expected a list of 3 numbers, got a list of 2)");
    EXPECT_EQ(both_errors(yaml), want);

    // Mixed lengths are yaml-cpp's; the odd one out is reported.
    const std::string line6 = "    triangles: [[0, 1, 2], [0, 1], [2, 1, 0]]";
    const std::string uvs = "    uvs: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]";
    const std::string mixed = k_head +
                              "  - type: mesh\n"
                              "    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n" +
                              line6 + "\n" + uvs + "\n";
    const ir::NodePtr fast = read(mixed, true);
    EXPECT_FALSE(is_fast_list(key_of(*fast, "triangles")));
    EXPECT_TRUE(is_fast_list(key_of(*fast, "uvs")));
    std::vector<std::string> mixed_want = {
        "test.yaml:6:" + col(line6, "[0, 1]") +
        ": error: shapes[0] key \"triangles\"[1]: not a triangle (expected 3 vertex indices, got "
        "a list of 2)"};
    for (int i = 0; i < 3; ++i)
        mixed_want.push_back("test.yaml:7:" + col(uvs, "[", 10 + 11 * i) +
                             ": error: shapes[0] key \"uvs\"[" + std::to_string(i) +
                             "]: not a uv pair (expected a list of 2 numbers [u, v], got a list "
                             "of 3)");
    EXPECT_EQ(both_errors(mixed), mixed_want);
}

TEST(MeshFastList, RangeProblemsOfPackedNumbersAreReportedInPlace) {
    const std::string line5 = "    vertices: [[0, 0, 0], [1, 0, 2e15], [0, 1, 0]]";
    const std::string line7 = "    normals: [[0, 0, 1], [0, 0, 0], [0, 0, 1]]";
    const std::string line8 = "    uvs: [[0, 0], [1, -3e15], [0, 1]]";
    const std::string yaml = k_head + "  - type: mesh\n" + line5 +
                             "\n"
                             "    triangles: [[0, 1, 2]]\n" +
                             line7 + "\n" + line8 + "\n";
    const ir::NodePtr fast = read(yaml, true);
    for (const char* key : {"vertices", "triangles", "normals", "uvs"})
        EXPECT_TRUE(is_fast_list(key_of(*fast, key))) << key;
    EXPECT_EQ(both_errors(yaml),
              (std::vector<std::string>{"test.yaml:5:" + col(line5, "[1,") +
                                        ": error: shapes[0] key \"vertices\"[1]: out of range "
                                        "(expected coordinates within +-1e+15)"}));
    std::string fixed = yaml;
    fixed.replace(fixed.find("2e15"), 4, "0.25");
    EXPECT_EQ(both_errors(fixed),
              (std::vector<std::string>{
                  "test.yaml:7:" + col(line7, "[0, 0, 0]") +
                      ": error: shapes[0] key \"normals\"[1]: zero vector (expected a direction)",
                  "test.yaml:8:" + col(line8, "-3e15") +
                      ": error: shapes[0] key \"uvs\"[1][1]: out of range (expected a number "
                      "within +-1e+15, got -3e+15)"}));
}

TEST(MeshFastList, KeysAfterAListOnItsLastLineKeepTheirColumns) {
    const std::string line4 = "  - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "
                              "triangles: [[0, 1, 3]], material: nope}";
    EXPECT_EQ(both_errors(k_head + line4 + "\n"),
              (std::vector<std::string>{
                  "test.yaml:4:" + col(line4, "nope") +
                      ": error: shapes[0] key \"material\": unknown material \"nope\" (expected "
                      "one of: <none defined>)",
                  "test.yaml:4:" + col(line4, "3]") +
                      ": error: shapes[0] key \"triangles\"[0]: vertex index out of range "
                      "(expected an integer in [0, 3), got 3)"}));
}

TEST(MeshFastList, LinesAfterListsOverSeveralLinesKeepTheirNumbers) {
    // The cut lists' newlines are cut too: every later mark is mapped back to the file's line,
    // on a list's last line and on the lines after it, as yaml-cpp alone places them.
    const std::string line7 = "      [2, 1, 5]], material: nope}";
    const std::string line11 = "    triangles: [[0, 1, 2], [0, 1, 3]]";
    const std::string yaml = k_head +
                             "  - {type: mesh, vertices: [[0, 0, 0],\n"
                             "      [1, 0, 0],\n"
                             "      [0, 1, 0]], triangles: [[0, 1, 2],\n" +
                             line7 +
                             "\n"
                             "  - type: mesh\n"
                             "    vertices: [[0, 0, 0], [1, 0, 0],\n"
                             "      [0, 1, 0]]\n" +
                             line11 +
                             "\n"
                             "    bad: 1\n";
    const ir::NodePtr fast = read(yaml, true);
    for (std::size_t shape : {0u, 1u})
        for (const char* key : {"vertices", "triangles"})
            EXPECT_TRUE(is_fast_list(key_of(*fast, key, shape))) << shape << key;
    const auto errors = both_errors(yaml);
    ASSERT_EQ(errors.size(), 4u);
    EXPECT_EQ(errors[0], "test.yaml:7:" + col(line7, "nope") +
                             ": error: shapes[0] key \"material\": unknown material \"nope\" "
                             "(expected one of: <none defined>)");
    EXPECT_EQ(errors[1], "test.yaml:7:" + col(line7, "5") +
                             ": error: shapes[0] key \"triangles\"[1]: vertex index out of range "
                             "(expected an integer in [0, 3), got 5)");
    EXPECT_EQ(errors[2], "test.yaml:11:" + col(line11, "3]") +
                             ": error: shapes[1] key \"triangles\"[1]: vertex index out of range "
                             "(expected an integer in [0, 3), got 3)");
    EXPECT_EQ(errors[3].substr(0, 42), "test.yaml:12:5: error: shapes[1] key \"bad\"");
}

TEST(MeshFastList, RandomMeshTextsGiveTheSameResultBothWays) {
    // Meshes of random tuples (bad numbers, odd lengths, line breaks) with random bytes of YAML
    // syntax inserted: read with the fast lists and by yaml-cpp alone, every one gives the same
    // meshes, bit for bit, or the same messages. A fixed seed: the same texts on every run.
    std::mt19937 rng(17);
    const std::vector<std::string> numbers = {"0",
                                              "1",
                                              "2",
                                              "3",
                                              "1.5",
                                              "-1",
                                              "1e20",
                                              "01",
                                              ".nan",
                                              "x",
                                              "\"1\"",
                                              "99",
                                              "100000000000000",
                                              "+2",
                                              "1e-3",
                                              "0.0",
                                              "2e15",
                                              "1.0",
                                              "inf",
                                              "0x1",
                                              "00",
                                              "7",
                                              "-0.25"};
    const std::vector<std::string> junk = {",", "[",   "]",  "\n", "\n      ", " # c\n", "\t",
                                           " ", ", ]", "[]", "{",  "}",        ": ",     "- "};
    auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
    auto number = [&] { return rng() % 16 == 0 ? pick(numbers) : std::to_string(rng() % 4); };
    auto tuple = [&](int length) {
        std::string s = "[";
        for (int i = 0; i < length; ++i)
            s += (i ? (rng() % 5 == 0 ? ",\n  " : ", ") : "") + number();
        return s + "]";
    };
    auto list = [&](int length, int n) { // n tuples
        std::string s = "[";
        for (int i = 0; i < n; ++i)
            s += (i ? (rng() % 3 == 0 ? ",\n      " : ", ") : "") +
                 tuple(rng() % 12 == 0 ? length + 1 - static_cast<int>(rng() % 3) : length);
        return s + "]";
    };
    int packed_texts = 0, valid = 0;
    for (int c = 0; c < 1500; ++c) {
        const int vertices = 4 + static_cast<int>(rng() % 5);
        auto per_vertex = [&] { return rng() % 12 == 0 ? vertices + 1 : vertices; };
        const std::string indices = rng() % 3 == 0 ? "faces" : "triangles";
        const int arity = indices == "faces" ? 3 + static_cast<int>(rng() % 2) : 3;
        std::string yaml = k_head;
        if (rng() % 2) {
            yaml += "  - {type: mesh, vertices: " + list(3, vertices) + ", " + indices + ": " +
                    list(arity, 1 + static_cast<int>(rng() % 5)) +
                    (rng() % 2 ? ", uvs: " + list(2, per_vertex()) : "") +
                    (rng() % 2 ? ", normals: " + list(3, per_vertex()) : "") +
                    (rng() % 2 ? ", bad: 1" : "") + "}\n";
        } else {
            yaml += "  - type: mesh\n    vertices: " + list(3, vertices) + "\n    " + indices +
                    ": " + list(arity, 1 + static_cast<int>(rng() % 5)) + "\n";
            if (rng() % 2)
                yaml += "    uvs: " + list(2, per_vertex()) + (rng() % 2 ? "  # c" : "") + "\n";
            if (rng() % 2) yaml += "    normals: " + list(3, per_vertex()) + "\n";
        }
        if (rng() % 4 == 0)
            yaml +=
                "  - {type: polygon, vertices: " + list(3, 3 + static_cast<int>(rng() % 3)) + "}\n";
        for (int i = rng() % 3 == 0 ? 1 + static_cast<int>(rng() % 2) : 0; i > 0; --i)
            yaml.insert(rng() % yaml.size(), pick(junk));
        bool packed = false;
        const std::string fast = outcome(yaml, true, &packed);
        EXPECT_EQ(fast, outcome(yaml, false)) << yaml;
        packed_texts += packed;
        valid += fast.find("error") == std::string::npos && fast != "syntax";
    }
    // The texts exercise both: many have packed lists, many are valid meshes.
    EXPECT_GT(packed_texts, 500) << packed_texts;
    EXPECT_GT(valid, 50) << valid;
}

TEST(MeshFastList, OverridesIndexIntoAPackedList) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("glint-meshfast-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto scene = dir / "mesh.yaml";
    std::ofstream(scene) << k_head + k_mesh;
    const SceneDesc desc =
        load_scene(scene.string(), {"shapes.0.vertices.3=[-2, 1, 0]", "shapes.0.triangles.1.2=1"},
                   test::builtin_registry());
    const ShapeDesc& s = desc.shapes.at(0);
    EXPECT_EQ(s.vertices,
              (std::vector<Vec3d>{{-1, -1, 0}, {1, -1, 0.25}, {1, 1, 0.5}, {-2, 1, 0}}));
    EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 1}));
    std::filesystem::remove_all(dir);
}

TEST(MeshFastList, WrittenYamlIsReadBackByTheFastReader) {
    // A mesh of 100 tuples (more than a flow line holds) from yaml-cpp's nodes, and the same
    // mesh packed: ir_to_yaml writes both as flow lists the fast reader takes, equal values.
    std::string vertices = "[", triangles = "[";
    for (int i = 0; i < 100; ++i) {
        vertices += (i ? ", " : "") + std::string("[") + std::to_string(i) + ", " +
                    std::to_string(i % 7) + ".25, 0]";
        triangles += (i ? ", " : "") + std::string("[") + std::to_string(i) + ", " +
                     std::to_string((i + 1) % 100) + ", " + std::to_string((i + 2) % 100) + "]";
    }
    const std::string yaml = k_head + "  - type: mesh\n    vertices: " + vertices +
                             "]\n    triangles: " + triangles + "]\n";
    const SceneDesc want = validate_scene(*read(yaml, false), test::builtin_registry());
    for (bool fast : {false, true}) {
        const std::string written = ir_to_yaml(*read(yaml, fast));
        const ir::NodePtr again = read(written, true);
        EXPECT_TRUE(is_fast_list(key_of(*again, "vertices"))) << written;
        EXPECT_TRUE(is_fast_list(key_of(*again, "triangles")));
        const SceneDesc got = validate_scene(*again, test::builtin_registry());
        EXPECT_EQ(got.shapes.at(0).vertices, want.shapes.at(0).vertices);
        EXPECT_EQ(got.shapes.at(0).indices, want.shapes.at(0).indices);
    }
}

} // namespace
