// Hostile glTF files (issue 17): a .glb whose image bufferView runs past its buffer (a heap
// overflow inside tinygltf 2.7), node chains and JSON nested past the stack, node DAGs whose
// paths multiply, a Draco bitstream whose counts libdraco would loop over. Each ends in a
// JSON-path error (README "Limits"), exit 2, nothing written.
#include "hostile_input.h"

using namespace glint;
namespace fs = std::filesystem;

TEST(GltfHostile, GlbImageBufferViewPastItsBufferIsAnErrorNotARead) {
    // The image's bufferView claims 256 MiB of a 100-byte buffer: tinygltf 2.7 handed that range
    // to the image callback unchecked (a heap overflow of a length the file chose).
    const fs::path dir = test::hostile_dir("image-view");
    test::GltfBuilder b = test::quad_model();
    const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const int view = b.add_view(png_magic, sizeof png_magic);
    b.model.bufferViews[static_cast<std::size_t>(view)].byteLength = std::size_t(1) << 28;
    tinygltf::Image image;
    image.bufferView = view;
    image.mimeType = "image/png";
    b.model.images.push_back(image);
    const std::string file = (dir / "image_view.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{file + ": error: /bufferViews/3: bytes [108, 268435564) "
                                               "lie outside buffer 0, which has 116 bytes"}));

    const fs::path out = dir / "out.exr";
    const test::Cli r = test::run_glint("render '" + file + "' -o '" + out.string() + "' -q");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, o.diagnostics[0] + "\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST(GltfHostile, DeepGltfNodeHierarchyIsALimit) {
    // A chain of 50000 nodes overflowed the stack of the recursive walk; 256 levels is the limit.
    const fs::path dir = test::hostile_dir("node-depth");
    test::GltfBuilder b = test::quad_model();
    for (int i = 0; i < 50000; ++i) {
        tinygltf::Node n;
        n.children = {static_cast<int>(b.model.nodes.size()) - 1};
        b.model.nodes.push_back(n);
    }
    b.model.scenes[0].nodes = {static_cast<int>(b.model.nodes.size()) - 1};
    const std::string file = (dir / "deep.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    ASSERT_EQ(o.diagnostics.size(), 1u);
    EXPECT_EQ(o.diagnostics[0], file + ": error: /nodes/49745/children/0: node 49744: the node "
                                       "hierarchy is deeper than 256 levels (a limit, see the "
                                       "README's \"Limits\")");
    // 256 levels load.
    test::GltfBuilder ok = test::quad_model();
    for (int i = 0; i < 255; ++i) {
        tinygltf::Node n;
        n.children = {static_cast<int>(ok.model.nodes.size()) - 1};
        ok.model.nodes.push_back(n);
    }
    ok.model.scenes[0].nodes = {static_cast<int>(ok.model.nodes.size()) - 1};
    const std::string ok_file = (dir / "deep_ok.glb").string();
    ASSERT_TRUE(ok.write(ok_file, false, true));
    EXPECT_FALSE(test::load_through_commit(ok_file).threw);
}

TEST(GltfHostile, DeeplyNestedGltfJsonIsALimit) {
    // 100000 nested arrays in `extras`: tinygltf converts them recursively (stack overflow).
    const fs::path dir = test::hostile_dir("json-depth");
    test::GltfBuilder b = test::quad_model();
    const std::string good = (dir / "good.gltf").string();
    ASSERT_TRUE(b.write(good, true, false));
    std::ifstream in(good);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t brace = text.find('{');
    ASSERT_NE(brace, std::string::npos);
    text.insert(brace + 1,
                "\"extras\": " + std::string(100000, '[') + std::string(100000, ']') + ",");
    const std::string file = (dir / "nested.gltf").string();
    test::write_text(file, text);
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{file + ": error: JSON arrays and objects nested deeper "
                                               "than 256 levels (a limit, see the README's "
                                               "\"Limits\")"}));
}

// tinygltf's parse cannot be stopped and costs about 200 bytes an element: 20 M numbers in a
// 40 MB file took 17 s and 3.9 GB. A file past the limit is refused before the parse; one just
// under it loads.
TEST(GltfHostile, GltfJsonOfTooManyElementsIsALimit) {
    const fs::path dir = test::hostile_dir("json-elements");
    test::GltfBuilder b = test::quad_model();
    const std::string good = (dir / "good.gltf").string();
    ASSERT_TRUE(b.write(good, true, false));
    std::ifstream in(good);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t brace = text.find('{');
    ASSERT_NE(brace, std::string::npos);
    // The file's own elements (each a comma or an opening bracket) are fewer than its bytes.
    ASSERT_LT(text.size(), 2000u);
    // "extras": [0, 0, ..., 0], adds its bracket, n - 1 commas and the comma after it: n + 1.
    const auto with_extras = [&](long long n) {
        std::string list = "[0";
        list.reserve(static_cast<std::size_t>(2 * n + 2));
        for (long long i = 1; i < n; ++i) list += ",0";
        std::string t = text;
        t.insert(brace + 1, "\"extras\": " + list + "],");
        return t;
    };
    const std::string over = (dir / "over.gltf").string();
    test::write_text(over, with_extras(5'000'000)); // its n + 1 alone pass the limit
    const test::Outcome o = test::load_through_commit(over);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{over + ": error: JSON of more than 5000000 elements (a "
                                               "limit, see the README's \"Limits\")"}));
    const std::string ok = (dir / "ok.gltf").string();
    test::write_text(ok, with_extras(5'000'000 - 2000)); // with the file's own, still under it
    EXPECT_FALSE(test::load_through_commit(ok).threw);
}

TEST(GltfHostile, GltfNodeDagWhosePathsMultiplyIsALimit) {
    // Node i has node i+1 twice as its children: 2^40 paths to the mesh at the bottom.
    const fs::path dir = test::hostile_dir("dag");
    test::GltfBuilder b = test::quad_model(); // node 0 holds the mesh
    for (int i = 0; i < 40; ++i) {
        tinygltf::Node n;
        const int below = static_cast<int>(b.model.nodes.size()) - 1;
        n.children = {below, below};
        b.model.nodes.push_back(n);
    }
    b.model.scenes[0].nodes = {static_cast<int>(b.model.nodes.size()) - 1};
    const std::string file = (dir / "dag.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    ASSERT_EQ(o.diagnostics.size(), 1u);
    EXPECT_EQ(o.diagnostics[0].rfind(file + ": error: /nodes/", 0), 0u) << o.diagnostics[0];
    EXPECT_NE(o.diagnostics[0].find(": the nodes are placed along more than 1000000 paths from "
                                    "the scene's roots (a node with several parents is placed "
                                    "once per path; a limit, see the README's \"Limits\")"),
              std::string::npos)
        << o.diagnostics[0];
}

TEST(GltfHostile, DracoTexCoordOrientationCountIsCheckedBeforeLibdracoLoopsOverIt) {
    // tests/fuzz/regressions/gltf/draco-slow-11s.glb: tests/data/gltf/draco_sphere.glb whose
    // Draco bitstream from byte 1004 on was overwritten by JSON text by the fuzzer. The texture
    // coordinates' orientation count (an int32 at byte 1054) became "hand" = 1684955496 for 115
    // values; libdraco 1.5.5 allocated 210 MB and decoded that many bits (10-12 s in glint
    // check) before failing. At most one orientation per value is used (Draco bitstream
    // specification, "TexCoords Prediction Decoder"); the sample itself has 113.
    const std::string file = (fs::path(GLINT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" /
                              "gltf" / "draco-slow-11s.glb")
                                 .string();
    const std::string error =
        file + ": error: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: "
               "bufferView 0: Draco attribute 3 (texture coordinates) claims 1684955496 "
               "predicted orientations (expected at most 115, one per value)";
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics, (std::vector<std::string>{error}));

    const test::Cli r = test::run_glint("check '" + file + "' -q");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, error + "\n");
}

TEST(GltfHostile, DracoDeprecatedTexCoordOrientationCountIsCheckedToo) {
    // Hand-made from tests/data/gltf/draco_sphere.glb: its texture coordinates switched to
    // libdraco's deprecated scheme MESH_PREDICTION_TEX_COORDS_DEPRECATED (3, still decoded by
    // libdraco 1.5.5), whose orientation count is a varUI32 in bitstream 2.2, set to 2^32-1
    // (then the orientation bits' rANS header as before). libdraco took 33 s to reject it.
    const fs::path dir = test::hostile_dir("draco-deprecated-tex-coords");
    std::ifstream in(fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "gltf" / "draco_sphere.glb",
                     std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_EQ(bytes.size(), 2332u);
    // The Draco bufferView starts at byte 1052; the texture coordinates' prediction scheme byte is
    // at 1873 and their orientation count (I32 113 for the portable scheme) at 2106.
    ASSERT_EQ(static_cast<unsigned char>(bytes[1873]), 5u);
    ASSERT_EQ(bytes.substr(2106, 4), std::string("\x71\0\0\0", 4));
    bytes[1873] = 3;
    bytes.replace(2106, 9, "\xff\xff\xff\xff\x0f\x01\x02\xa1\x48", 9);
    const std::string file = (dir / "deprecated.glb").string();
    test::write_text(file, bytes);
    const std::string error =
        file + ": error: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: "
               "bufferView 0: Draco attribute 3 (texture coordinates) claims 4294967295 "
               "predicted orientations (expected at most 115, one per value)";
    const test::Outcome o = test::load_through_commit(file);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    EXPECT_EQ(o.diagnostics, (std::vector<std::string>{error}));
}
