// JSON scenes through the fast reader (src/scene/fast_lists.h, issue 17): lists under quoted
// keys ("vertices": [[...]], minified on one line or pretty-printed) are packed like the YAML
// ones, and every text is read both ways, with the fast lists and by yaml-cpp alone, and
// compared: the same meshes and spheres, the same file:line:col for every number and tuple,
// the same messages. A quoted "key" inside a string is either refused (after a backslash) or
// cut and then caught by parse_yaml_text, which reads the file again without fast lists.
#include "both_readers.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace glint;

namespace {

using test::any_packed;
using test::both_errors;
using test::col;
using test::key_of;
using test::mesh_text;
using test::outcome;
using test::read;

const std::string k_json_head =
    R"({"glint":1,"camera":{"position":[0,0,4],"look_at":[0,0,0],"fov":40},"shapes":[)";

// One minified mesh, then spheres, with the parts a test replaces named.
struct MinifiedParts {
    std::string vertices = "[[-1,-1,0],[1,-1,0.25],[1,1,0.5],[-1,1,1e-3]]";
    std::string triangles = "[[0,1,2],[0,2,3]]";
    std::string normals = "[[0,0,1],[0,0.6,0.8],[0,0,2],[1,0,0]]";
    std::string uvs = "[[0,0],[1,0],[1,1],[0,1]]";
    std::string radii = "[0.5,0.75]";

    std::string text() const {
        return k_json_head + R"({"type":"mesh","vertices":)" + vertices + R"(,"triangles":)" +
               triangles + R"(,"normals":)" + normals + R"(,"uvs":)" + uvs +
               R"(},{"type":"spheres","centers":[-1.5,0,0,1.5,0.25,-2],"radii":)" + radii + "}]}\n";
    }
};

// A packed list, materialised, is the list yaml-cpp built: the same numbers (its texts are the
// shortest that read back, "0.001" for "1e-3") and file:line:col for the list, every tuple and
// every number.
void expect_same_places(const ir::Node& fast_list, const ir::Node& want, const std::string& key) {
    ir::Node packed = fast_list;
    ASSERT_TRUE(is_fast_list(packed)) << key;
    materialise_fast_list(packed);
    EXPECT_EQ(packed.loc.to_string(), want.loc.to_string()) << key;
    ASSERT_EQ(packed.items.size(), want.items.size()) << key;
    for (std::size_t i = 0; i < want.items.size(); ++i) {
        const ir::Node &p = *packed.items[i], &w = *want.items[i];
        if (p.items.empty()) { // a flat list's number
            EXPECT_EQ(std::stod(p.scalar), std::stod(w.scalar)) << key << "[" << i << "]";
        }
        EXPECT_EQ(p.loc.to_string(), w.loc.to_string()) << key << "[" << i << "]";
        ASSERT_EQ(p.items.size(), w.items.size()) << key << "[" << i << "]";
        for (std::size_t j = 0; j < w.items.size(); ++j) {
            EXPECT_EQ(std::stod(p.items[j]->scalar), std::stod(w.items[j]->scalar))
                << key << "[" << i << "][" << j << "]";
            EXPECT_EQ(p.items[j]->loc.to_string(), w.items[j]->loc.to_string())
                << key << "[" << i << "][" << j << "]";
        }
    }
}

TEST(MeshFastListJson, MinifiedSceneOnOneLineIsPacked) {
    const std::string json = MinifiedParts{}.text();
    const ir::NodePtr fast = read(json, true, "test.json");
    const ir::NodePtr slow = read(json, false, "test.json");
    for (const char* key : {"vertices", "triangles", "normals", "uvs"}) {
        EXPECT_TRUE(is_fast_list(key_of(*fast, key))) << key;
        expect_same_places(key_of(*fast, key), key_of(*slow, key), key);
    }
    for (const char* key : {"centers", "radii"}) {
        EXPECT_TRUE(is_fast_list(key_of(*fast, key, 1))) << key;
        expect_same_places(key_of(*fast, key, 1), key_of(*slow, key, 1), key);
    }
    EXPECT_FALSE(any_packed(*slow));
    // The packed numbers themselves, and where the file has them.
    const ir::Node& vertices = key_of(*fast, "vertices");
    EXPECT_EQ(fast_list_arity(vertices), 3u);
    EXPECT_EQ(fast_list_size(vertices), 4u);
    EXPECT_EQ(fast_list_value(vertices, 5), 0.25);
    EXPECT_EQ(fast_list_value(vertices, 11), 1e-3);
    EXPECT_EQ(fast_list_loc(vertices, 5).to_string(), "test.json:1:" + col(json, "0.25"));
    EXPECT_EQ(fast_tuple_loc(vertices, 3).to_string(), "test.json:1:" + col(json, "[-1,1,1e-3]"));
    const ir::Node& radii = key_of(*fast, "radii", 1);
    EXPECT_EQ(fast_list_arity(radii), 0u);
    EXPECT_EQ(fast_list_value(radii, 1), 0.75);
    EXPECT_EQ(fast_list_loc(radii, 1).to_string(), "test.json:1:" + col(json, "0.75"));

    const SceneDesc a = validate_scene(*fast, test::builtin_registry());
    ASSERT_EQ(a.shapes.size(), 2u);
    const ShapeDesc &mesh = a.shapes[0], &spheres = a.shapes[1];
    EXPECT_EQ(mesh.vertices,
              (std::vector<Vec3d>{{-1, -1, 0}, {1, -1, 0.25}, {1, 1, 0.5}, {-1, 1, 1e-3}}));
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(mesh.uvs, (std::vector<double>{0, 0, 1, 0, 1, 1, 0, 1}));
    EXPECT_EQ(mesh.normals.at(1), Vec3d(0, 0.6, 0.8));
    // A sphere array: centres in `vertices`, radii in `uvs` (glint/scene/sphere_array.h).
    EXPECT_EQ(spheres.vertices, (std::vector<Vec3d>{{-1.5, 0, 0}, {1.5, 0.25, -2}}));
    EXPECT_EQ(spheres.uvs, (std::vector<double>{0.5, 0.75}));
    EXPECT_EQ(mesh_text(*fast), mesh_text(*slow));
}

TEST(MeshFastListJson, PrettyPrintedListsKeepTheirLinesAndColumns) {
    // As Python's json.dumps(indent=2) writes it (a number a line), and one tuple a line.
    const std::vector<std::string> lines = {"{",
                                            "  \"glint\": 1,",
                                            "  \"camera\": {",
                                            "    \"position\": [0, 0, 4],",
                                            "    \"look_at\": [0, 0, 0],",
                                            "    \"fov\": 40",
                                            "  },",
                                            "  \"shapes\": [",
                                            "    {",
                                            "      \"type\": \"mesh\",",
                                            "      \"vertices\": [",
                                            "        [",
                                            "          -1,",
                                            "          -1,",
                                            "          0",
                                            "        ],",
                                            "        [1, -1, 0.25],",
                                            "        [1, 1, 0.5]",
                                            "      ],",
                                            "      \"triangles\" : [",
                                            "        [0, 1, 2],",
                                            "        [2, 1, 4]",
                                            "      ],",
                                            "      \"uvs\":\t[[0, 0], [1, 0], [1, 1]],",
                                            "      \"material\": \"nope\"",
                                            "    }",
                                            "  ]",
                                            "}"};
    std::string json;
    for (const std::string& line : lines) json += line + "\n";
    const ir::NodePtr fast = read(json, true, "test.json");
    const ir::NodePtr slow = read(json, false, "test.json");
    for (const char* key : {"vertices", "triangles", "uvs"})
        expect_same_places(key_of(*fast, key), key_of(*slow, key), key);
    EXPECT_EQ(fast_list_loc(key_of(*fast, "vertices"), 2).to_string(), "test.json:15:11");
    // The key after the lists keeps its line (the lists' newlines were cut) and column.
    const ir::Node& shape = *fast->find("shapes")->value->items.at(0);
    EXPECT_EQ(shape.find("material")->key_loc.to_string(), "test.json:25:7");
    EXPECT_EQ(both_errors(json, "test.json"),
              (std::vector<std::string>{
                  "test.json:25:19: error: shapes[0] key \"material\": unknown material \"nope\" "
                  "(expected one of: <none defined>)",
                  "test.json:22:" + col(lines[21], "4") +
                      ": error: shapes[0] key \"triangles\"[1]: vertex index out of range "
                      "(expected an integer in [0, 3), got 4)"}));
}

TEST(MeshFastListJson, BadNumbersAndIndicesAreReportedAtTheirPlaceBothWays) {
    // One line each: what the fast reader packs (an index out of range, a zero normal, a
    // negative radius) and what it leaves to yaml-cpp (a string, 1.5 as an index, tuples of
    // mixed lengths) give the same message at the same column either way.
    struct Case {
        std::string MinifiedParts::*part;
        std::string list, key, at, problem;
        bool packed;
        std::size_t shape = 0;
    };
    const std::vector<Case> cases = {
        {&MinifiedParts::vertices, R"([[-1,-1,0],[1,-1,"x"],[1,1,0.5],[-1,1,1e-3]])", "vertices",
         R"("x")", "[1][2]: not a number (expected a finite number, got \"x\")", false},
        {&MinifiedParts::triangles, "[[0,1,2],[0,2,7]]", "triangles", "7]",
         "[1]: vertex index out of range (expected an integer in [0, 4), got 7)", true},
        {&MinifiedParts::triangles, "[[0,1,2],[0,2,1.5]]", "triangles", "1.5",
         "[1]: vertex index out of range (expected an integer in [0, 4), got 1.5)", false},
        {&MinifiedParts::normals, "[[0,0,1],[0,0,0],[0,0,2],[1,0,0]]", "normals", "[0,0,0]",
         "[1]: zero vector (expected a direction)", true},
        {&MinifiedParts::uvs, "[[0,0],[1,0,0],[1,1],[0,1]]", "uvs", "[1,0,0]",
         "[1]: not a uv pair (expected a list of 2 numbers [u, v], got a list of 3)", false},
        {&MinifiedParts::radii, "[0.5,-1]", "radii", "-1",
         "[1]: sphere 1: radius -1 is negative (expected a number > 0 and <= 1e+15)", true, 1},
    };
    for (const Case& c : cases) {
        MinifiedParts parts;
        parts.*c.part = c.list;
        const std::string json = parts.text();
        EXPECT_EQ(is_fast_list(key_of(*read(json, true, "test.json"), c.key, c.shape)), c.packed)
            << c.list;
        // The list is the only one with the text `at` after its key.
        const std::size_t from = json.find("\"" + c.key + "\"");
        EXPECT_EQ(both_errors(json, "test.json"),
                  (std::vector<std::string>{"test.json:1:" + col(json, c.at, from) +
                                            ": error: shapes[" + std::to_string(c.shape) +
                                            "] key \"" + c.key + "\"" + c.problem}))
            << c.list;
    }
}

TEST(MeshFastListJson, AKeyInsideAJsonStringIsNotTaken) {
    // The string's "vertices" follows a backslash, not a key's place: the list in the string is
    // left alone and the mesh's own lists are packed.
    const std::string name = R"(\"vertices\": [1, 2])";
    const std::string json = R"({"glint":1,"camera":{"position":[0,0,4],"look_at":[0,0,0],)"
                             R"("fov":40},"materials":{")" +
                             name + R"(":{"type":"hall"}},"shapes":[{"type":"mesh","material":")" +
                             name +
                             R"(","vertices":[[0,0,0],[1,0,0],[0,1,0]],"triangles":[[0,1,2]]}]})";
    const ir::NodePtr fast = read(json, true, "test.json");
    EXPECT_TRUE(is_fast_list(key_of(*fast, "vertices")));
    EXPECT_TRUE(is_fast_list(key_of(*fast, "triangles")));
    EXPECT_EQ(key_of(*fast, "material").scalar, "\"vertices\": [1, 2]");
    const SceneDesc desc = validate_scene(*fast, test::builtin_registry());
    ASSERT_EQ(desc.materials.size(), 2u);
    EXPECT_EQ(desc.materials[1].name, "\"vertices\": [1, 2]");
    EXPECT_EQ(desc.shapes.at(0).material, 1u);
    EXPECT_EQ(mesh_text(*fast), mesh_text(*read(json, false, "test.json")));
    EXPECT_EQ(mesh_text(*fast), "0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0,"
                                "1,2,|");
}

TEST(MeshFastListJson, AQuotedKeyInsideASingleQuotedStringIsCaughtAndReadAgain) {
    // `"vertices": [1]` inside a single-quoted YAML string is in a quoted key's place (after
    // ", "), but a flat list is no vertices list the reader takes. `"vertices": [[1, 2, 3]]` is:
    // the reader cuts its numbers from the string, no node takes them, and parse_yaml_text reads
    // the text again by yaml-cpp alone: the strings as written, nothing packed.
    for (const std::string name : {"a, \"vertices\": [1]", "a, \"vertices\": [[1, 2, 3]]"}) {
        const std::string yaml = "glint: 1\n"
                                 "camera: {position: [0, 0, 4], look_at: [0, 0, 0], fov: 40}\n"
                                 "materials: {'" +
                                 name +
                                 "': {type: hall}}\n"
                                 "shapes:\n"
                                 "  - type: mesh\n"
                                 "    material: '" +
                                 name +
                                 "'\n"
                                 "    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                                 "    triangles: [[0, 1, 2]]\n";
        const bool taken = name.find("[[") != std::string::npos;
        FastLists lists;
        (void)take_fast_lists(yaml, lists);
        // The mesh's two lists, and those in the two strings when the reader takes them.
        EXPECT_EQ(lists.at.size(), taken ? 4u : 2u) << name;
        const ir::NodePtr fast = read(yaml, true);
        EXPECT_EQ(any_packed(*fast), !taken) << name;
        EXPECT_EQ(key_of(*fast, "material").scalar, name);
        const SceneDesc desc = validate_scene(*fast, test::builtin_registry());
        EXPECT_EQ(desc.materials.at(1).name, name);
        EXPECT_EQ(desc.shapes.at(0).material, 1u);
        EXPECT_EQ(mesh_text(*fast), mesh_text(*read(yaml, false)));
        EXPECT_EQ(mesh_text(*fast),
                  "0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0,1,2,|");
    }
}

TEST(MeshFastListJson, QuotedKeysInYamlArePackedToo) {
    // Double- and single-quoted keys at a line's start, after "- " and in a flow map; spaces
    // or a tab before the colon. Not a key: a quote with something else before the name, or a
    // name with something after it before the closing quote.
    const std::string yaml = "glint: 1\n"
                             "camera: {position: [0, 0, 4], look_at: [0, 0, 0], fov: 40}\n"
                             "shapes:\n"
                             "  - \"vertices\" : [[0, 0, 0], [1, 0, 0],\n"
                             "      [0, 1, 0]]\n"
                             "    'triangles'\t: [[0, 1, 2]]\n"
                             "    type: mesh\n"
                             "  - {'type': spheres, \"centers\": [0, 0, 0], 'radii': [0.5]}\n";
    const ir::NodePtr fast = read(yaml, true);
    const ir::NodePtr slow = read(yaml, false);
    expect_same_places(key_of(*fast, "vertices"), key_of(*slow, "vertices"), "vertices");
    expect_same_places(key_of(*fast, "triangles"), key_of(*slow, "triangles"), "triangles");
    expect_same_places(key_of(*fast, "centers", 1), key_of(*slow, "centers", 1), "centers");
    expect_same_places(key_of(*fast, "radii", 1), key_of(*slow, "radii", 1), "radii");
    EXPECT_EQ(mesh_text(*fast), mesh_text(*slow));
    EXPECT_EQ(mesh_text(*fast), "0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0x0p+0,0x0p+0,0x1p+0,0x0p+0,0,"
                                "1,2,|0x0p+0,0x0p+0,0x0p+0,0x1p-1,|");

    for (const std::string& key : {std::string("x\"vertices\""), std::string("\"vertices \""),
                                   std::string("\"vertices'"), std::string("\\\"vertices\\\"")}) {
        FastLists lists;
        (void)take_fast_lists("{" + key + ": [[0, 0, 0]]}\n", lists);
        EXPECT_TRUE(lists.at.empty()) << key;
    }
}

TEST(MeshFastListJson, RandomJsonTextsGiveTheSameResultBothWays) {
    // Minified or spaced JSON meshes and spheres of random tuples (bad numbers, odd lengths,
    // line breaks), with random bytes inserted: quotes, backslashes, quoted keys with lists the
    // reader takes (landing in a string, a key's place or nowhere sensible), JSON and YAML
    // syntax. Read with the fast lists and by yaml-cpp alone, every text gives the same meshes,
    // bit for bit, or the same messages. A fixed seed: the same texts on every run.
    std::mt19937 rng(1717);
    const std::vector<std::string> numbers = {"1.5",  "-1",   "1e20", "01",   "x",   "\"1\"", "99",
                                              "+2",   "1e-3", "0.0",  "2e15", "1.0", "-0.25", "7",
                                              "true", "null", "0x1",  "1E2",  "-0",  ".5"};
    const std::vector<std::string> junk = {"\"",
                                           "'",
                                           "\\",
                                           "\\\"",
                                           ",",
                                           "[",
                                           "]",
                                           "{",
                                           "}",
                                           ":",
                                           " ",
                                           "\n",
                                           "\t",
                                           "#",
                                           "\"vertices\":[[1,2,3]]",
                                           ", \"radii\": [1]",
                                           ",'uvs':[[0,0]]",
                                           "\"triangles\" : [[0, 1, 2]],",
                                           "\"x\"",
                                           "- "};
    auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
    auto number = [&] { return rng() % 16 == 0 ? pick(numbers) : std::to_string(rng() % 4); };
    bool spaced = false;
    auto sep = [&] { return spaced ? (rng() % 6 == 0 ? ",\n      " : ", ") : ","; };
    auto tuple = [&](int length) {
        std::string t = "[";
        for (int i = 0; i < length; ++i) t += (i ? sep() : "") + number();
        return t + "]";
    };
    auto list = [&](int length, int n) { // n tuples, or n numbers when length is 0
        std::string l = "[";
        for (int i = 0; i < n; ++i)
            l += (i ? sep() : "") +
                 (length == 0
                      ? number()
                      : tuple(rng() % 12 == 0 ? length + 1 - static_cast<int>(rng() % 3) : length));
        return l + "]";
    };
    int packed_texts = 0, valid = 0, read_again = 0;
    for (int c = 0; c < 1500; ++c) {
        spaced = rng() % 2 == 0;
        const std::string colon = spaced ? ": " : ":";
        auto key = [&](const std::string& k) {
            return (rng() % 8 == 0 ? "'" + k + "'" : "\"" + k + "\"") + colon;
        };
        const int vertices = 4 + static_cast<int>(rng() % 5);
        auto per_vertex = [&] { return rng() % 12 == 0 ? vertices + 1 : vertices; };
        const std::string indices = rng() % 3 == 0 ? "faces" : "triangles";
        const int arity = indices == "faces" ? 3 + static_cast<int>(rng() % 2) : 3;
        std::string json = "{" + key("glint") + "1," + key("camera") + "{" + key("position") +
                           "[0,0,4]," + key("look_at") + "[0,0,0]," + key("fov") + "40}," +
                           key("materials") + "{" + key("m") + "{" + key("type") + "\"hall\"}}," +
                           key("shapes") + "[{" + key("type") + "\"mesh\"," + key("material") +
                           "\"m\"," + key("vertices") + list(3, vertices) + "," + key(indices) +
                           list(arity, 1 + static_cast<int>(rng() % 5));
        if (rng() % 2) json += "," + key("uvs") + list(2, per_vertex());
        if (rng() % 2) json += "," + key("normals") + list(3, per_vertex());
        json += "}";
        if (rng() % 3 == 0)
            json += "," + std::string(spaced ? "\n  " : "") + "{" + key("type") + "\"spheres\"," +
                    key("centers") + list(0, 6) + "," + key("radii") + list(0, 2) + "}";
        json += "]}\n";
        for (int i = rng() % 2 == 0 ? 1 + static_cast<int>(rng() % 2) : 0; i > 0; --i)
            json.insert(rng() % json.size(), pick(junk));
        bool packed = false;
        const std::string fast = outcome(json, true, &packed);
        EXPECT_EQ(fast, outcome(json, false)) << json;
        packed_texts += packed;
        valid += fast.find("error") == std::string::npos && fast != "syntax";
        FastLists lists; // lists cut, yet none packed: the text was read again
        (void)take_fast_lists(json, lists);
        read_again += !lists.at.empty() && !packed && fast != "syntax";
    }
    // The texts exercise all three: many have packed lists, many are valid meshes, and some
    // (33 with this seed) are read as YAML with a list cut where no node took it (in a string,
    // say), and were read again.
    EXPECT_GT(packed_texts, 500) << packed_texts;
    EXPECT_GT(valid, 50) << valid;
    EXPECT_GT(read_again, 10) << read_again;
}

} // namespace
