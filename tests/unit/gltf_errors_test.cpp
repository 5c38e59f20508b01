// Golden error texts for bad glTF files: each is written by tinygltf's writer from a good model
// with one defect, loaded as a scene, and must fail with exactly these diagnostics (file and JSON
// path of the offending element) and kind; the CLI exits 2 (3 for missing files) and writes
// nothing.
#include "gltf_builder.h"
#include "test_scene.h"

#include "glint/io/gltf_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sys/wait.h>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
    const fs::path dir = test::gltf_temp_root() / "errors";
    fs::create_directories(dir);
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

// The good model: one quad (accessors 0 POSITION, 1 NORMAL, 2 indices) with one material.
test::GltfBuilder good_model() {
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx);
    const int m = b.add_material("Matte", {0.5, 0.5, 0.5, 1}, 0, 1);
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, {}, idx, m);
    b.add_node(node);
    return b;
}

struct Outcome {
    bool threw = false;
    ErrorKind kind = ErrorKind::render;
    std::vector<std::string> diagnostics;
};

Outcome load(const std::string& path) {
    Outcome o;
    try {
        (void)load_scene(path, {}, test::builtin_registry());
    } catch (const Error& e) {
        o.threw = true;
        o.kind = e.kind();
        for (const Diagnostic& d : e.diagnostics()) o.diagnostics.push_back(d.format());
    }
    return o;
}

struct Case {
    const char* name;
    const char* extension; // ".gltf" (data-URI buffers) or ".glb"
    std::function<void(test::GltfBuilder&)> defect;
    ErrorKind kind;
    std::vector<std::string> expected; // "{file}" is the written file's path
};

std::string expand(std::string s, const std::string& file) {
    for (std::size_t at = s.find("{file}"); at != std::string::npos; at = s.find("{file}", at))
        s.replace(at, 6, file);
    return s;
}

tinygltf::Primitive& primitive(test::GltfBuilder& b) {
    return b.model.meshes[0].primitives[0];
}

// EXT_mesh_gpu_instancing on node 0 with these attribute accessors.
void instancing(test::GltfBuilder& b, const std::map<std::string, int>& attributes) {
    std::map<std::string, tinygltf::Value> m;
    for (const auto& [name, accessor] : attributes) m[name] = tinygltf::Value(accessor);
    b.model.nodes[0].extensions["EXT_mesh_gpu_instancing"] =
        test::object_value({{"attributes", test::object_value(m)}});
    b.use_extension("EXT_mesh_gpu_instancing");
}

const std::vector<Case>& cases() {
    static const std::vector<Case> list = {
        {"attribute_accessor_missing",
         ".gltf",
         [](test::GltfBuilder& b) { primitive(b).attributes["POSITION"] = 7; },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/attributes/POSITION: accessor 7 does not exist "
          "(the file has 3)"}},
        {"indices_accessor_missing",
         ".gltf",
         [](test::GltfBuilder& b) { primitive(b).indices = 9; },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/indices: accessor 9 does not exist (the file "
          "has 3)"}},
        {"index_out_of_range",
         ".glb",
         [](test::GltfBuilder& b) {
             const std::uint16_t idx[3] = {0, 1, 9};
             const int view = b.add_view(idx, sizeof idx);
             primitive(b).indices = b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                   TINYGLTF_TYPE_SCALAR, 3);
         },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/indices: index 9 at element 2 of accessor 3 is "
          "out of range (the primitive has 4 vertices)"}},
        {"accessor_beyond_buffer_view",
         ".glb",
         [](test::GltfBuilder& b) { b.model.accessors[0].count = 5; },
         ErrorKind::scene,
         {"{file}: error: /accessors/0: needs bytes [0, 60) of bufferView 0, which has 48 "
          "bytes"}},
        {"buffer_view_beyond_buffer",
         ".glb",
         [](test::GltfBuilder& b) { b.model.bufferViews[1].byteOffset = 1000; },
         ErrorKind::scene,
         {"{file}: error: /bufferViews/1: bytes [1000, 1048) lie outside buffer 0, which has 108 "
          "bytes"}},
        {"nan_position",
         ".gltf",
         [](test::GltfBuilder& b) {
             const float nan = std::numeric_limits<float>::quiet_NaN();
             std::memcpy(b.model.buffers[0].data.data() + 12, &nan, 4);
         },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/attributes/POSITION: element 1 of accessor 0 is "
          "not a finite coordinate within +-1e+15 (nan, -1.000000, 0.000000)"}},
        {"unknown_root_node",
         ".gltf",
         [](test::GltfBuilder& b) { b.model.scenes[0].nodes.push_back(5); },
         ErrorKind::scene,
         {"{file}: error: /scenes/0/nodes/1: node 5 does not exist (the file has 1)"}},
        {"unknown_child_node",
         ".gltf",
         [](test::GltfBuilder& b) {
             b.model.nodes[0].children = {0, 4};
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/children/0: node 0 is its own ancestor (the node hierarchy "
          "must be a tree, §3.5.1)",
          "{file}: error: /nodes/0/children/1: node 4 does not exist (the file has 1)"}},
        {"unknown_material",
         ".glb",
         [](test::GltfBuilder& b) { primitive(b).material = 3; },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/material: material 3 does not exist (the file "
          "has 1)"}},
        {"unknown_mesh",
         ".glb",
         [](test::GltfBuilder& b) { b.model.nodes[0].mesh = 2; },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/mesh: mesh 2 does not exist (the file has 1)"}},
        {"required_extension",
         ".gltf",
         [](test::GltfBuilder& b) {
             b.model.extensionsRequired = {"KHR_texture_basisu"};
             b.use_extension("KHR_texture_basisu");
         },
         ErrorKind::scene,
         {"{file}: error: /extensionsRequired/0: extension \"KHR_texture_basisu\" is not "
          "supported"}},
        // A Draco file as exporters write it: accessors without bufferViews (the data is in
        // the primitive's extension), with KHR_mesh_quantization (which glint reads) also
        // required; its bufferView holds floats, not a Draco bitstream, which Draco says.
        {"draco",
         ".glb",
         [](test::GltfBuilder& b) {
             for (tinygltf::Accessor& a : b.model.accessors) a.bufferView = -1;
             primitive(b).extensions["KHR_draco_mesh_compression"] = test::object_value(
                 {{"bufferView", tinygltf::Value(0)},
                  {"attributes", test::object_value({{"POSITION", tinygltf::Value(0)},
                                                     {"NORMAL", tinygltf::Value(1)}})}});
             b.model.extensionsRequired = {"KHR_mesh_quantization", "KHR_draco_mesh_compression"};
             b.use_extension("KHR_draco_mesh_compression");
             b.use_extension("KHR_mesh_quantization");
         },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: "
          "bufferView 0: not a Draco bitstream (draco: Not a Draco file.)"}},
        // KHR_mesh_quantization: NORMAL as SHORT that is not normalized.
        {"quantized_normal_not_normalized",
         ".gltf",
         [](test::GltfBuilder& b) {
             b.model.accessors[1].componentType = TINYGLTF_COMPONENT_TYPE_SHORT;
             b.model.accessors[1].normalized = false;
             b.model.extensionsRequired = {"KHR_mesh_quantization"};
             b.use_extension("KHR_mesh_quantization");
         },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/attributes/NORMAL: accessor 1 has integer "
          "components that are not normalized (KHR_mesh_quantization)"}},
        // EXT_mesh_gpu_instancing: the README's attribute types, equal counts, finite values,
        // the placement limit (README "Limits").
        {"instancing_counts_differ",
         ".gltf",
         [](test::GltfBuilder& b) {
             const int t = b.add_floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, TINYGLTF_TYPE_VEC3, 3);
             const int s = b.add_floats({1, 1, 1, 2, 2, 2}, TINYGLTF_TYPE_VEC3, 3);
             instancing(b, {{"TRANSLATION", t}, {"SCALE", s}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/SCALE: "
          "accessor 4 has 2 elements, TRANSLATION has 3 (all attributes of a node must have the "
          "same count)"}},
        {"instancing_wrong_types",
         ".glb",
         [](test::GltfBuilder& b) {
             const int t = b.add_floats({0, 0, 0, 1, 1, 0, 0, 1}, TINYGLTF_TYPE_VEC4, 4);
             const std::uint8_t q[8] = {0, 0, 0, 255, 0, 0, 0, 255};
             const int r =
                 b.add_accessor(b.add_view(q, sizeof q), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                TINYGLTF_TYPE_VEC4, 2);
             b.model.accessors[static_cast<std::size_t>(r)].normalized = true;
             const std::int16_t q16[8] = {0, 0, 0, 32767, 0, 0, 0, 32767};
             const int r16 = b.add_accessor(b.add_view(q16, sizeof q16),
                                            TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_TYPE_VEC4, 2);
             instancing(b, {{"TRANSLATION", t}, {"ROTATION", r}, {"SCALE", r16}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/TRANSLATION: "
          "accessor 3 is VEC4 (expected VEC3)",
          "{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/ROTATION: "
          "accessor 4 has UNSIGNED_BYTE components (expected one of: FLOAT, BYTE, SHORT)",
          "{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/SCALE: "
          "accessor 5 is VEC4 (expected VEC3)"}},
        {"instancing_rotation_not_normalized",
         ".gltf",
         [](test::GltfBuilder& b) {
             const std::int16_t q[4] = {0, 0, 0, 32767};
             const int r = b.add_accessor(b.add_view(q, sizeof q), TINYGLTF_COMPONENT_TYPE_SHORT,
                                          TINYGLTF_TYPE_VEC4, 1);
             instancing(b, {{"ROTATION", r}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/ROTATION: "
          "accessor 3 has integer components that are not normalized (expected FLOAT, or "
          "normalized BYTE or SHORT)"}},
        {"instancing_nan",
         ".gltf",
         [](test::GltfBuilder& b) {
             const float nan = std::numeric_limits<float>::quiet_NaN();
             const int t = b.add_floats({0, 0, 0, 1, nan, 0}, TINYGLTF_TYPE_VEC3, 3);
             instancing(b, {{"TRANSLATION", t}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/TRANSLATION: "
          "element 1 of accessor 3 is not finite"}},
        {"instancing_zero_quaternion",
         ".gltf",
         [](test::GltfBuilder& b) {
             const int r = b.add_floats({0, 0, 0, 1, 0, 0, 0, 0}, TINYGLTF_TYPE_VEC4, 4);
             instancing(b, {{"ROTATION", r}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/ROTATION: "
          "element 1 is a zero quaternion (expected a unit one)"}},
        {"instancing_over_the_placement_limit",
         ".gltf",
         [](test::GltfBuilder& b) {
             // No bufferView: zeros (§3.6.2.3), so the file is small; the count is checked
             // before anything is read.
             const int t =
                 b.add_accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 1'000'000);
             instancing(b, {{"TRANSLATION", t}});
         },
         ErrorKind::scene,
         {"{file}: error: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/TRANSLATION: "
          "accessor 3 has 1000000 instances; with the nodes placed so far that is more than "
          "1000000 placements (a limit, see the README's \"Limits\")"}},
        {"several_errors",
         ".gltf",
         [](test::GltfBuilder& b) {
             tinygltf::Primitive second = primitive(b);
             second.attributes["NORMAL"] = 8;
             second.material = 2;
             b.model.meshes[0].primitives.push_back(second);
             primitive(b).attributes["POSITION"] = 7;
         },
         ErrorKind::scene,
         {"{file}: error: /meshes/0/primitives/0/attributes/POSITION: accessor 7 does not exist "
          "(the file has 3)",
          "{file}: error: /meshes/0/primitives/1/material: material 2 does not exist (the file "
          "has 1)",
          "{file}: error: /meshes/0/primitives/1/attributes/NORMAL: accessor 8 does not exist "
          "(the file has 3)"}},
    };
    return list;
}

} // namespace

TEST(GltfErrors, GoldenTexts) {
    const fs::path dir = temp_dir();
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        test::GltfBuilder b = good_model();
        c.defect(b);
        const std::string file = (dir / (std::string(c.name) + c.extension)).string();
        ASSERT_TRUE(b.write(file, true, std::string(c.extension) == ".glb"));
        const Outcome o = load(file);
        ASSERT_TRUE(o.threw);
        EXPECT_EQ(o.kind, c.kind);
        std::vector<std::string> expected;
        for (const std::string& e : c.expected) expected.push_back(expand(e, file));
        EXPECT_EQ(o.diagnostics, expected);
    }
}

TEST(GltfErrors, TruncatedGlbAndMissingBufferFile) {
    const fs::path dir = temp_dir();
    test::GltfBuilder b = good_model();
    const std::string glb = (dir / "truncated.glb").string();
    ASSERT_TRUE(b.write(glb, false, true));
    fs::resize_file(glb, fs::file_size(glb) / 2);
    Outcome o = load(glb);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    ASSERT_EQ(o.diagnostics.size(), 1u);
    EXPECT_EQ(o.diagnostics[0], glb + ": error: not a valid glTF file (tinygltf: Invalid glTF "
                                      "binary.)")
        << o.diagnostics[0];

    const std::string gltf = (dir / "separate.gltf").string();
    test::GltfBuilder s = good_model();
    ASSERT_TRUE(s.write(gltf, false, false));
    fs::remove(dir / "separate.bin");
    o = load(gltf);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::missing_file);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{gltf +
                                        ": error: /buffers/0/uri: \"separate.bin\" does not exist "
                                        "(looked for " +
                                        (dir / "separate.bin").string() + ")"}));

    const std::string text = (dir / "not_json.gltf").string();
    std::ofstream(text) << "{\"asset\": ";
    o = load(text);
    ASSERT_TRUE(o.threw);
    EXPECT_EQ(o.kind, ErrorKind::scene);
    ASSERT_EQ(o.diagnostics.size(), 1u);
    EXPECT_EQ(o.diagnostics[0].rfind(text + ": error: not a valid glTF file (tinygltf: ", 0), 0u)
        << o.diagnostics[0];
}

namespace {

int run_glint(const std::string& args, std::string& output) {
    const std::string cmd = std::string(GLINT_BINARY) + " " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    char buf[4096];
    while (pipe && std::fgets(buf, sizeof buf, pipe)) output += buf;
    const int status = pipe ? ::pclose(pipe) : -1;
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

TEST(GltfErrors, CliExitCodesAndNoOutput) {
    const fs::path dir = temp_dir();
    test::GltfBuilder bad = good_model();
    primitive(bad).attributes["POSITION"] = 7;
    const std::string bad_file = (dir / "cli_bad.glb").string();
    ASSERT_TRUE(bad.write(bad_file, false, true));
    std::string out;
    const fs::path png = dir / "cli_bad.png";
    EXPECT_EQ(run_glint("render " + bad_file + " -o " + png.string(), out), 2) << out;
    EXPECT_NE(out.find("cli_bad.glb: error: /meshes/0/primitives/0/attributes/POSITION: "
                       "accessor 7 does not exist (the file has 3)"),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(png));

    test::GltfBuilder s = good_model();
    const std::string gltf = (dir / "cli_missing.gltf").string();
    ASSERT_TRUE(s.write(gltf, false, false));
    fs::remove(dir / "cli_missing.bin");
    out.clear();
    EXPECT_EQ(run_glint("render " + gltf + " -o " + png.string(), out), 3) << out;
    EXPECT_FALSE(fs::exists(png));

    // An unsupported extension that is only used: a warning naming it, and the render works.
    test::GltfBuilder w = good_model();
    w.use_extension("EXT_fancy_thing");
    const std::string warn_file = (dir / "cli_warn.glb").string();
    ASSERT_TRUE(w.write(warn_file, false, true));
    out.clear();
    const fs::path exr = dir / "cli_warn.exr";
    EXPECT_EQ(
        run_glint("render " + warn_file + " -o " + exr.string() + " --width 8 --height 8", out), 0)
        << out;
    EXPECT_NE(out.find("cli_warn.glb: extension \"EXT_fancy_thing\" is ignored: glint does not "
                       "know it"),
              std::string::npos)
        << out;
    EXPECT_TRUE(fs::exists(exr));

    // Placed twice by a scene: still one warning.
    const fs::path twice = dir / "cli_twice.yaml";
    std::ofstream(twice) << "glint: 1\nshapes:\n  - {type: gltf, file: cli_warn.glb}\n"
                            "  - {type: gltf, file: cli_warn.glb, transform: [{translate: [3, 0, "
                            "0]}]}\n";
    out.clear();
    EXPECT_EQ(
        run_glint("render " + twice.string() + " -o " + exr.string() + " --width 8 --height 8",
                  out),
        0)
        << out;
    const std::string warning = "extension \"EXT_fancy_thing\" is ignored";
    const std::size_t first = out.find(warning);
    EXPECT_NE(first, std::string::npos) << out;
    EXPECT_EQ(out.find(warning, first + 1), std::string::npos) << out;

    // A Draco-compressed file whose bitstream is not one, on its own: exit 2 with glint's
    // message naming the extension.
    test::GltfBuilder draco = good_model();
    for (tinygltf::Accessor& a : draco.model.accessors) a.bufferView = -1;
    draco.model.meshes[0].primitives[0].extensions["KHR_draco_mesh_compression"] =
        test::object_value(
            {{"bufferView", tinygltf::Value(0)},
             {"attributes", test::object_value({{"POSITION", tinygltf::Value(0)}})}});
    draco.model.extensionsRequired = {"KHR_draco_mesh_compression"};
    draco.use_extension("KHR_draco_mesh_compression");
    const std::string draco_file = (dir / "cli_draco.glb").string();
    ASSERT_TRUE(draco.write(draco_file, false, true));
    out.clear();
    EXPECT_EQ(run_glint("render " + draco_file + " -o " + png.string(), out), 2) << out;
    EXPECT_NE(out.find("cli_draco.glb: error: /meshes/0/primitives/0/extensions/"
                       "KHR_draco_mesh_compression: bufferView 0: not a Draco bitstream (draco: "
                       "Not a Draco file.)"),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(png));

    // A .glb that does not exist, on its own: exit 3, named like a missing scene file.
    out.clear();
    EXPECT_EQ(run_glint("render " + (dir / "absent.glb").string() + " -o " + png.string(), out), 3)
        << out;
    EXPECT_NE(
        out.find("error: scene file \"" + (dir / "absent.glb").string() + "\": does not exist"),
        std::string::npos)
        << out;

    // A YAML scene naming a glTF file that does not exist: exit 3 at the scene's line.
    const fs::path yaml = dir / "refers.yaml";
    std::ofstream(yaml) << "glint: 1\nshapes:\n  - {type: gltf, file: nowhere.glb}\n";
    out.clear();
    EXPECT_EQ(run_glint("render " + yaml.string() + " -o " + png.string(), out), 3) << out;
    EXPECT_NE(out.find(yaml.string() + ":3:24: error: shapes[0] key \"file\": glTF file \"" +
                       (dir / "nowhere.glb").string() + "\" does not exist"),
              std::string::npos)
        << out;
}

TEST(GltfErrors, ExternalImagesAndBuffersResolveAgainstTheGltfFileOnly) {
    const fs::path dir = temp_dir() / "external";
    fs::create_directories(dir / "sub");
    // An external image next to the .gltf: found, and named by an absolute path.
    test::GltfBuilder b = good_model();
    tinygltf::Image image;
    image.uri = "my%20tex.png";
    b.model.images.push_back(image);
    tinygltf::Texture tex;
    tex.source = 0;
    b.model.textures.push_back(tex);
    b.model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    const std::string gltf = (dir / "sub" / "ext.gltf").string();
    ASSERT_TRUE(b.write(gltf, false, false));
    std::ofstream(dir / "sub" / "my tex.png") << "not really a png";
    const GltfAsset asset = import_gltf(gltf);
    ASSERT_EQ(asset.materials.size(), 1u);
    const ir::MapEntry* color = asset.materials[0].params->find("base_color");
    ASSERT_TRUE(color && color->value->find("file"));
    EXPECT_EQ(color->value->find("file")->value->scalar, (dir / "sub" / "my tex.png").string());

    // Missing image: exit 3 with the image's JSON path.
    fs::remove(dir / "sub" / "my tex.png");
    Outcome o = load(gltf);
    EXPECT_EQ(o.kind, ErrorKind::missing_file);
    EXPECT_EQ(o.diagnostics,
              (std::vector<std::string>{gltf +
                                        ": error: /images/0/uri: \"my%20tex.png\" does not "
                                        "exist (looked for " +
                                        (dir / "sub" / "my tex.png").string() + ")"}));

    // A buffer missing beside the .gltf is missing even when the current folder has one of that
    // name (tinygltf would also look there).
    fs::rename(dir / "sub" / "ext.bin", dir / "ext.bin");
    const fs::path cwd = fs::current_path();
    fs::current_path(dir);
    o = load(gltf);
    fs::current_path(cwd);
    EXPECT_EQ(o.kind, ErrorKind::missing_file);
    ASSERT_EQ(o.diagnostics.size(), 1u);
    EXPECT_EQ(o.diagnostics[0], gltf +
                                    ": error: /buffers/0/uri: \"ext.bin\" does not exist "
                                    "(looked for " +
                                    (dir / "sub" / "ext.bin").string() + ")");
}

TEST(GltfErrors, MutatedFilesFailCleanlyOrLoad) {
    // Deterministic mutations of a good .gltf: digits of the JSON (indices, counts, offsets,
    // lengths, strides) and characters of its base64 buffer. Every variant must either load (and
    // commit to Embree) or throw glint's Error; anything else, or a crash, fails the test.
    const fs::path dir = temp_dir() / "mutated";
    fs::create_directories(dir);
    test::GltfBuilder b = good_model();
    const std::string good = (dir / "good.gltf").string();
    ASSERT_TRUE(b.write(good, true, false));
    std::ifstream in(good);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::vector<std::size_t> digits, base64;
    const std::size_t data = text.find("base64,");
    ASSERT_NE(data, std::string::npos);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (i > data + 7 && text[i] != '"' && std::isalnum(static_cast<unsigned char>(text[i])))
            base64.push_back(i);
        else if (i < data && std::isdigit(static_cast<unsigned char>(text[i])))
            digits.push_back(i);
    }
    std::uint64_t state = 0x9E3779B97F4A7C15ull; // splitmix64: the same variants every run
    auto next = [&state] {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    };
    const char* replacements = "0123456789-9e";
    int loaded = 0, rejected = 0;
    for (int variant = 0; variant < 1000; ++variant) {
        std::string t = text;
        const int edits = 1 + static_cast<int>(next() % 3);
        for (int e = 0; e < edits; ++e) {
            if (next() % 3 != 0) {
                const std::size_t at = digits[next() % digits.size()];
                t[at] = replacements[next() % 13];
            } else {
                const std::size_t at = base64[next() % base64.size()];
                t[at] =
                    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"[next() % 64];
            }
        }
        const std::string file = (dir / ("v" + std::to_string(variant) + ".gltf")).string();
        std::ofstream(file) << t;
        SCOPED_TRACE(file);
        try {
            const SceneDesc scene = load_scene(file, {}, test::builtin_registry());
            (void)build_render_scene(scene, test::builtin_registry(), AccelOptions{});
            ++loaded;
        } catch (const Error& err) {
            ++rejected;
            ASSERT_FALSE(err.diagnostics().empty());
            EXPECT_EQ(err.diagnostics()[0].loc.file, file);
        } catch (const std::exception& other) {
            ADD_FAILURE() << "not a glint::Error: " << other.what();
        }
        fs::remove(file);
    }
    // Both outcomes occur (the mutations are neither all harmless nor all fatal).
    EXPECT_GT(loaded, 0);
    EXPECT_GT(rejected, 0);
    std::printf("mutated glTF files: %d loaded, %d rejected\n", loaded, rejected);
}

TEST(GltfErrors, MutatedGlbFilesFailCleanlyOrLoad) {
    // Random bytes of a .glb replaced (header, chunk lengths, JSON, BIN) and random truncations.
    const fs::path dir = temp_dir() / "mutated_glb";
    fs::create_directories(dir);
    test::GltfBuilder b = good_model();
    const std::string good = (dir / "good.glb").string();
    ASSERT_TRUE(b.write(good, false, true));
    std::ifstream in(good, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::uint64_t state = 12345;
    auto next = [&state] {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    };
    int loaded = 0, rejected = 0;
    for (int variant = 0; variant < 1000; ++variant) {
        std::string t = bytes;
        if (variant % 10 == 0) {
            t.resize(next() % t.size());
        } else {
            const int edits = 1 + static_cast<int>(next() % 3);
            for (int e = 0; e < edits; ++e) t[next() % t.size()] = static_cast<char>(next() & 255);
        }
        const std::string file = (dir / ("v" + std::to_string(variant) + ".glb")).string();
        std::ofstream(file, std::ios::binary) << t;
        SCOPED_TRACE(file);
        try {
            const SceneDesc scene = load_scene(file, {}, test::builtin_registry());
            (void)build_render_scene(scene, test::builtin_registry(), AccelOptions{});
            ++loaded;
        } catch (const Error& err) {
            ++rejected;
            ASSERT_FALSE(err.diagnostics().empty());
        } catch (const std::exception& other) {
            ADD_FAILURE() << "not a glint::Error: " << other.what();
        }
        fs::remove(file);
    }
    EXPECT_GT(loaded, 0);
    EXPECT_GT(rejected, 0);
    std::printf("mutated GLB files: %d loaded, %d rejected\n", loaded, rejected);
}
