// glTF import on real files written by tinygltf's writer: the three storage forms agree, node
// transforms, accessor rules (stride, normalized, sparse), cameras, lights, the material mapping
// formulas, and golden error texts with the JSON path of the offending element.
#include "gltf_builder.h"
#include "test_scene.h"

#include "glint/image/colour_config.h"
#include "glint/io/gltf_import.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
    const fs::path dir = test::gltf_temp_root() / "import" / name;
    fs::create_directories(dir);
    // Embedded images go to the texture cache: keep it inside the test's folder.
    ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return dir;
}

// A 2×2 PNG (red, green / blue, white), as bytes.
std::vector<unsigned char> png_bytes(const fs::path& dir) {
    const fs::path file = dir / "tex.png";
    auto out = OIIO::ImageOutput::create(file.string());
    const unsigned char pixels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
    out->open(file.string(), spec);
    out->write_image(OIIO::TypeDesc::UINT8, pixels);
    out->close();
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A textured quad under a translated parent node, with a camera and a point light.
test::GltfBuilder textured_quad(const fs::path& dir) {
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx);
    const int mat = b.add_material("Painted", {0.5, 0.5, 0.5, 1.0}, 0.0, 0.5);
    const std::vector<unsigned char> png = png_bytes(dir);
    tinygltf::Image image;
    image.bufferView = b.add_view(png.data(), png.size());
    image.mimeType = "image/png";
    b.model.images.push_back(image);
    tinygltf::Texture tex;
    tex.source = 0;
    b.model.textures.push_back(tex);
    b.model.materials[mat].pbrMetallicRoughness.baseColorTexture.index = 0;
    const int mesh = b.add_mesh(p, n, uv, idx, mat, "Quad");
    tinygltf::Node child;
    child.mesh = mesh;
    child.name = "QuadNode";
    tinygltf::Node parent;
    parent.translation = {0.0, 0.0, -2.0};
    parent.children = {static_cast<int>(b.model.nodes.size()) + 1};
    b.add_node(parent);
    b.add_node(child, false);
    tinygltf::Camera cam;
    cam.type = "perspective";
    cam.name = "Cam";
    cam.perspective.yfov = 0.5;
    cam.perspective.aspectRatio = 1.5;
    cam.perspective.znear = 0.1;
    b.model.cameras.push_back(cam);
    tinygltf::Node cam_node;
    cam_node.camera = 0;
    cam_node.translation = {0.0, 0.0, 5.0};
    b.add_node(cam_node);
    tinygltf::Light light;
    light.type = "point";
    light.name = "Bulb";
    light.color = {1.0, 0.5, 0.25};
    light.intensity = 4.0 * k_pi;
    b.model.lights.push_back(light);
    tinygltf::Node light_node;
    light_node.translation = {1.0, 2.0, 3.0};
    light_node.extensions["KHR_lights_punctual"] =
        test::object_value({{"light", tinygltf::Value(0)}});
    b.add_node(light_node);
    b.use_extension("KHR_lights_punctual");
    return b;
}

std::string dump(const ir::Node& n) {
    switch (n.kind) {
    case ir::NodeKind::scalar:
        return n.scalar;
    case ir::NodeKind::sequence: {
        std::string s = "[";
        for (const auto& i : n.items) s += dump(*i) + ",";
        return s + "]";
    }
    case ir::NodeKind::map: {
        std::string s = "{";
        for (const auto& e : n.entries) s += e.key + ":" + dump(*e.value) + ",";
        return s + "}";
    }
    default:
        return "~";
    }
}

Vec3d apply(const Mat4d& m, const Vec3d& p) {
    Vec3d out;
    m.multVecMatrix(p, out);
    return out;
}

void expect_vec(const Vec3d& a, const Vec3d& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(GltfImport, EmbeddedSeparateAndBinaryFormsLoadTheSameScene) {
    const fs::path dir = temp_dir("forms");
    test::GltfBuilder b = textured_quad(dir);
    // And a textured box with the same material, at (3, 0, 0).
    std::vector<float> bp, bn, buv;
    std::vector<std::uint16_t> bidx;
    test::box(bp, bn, buv, bidx, 0.5f, 0.5f, 0.5f);
    tinygltf::Node box_node;
    box_node.mesh = b.add_mesh(bp, bn, buv, bidx, 0, "Box");
    box_node.translation = {3.0, 0.0, 0.0};
    b.add_node(box_node);
    ASSERT_TRUE(b.write((dir / "embedded.gltf").string(), true, false));
    ASSERT_TRUE(b.write((dir / "separate.gltf").string(), false, false));
    ASSERT_TRUE(b.write((dir / "binary.glb").string(), false, true));
    ASSERT_TRUE(fs::exists(dir / "separate.bin"));

    const GltfAsset forms[3] = {import_gltf((dir / "embedded.gltf").string()),
                                import_gltf((dir / "separate.gltf").string()),
                                import_gltf((dir / "binary.glb").string())};
    for (const GltfAsset& a : forms) {
        ASSERT_EQ(a.shapes.size(), 2u);
        const ShapeDesc& box = a.shapes[1];
        ASSERT_EQ(box.vertices.size(), 24u);
        EXPECT_EQ(box.indices.size(), 36u);
        EXPECT_EQ(box.normals.size(), 24u);
        EXPECT_EQ(box.uvs.size(), 48u);
        EXPECT_EQ(box.material, 1u);
        expect_vec(apply(box.transform, Vec3d(0.5, 0.5, 0.5)), Vec3d(3.5, 0.5, 0.5), 0.0);
        for (std::size_t v = 0; v < 24; ++v) {
            expect_vec(box.vertices[v], forms[0].shapes[1].vertices[v], 0.0);
            expect_vec(box.normals[v], forms[0].shapes[1].normals[v], 0.0);
        }
        EXPECT_EQ(box.uvs, forms[0].shapes[1].uvs);
        EXPECT_EQ(box.indices, forms[0].shapes[1].indices);
        const ShapeDesc& s = a.shapes[0];
        ASSERT_EQ(s.vertices.size(), 4u);
        EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
        ASSERT_EQ(s.normals.size(), 4u);
        ASSERT_EQ(s.uvs.size(), 8u);
        EXPECT_EQ(s.uvs, (std::vector<double>{0, 1, 1, 1, 1, 0, 0, 0}));
        expect_vec(apply(s.transform, s.vertices[2]), Vec3d(1, 1, -2));
        EXPECT_EQ(s.material, 1u);
        ASSERT_EQ(a.materials.size(), 1u);
        EXPECT_EQ(a.materials[0].name, "Painted");
        ASSERT_EQ(a.cameras.size(), 1u);
        ASSERT_EQ(a.lights.size(), 1u);
        for (std::size_t v = 0; v < 4; ++v) {
            expect_vec(s.vertices[v], forms[0].shapes[0].vertices[v], 0.0);
            expect_vec(s.normals[v], forms[0].shapes[0].normals[v], 0.0);
        }
        // Same material, including the texture: the embedded PNG is cached under its content
        // hash, so all three forms name the same file.
        EXPECT_EQ(dump(*a.materials[0].params), dump(*forms[0].materials[0].params));
    }
    const std::string params = dump(*forms[0].materials[0].params);
    const std::size_t at = params.find("file:");
    ASSERT_NE(at, std::string::npos) << params;
    const std::string cached = params.substr(at + 5, params.find(',', at) - at - 5);
    EXPECT_EQ(fs::path(cached).parent_path(), dir / "cache" / "glint" / "textures");
    // The cached file is the PNG itself, byte for byte.
    std::ifstream in(cached, std::ios::binary);
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>()};
    EXPECT_EQ(bytes, png_bytes(dir));

    // And they render to the same pixels (camera and light from the file).
    std::vector<Film> films;
    for (const char* name : {"embedded.gltf", "separate.gltf", "binary.glb"}) {
        const SceneDesc desc =
            test::scene_desc("glint: 1\nimage: {resolution: [32, 24]}\ncamera: {gltf: Cam}\n"
                             "shapes: [{type: gltf, file: " +
                             (dir / name).string() + "}]\n");
        auto scene =
            build_render_scene(desc, test::builtin_registry(), AccelOptions{}, GLINT_OCIO_CONFIG);
        films.push_back(render(*scene, RenderOptions{}).film);
    }
    int lit = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            lit += films[0].pixel(x, y)[0] > 0.0f;
            for (int f = 1; f < 3; ++f)
                for (int band = 0; band < 3; ++band)
                    ASSERT_EQ(films[f].pixel(x, y)[band], films[0].pixel(x, y)[band]);
        }
    EXPECT_GT(lit, 100); // the quad and the box are in view and lit
}

TEST(GltfImport, NodeHierarchyMatrixAndTrs) {
    const fs::path dir = temp_dir("nodes");
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx);
    const int mesh = b.add_mesh(p, {}, {}, idx, -1);
    // Parent: translate (1, 2, 3). Child: scale 2, then rotate 90° about +Z (x → y, §3.5.2
    // T·R·S), then the parent. Second root: a column-major matrix translating by (0, 0, 7).
    tinygltf::Node child;
    child.mesh = mesh;
    child.scale = {2.0, 2.0, 2.0};
    child.rotation = {0.0, 0.0, std::sin(k_pi / 4), std::cos(k_pi / 4)};
    tinygltf::Node parent;
    parent.translation = {1.0, 2.0, 3.0};
    parent.children = {1};
    b.add_node(parent);
    b.add_node(child, false);
    tinygltf::Node m;
    m.mesh = mesh;
    m.matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 7, 1};
    b.add_node(m);
    ASSERT_TRUE(b.write((dir / "nodes.gltf").string(), true, false));
    const GltfAsset a = import_gltf((dir / "nodes.gltf").string());
    // One mesh, two nodes: one definition (mesh space) and two instances.
    ASSERT_EQ(a.definitions.size(), 1u);
    ASSERT_EQ(a.definitions[0].shapes.size(), 1u);
    EXPECT_EQ(a.definitions[0].shapes[0].vertices.size(), 4u);
    EXPECT_EQ(a.definitions[0].shapes[0].material, 0u); // no material: glint's default
    ASSERT_EQ(a.shapes.size(), 2u);
    EXPECT_EQ(a.shapes[0].kind, ShapeKind::instance);
    EXPECT_EQ(a.shapes[1].kind, ShapeKind::instance);
    // (1, 0, 0) → scale (2, 0, 0) → rotate (0, 2, 0) → translate (1, 4, 3).
    expect_vec(apply(a.shapes[0].transform, Vec3d(1, 0, 0)), Vec3d(1, 4, 3), 1e-12);
    expect_vec(apply(a.shapes[1].transform, Vec3d(1, 0, 0)), Vec3d(1, 0, 7), 0.0);

    // Rendered: both placements are there. Seen from +z with an orthographic view of [−4, 4]²
    // (under a head light): the instance at z = 7 covers [−1, 1]² and the one turned, scaled by 2
    // and moved to (1, 2, 3) covers x in [−1, 3], y in [0, 4].
    const Film f = test::render_film(
        "glint: 1\nimage: {resolution: [8, 8]}\nintegrator: {ambient: 0}\n"
        "camera: {type: orthographic, height: 8, position: [0, 0, 20], look_at: [0, 0, 0]}\n"
        "lights: [{type: directional, direction: [0, 0, -1]}]\n"
        "shapes: [{type: gltf, file: " +
        (dir / "nodes.gltf").string() + "}]\n");
    // Pixel (x, y) centre: (x − 3.5, 3.5 − y).
    EXPECT_GT(f.pixel(4, 4)[0], 0.5f); // (0.5, −0.5): the z = 7 quad
    EXPECT_GT(f.pixel(6, 1)[0], 0.5f); // (2.5, 2.5): only the big quad
    EXPECT_EQ(f.pixel(1, 1)[0], 0.0f); // (−2.5, 2.5): neither
    EXPECT_EQ(f.pixel(6, 6)[0], 0.0f); // (2.5, −2.5): neither
}

TEST(GltfImport, AccessorStrideNormalizedAndSparse) {
    const fs::path dir = temp_dir("accessors");
    test::GltfBuilder b;
    // Interleaved: position (3 floats) + uv as normalized unsigned shorts (2 × 2 bytes) + 4 bytes
    // padding = 20-byte stride.
    struct Vertex {
        float p[3];
        std::uint16_t uv[2];
        std::uint32_t pad;
    };
    const Vertex verts[3] = {
        {{0, 0, 0}, {0, 65535}, 0}, {{1, 0, 0}, {65535, 65535}, 0}, {{0, 1, 0}, {0, 32768}, 0}};
    const int view = b.add_view(verts, sizeof verts, sizeof(Vertex));
    const int pos = b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                   {0, 0, 0}, {1, 1, 0});
    const int tex =
        b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC2, 3);
    b.model.accessors[tex].byteOffset = 12;
    b.model.accessors[tex].normalized = true;
    // Sparse: vertex 2's position replaced by (0, 3, 0).
    const std::uint8_t sparse_index = 2;
    const float sparse_value[3] = {0, 3, 0};
    tinygltf::Accessor& a = b.model.accessors[pos];
    a.sparse.isSparse = true;
    a.sparse.count = 1;
    a.sparse.indices.bufferView = b.add_view(&sparse_index, 1);
    b.model.accessors[pos].sparse.indices.byteOffset = 0;
    b.model.accessors[pos].sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    b.model.accessors[pos].sparse.values.bufferView = b.add_view(sparse_value, 12);
    b.model.accessors[pos].sparse.values.byteOffset = 0;
    b.model.accessors[pos].maxValues = {1, 3, 0};
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = pos;
    prim.attributes["TEXCOORD_0"] = tex;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(prim);
    b.model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = 0;
    b.add_node(node);
    ASSERT_TRUE(b.write((dir / "acc.glb").string(), false, true));
    const GltfAsset asset = import_gltf((dir / "acc.glb").string());
    ASSERT_EQ(asset.shapes.size(), 1u);
    const ShapeDesc& s = asset.shapes[0];
    ASSERT_EQ(s.vertices.size(), 3u);
    expect_vec(s.vertices[1], Vec3d(1, 0, 0), 0.0);
    expect_vec(s.vertices[2], Vec3d(0, 3, 0), 0.0); // the sparse value
    EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    ASSERT_EQ(s.uvs.size(), 6u);
    EXPECT_DOUBLE_EQ(s.uvs[1], 1.0); // 65535 / 65535 (§3.11)
    EXPECT_DOUBLE_EQ(s.uvs[5], 32768.0 / 65535.0);
}

TEST(GltfImport, MeshQuantizationReadsIntegerAttributes) {
    // KHR_mesh_quantization ("Extending Mesh Attributes"): SHORT normalized positions
    // (c/32767, §3.11, dequantized by the node's scale as exporters do), BYTE normalized
    // normals (c/127) and UNSIGNED_BYTE texture coordinates that are not normalized.
    const fs::path dir = temp_dir("quantized");
    test::GltfBuilder b;
    struct Vertex {
        std::int16_t p[3];
        std::int16_t pad;
        std::int8_t n[3];
        std::int8_t pad2;
        std::uint8_t uv[2];
        std::uint8_t pad3[2];
    };
    const Vertex verts[3] = {{{0, 0, 0}, 0, {0, 0, 127}, 0, {0, 1}, {}},
                             {{32767, 0, 0}, 0, {0, -127, 0}, 0, {1, 1}, {}},
                             {{0, -16384, 0}, 0, {90, 90, 0}, 0, {0, 2}, {}}};
    static_assert(sizeof(Vertex) == 16);
    const int view = b.add_view(verts, sizeof verts, sizeof(Vertex));
    const int pos = b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_TYPE_VEC3, 3,
                                   {0, -16384.0 / 32767.0, 0}, {1, 0, 0});
    b.model.accessors[pos].normalized = true;
    const int nrm = b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_TYPE_VEC3, 3);
    b.model.accessors[nrm].byteOffset = 8;
    b.model.accessors[nrm].normalized = true;
    const int tex =
        b.add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC2, 3);
    b.model.accessors[tex].byteOffset = 12;
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = pos;
    prim.attributes["NORMAL"] = nrm;
    prim.attributes["TEXCOORD_0"] = tex;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(prim);
    b.model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = 0;
    node.scale = {4, 4, 4};
    b.add_node(node);
    b.use_extension("KHR_mesh_quantization");
    b.model.extensionsRequired = {"KHR_mesh_quantization"};
    ASSERT_TRUE(b.write((dir / "quantized.glb").string(), false, true));
    const GltfAsset asset = import_gltf((dir / "quantized.glb").string());
    ASSERT_EQ(asset.shapes.size(), 1u);
    const ShapeDesc& s = asset.shapes[0];
    ASSERT_EQ(s.vertices.size(), 3u);
    expect_vec(s.vertices[1], Vec3d(1, 0, 0), 0.0);
    expect_vec(s.vertices[2], Vec3d(0, -16384.0 / 32767.0, 0), 1e-15);
    expect_vec(apply(s.transform, s.vertices[1]), Vec3d(4, 0, 0), 1e-12);
    ASSERT_EQ(s.normals.size(), 3u);
    expect_vec(s.normals[0], Vec3d(0, 0, 1), 1e-15);
    expect_vec(s.normals[1], Vec3d(0, -1, 0), 1e-15);
    expect_vec(s.normals[2], Vec3d(std::sqrt(0.5), std::sqrt(0.5), 0), 1e-15);
    EXPECT_EQ(s.uvs, (std::vector<double>{0, 1, 1, 1, 0, 2}));

    // Without the extension the same file breaks core glTF's attribute table.
    b.model.extensionsUsed.clear();
    b.model.extensionsRequired.clear();
    ASSERT_TRUE(b.write((dir / "core.glb").string(), false, true));
    try {
        (void)import_gltf((dir / "core.glb").string());
        FAIL() << "expected an error";
    } catch (const Error& e) {
        ASSERT_GE(e.diagnostics().size(), 1u);
        EXPECT_NE(e.diagnostics()[0].message.find("/attributes/POSITION"), std::string::npos)
            << e.diagnostics()[0].message;
    }
}

TEST(GltfImport, CamerasLookDownTheirNodesMinusZ) {
    const fs::path dir = temp_dir("cameras");
    test::GltfBuilder b;
    tinygltf::Camera persp;
    persp.type = "perspective";
    persp.name = "Side";
    persp.perspective.yfov = 0.5;
    persp.perspective.znear = 0.1;
    tinygltf::Camera ortho;
    ortho.type = "orthographic";
    ortho.name = "Top";
    ortho.orthographic.xmag = 3.0;
    ortho.orthographic.ymag = 2.0;
    ortho.orthographic.znear = 0.1;
    ortho.orthographic.zfar = 100.0;
    b.model.cameras = {persp, ortho};
    tinygltf::Node side; // at (10, 0, 0), turned 90° about +Y: −Z becomes −X
    side.camera = 0;
    side.translation = {10, 0, 0};
    side.rotation = {0, std::sin(k_pi / 4), 0, std::cos(k_pi / 4)};
    b.add_node(side);
    tinygltf::Node top;
    top.camera = 1;
    b.add_node(top);
    ASSERT_TRUE(b.write((dir / "cams.gltf").string(), true, false));
    const GltfAsset a = import_gltf((dir / "cams.gltf").string());
    ASSERT_EQ(a.cameras.size(), 2u);
    const CameraDesc& s = a.cameras[0].camera;
    EXPECT_EQ(a.cameras[0].name, "Side");
    EXPECT_EQ(s.type, CameraType::perspective);
    EXPECT_NEAR(s.fov_degrees, 0.5 * 180.0 / k_pi, 1e-12);
    expect_vec(s.position, Vec3d(10, 0, 0), 1e-12);
    expect_vec(s.look_at - s.position, Vec3d(-1, 0, 0), 1e-12);
    expect_vec(s.up, Vec3d(0, 1, 0), 1e-12);
    EXPECT_FALSE(s.aspect.has_value());
    const CameraDesc& t = a.cameras[1].camera;
    EXPECT_EQ(t.type, CameraType::orthographic);
    EXPECT_DOUBLE_EQ(t.height, 4.0);  // 2·ymag
    EXPECT_DOUBLE_EQ(*t.aspect, 1.5); // xmag / ymag
}

TEST(GltfImport, PunctualLightsBecomeGlintLights) {
    const fs::path dir = temp_dir("lights");
    test::GltfBuilder b = textured_quad(dir);
    tinygltf::Light sun;
    sun.type = "directional";
    sun.name = "Sun";
    sun.intensity = 2.0 * k_pi;
    sun.color = {1, 1, 1};
    tinygltf::Light spot;
    spot.type = "spot";
    spot.name = "Spot";
    spot.spot.innerConeAngle = 0.25;
    spot.spot.outerConeAngle = 0.5;
    b.model.lights.push_back(sun);
    b.model.lights.push_back(spot);
    tinygltf::Node sun_node; // −Z turned 90° about +X: the light travels along −Y
    sun_node.rotation = {std::sin(-k_pi / 4), 0, 0, std::cos(-k_pi / 4)};
    sun_node.extensions["KHR_lights_punctual"] =
        test::object_value({{"light", tinygltf::Value(1)}});
    b.add_node(sun_node);
    tinygltf::Node spot_node;
    spot_node.translation = {0, 0, 4};
    spot_node.extensions["KHR_lights_punctual"] =
        test::object_value({{"light", tinygltf::Value(2)}});
    b.add_node(spot_node);
    ASSERT_TRUE(b.write((dir / "lights.gltf").string(), true, false));
    const std::string yaml =
        "glint: 1\nshapes: [{type: gltf, file: " + (dir / "lights.gltf").string() +
        ", transform: [{translate: [0, 0, 1]}]}]\n";
    const SceneDesc scene = test::scene_desc(yaml);
    ASSERT_EQ(scene.lights.size(), 3u);
    // Point: 4π cd → I = 4 (÷π), colour kept; placed by the shape's transform.
    EXPECT_EQ(scene.lights[0].type, "point");
    EXPECT_EQ(scene.lights[0].params.string("falloff"), "inverse_square");
    test::expect_color(scene.lights[0].params.color("intensity"), 4.0, 2.0, 1.0, 1e-6);
    expect_vec(scene.lights[0].params.vec3("position"), Vec3d(1, 2, 4), 1e-12);
    // Directional: 2π lux → I = 2, along the node's −Z.
    EXPECT_EQ(scene.lights[1].type, "directional");
    test::expect_color(scene.lights[1].params.color("intensity"), 2.0, 2.0, 2.0, 1e-6);
    expect_vec(scene.lights[1].params.vec3("direction"), Vec3d(0, -1, 0), 1e-12);
    // Spot: cone angles in degrees, inverse square falloff.
    EXPECT_EQ(scene.lights[2].type, "spot");
    EXPECT_NEAR(scene.lights[2].params.number("radius"), 0.25 * 180 / k_pi, 1e-12);
    EXPECT_NEAR(scene.lights[2].params.number("falloff"), 0.5 * 180 / k_pi, 1e-12);
    EXPECT_TRUE(scene.lights[2].params.boolean("inverse_square"));
    EXPECT_EQ(scene.lights[2].params.string("profile"), "gltf");
    expect_vec(scene.lights[2].params.vec3("point_at"), Vec3d(0, 0, 4), 1e-12);
}

TEST(GltfImport, MaterialMappingFormulas) {
    const fs::path dir = temp_dir("materials");
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx);
    const int plastic = b.add_material("Plastic", {0.8, 0.4, 0.2, 1}, 0.0, 0.5);
    const int metal = b.add_material("Gold", {1.0, 0.8, 0.3, 1}, 1.0, 0.0);
    const int glass = b.add_material("Glass", {1, 1, 1, 1}, 0.0, 0.0);
    const int helmet = b.add_material("Helmet", {0.5, 0.25, 1, 1}, 0.75, 0.5);
    auto& ext = b.model.materials[glass].extensions;
    ext["KHR_materials_transmission"] =
        test::object_value({{"transmissionFactor", test::number_value(1.0)}});
    ext["KHR_materials_ior"] = test::object_value({{"ior", test::number_value(1.33)}});
    ext["KHR_materials_volume"] =
        test::object_value({{"attenuationColor", test::array3(0.5, 0.25, 1.0)},
                            {"attenuationDistance", test::number_value(2.0)}});
    b.model.materials[plastic].extensions["KHR_materials_specular"] =
        test::object_value({{"specularFactor", test::number_value(0.5)},
                            {"specularColorFactor", test::array3(1.0, 0.5, 1.0)}});
    // Helmet: every texture slot the pbr material reads, one image.
    const std::vector<unsigned char> png = png_bytes(dir);
    tinygltf::Image image;
    image.bufferView = b.add_view(png.data(), png.size());
    image.mimeType = "image/png";
    b.model.images.push_back(image);
    tinygltf::Texture tex;
    tex.source = 0;
    b.model.textures.push_back(tex);
    tinygltf::Material& h = b.model.materials[helmet];
    h.pbrMetallicRoughness.baseColorTexture.index = 0;
    h.pbrMetallicRoughness.metallicRoughnessTexture.index = 0;
    h.emissiveTexture.index = 0;
    h.emissiveFactor = {1.0, 0.5, 0.25};
    h.extensions["KHR_materials_emissive_strength"] =
        test::object_value({{"emissiveStrength", test::number_value(4.0)}});
    for (const char* e : {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
                          "KHR_materials_specular", "KHR_materials_emissive_strength"})
        b.use_extension(e);
    for (int m : {plastic, metal, glass, helmet}) {
        tinygltf::Node node;
        node.mesh = b.add_mesh(p, n, uv, idx, m);
        b.add_node(node);
    }
    ASSERT_TRUE(b.write((dir / "materials.glb").string(), false, true));
    const SceneDesc scene = test::scene_desc(
        "glint: 1\nshapes: [{type: gltf, file: " + (dir / "materials.glb").string() + "}]\n");
    ASSERT_EQ(scene.materials.size(), 5u); // glint's default + 4
    // An opaque glTF material is the pbr material with glTF's own factors (Appendix B), and
    // KHR_materials_specular's factor and colour as they are.
    const ParamValues& pl = scene.materials[1].params;
    EXPECT_EQ(scene.materials[1].type, "pbr");
    test::expect_color(pl.color("base_color"), 0.8, 0.4, 0.2, 1e-7);
    EXPECT_DOUBLE_EQ(pl.number("metallic"), 0.0);
    EXPECT_DOUBLE_EQ(pl.number("roughness"), 0.5);
    EXPECT_DOUBLE_EQ(pl.number("ior"), 1.5);
    EXPECT_DOUBLE_EQ(pl.number("specular"), 0.5);
    test::expect_color(pl.color("specular_color"), 1.0, 0.5, 1.0, 1e-7);
    test::expect_color(pl.color("metallic_roughness"), 1, 1, 1, 0); // no texture: factors alone
    test::expect_color(pl.color("emission"), 0, 0, 0, 0);
    const ParamValues& au = scene.materials[2].params;
    EXPECT_EQ(scene.materials[2].type, "pbr");
    test::expect_color(au.color("base_color"), 1.0, 0.8, 0.3, 1e-7);
    EXPECT_DOUBLE_EQ(au.number("metallic"), 1.0);
    EXPECT_DOUBLE_EQ(au.number("roughness"), 0.0);
    EXPECT_DOUBLE_EQ(au.number("specular"), 1.0); // the extension's defaults
    // A transmissive one stays hall's (pbr is opaque): Fresnel, refraction, Beer–Lambert.
    const ParamValues& gl = scene.materials[3].params;
    EXPECT_EQ(scene.materials[3].type, "hall");
    EXPECT_DOUBLE_EQ(gl.number("ior"), 1.33);
    EXPECT_DOUBLE_EQ(gl.number("diffuse"), 0.0);
    EXPECT_DOUBLE_EQ(gl.number("exponent"), 1e6); // roughness 0: 2/α² − 2 limited to 10⁶
    test::expect_color(gl.color("transmission"), 1, 1, 1, 0);
    // T = c^(1/d) per unit distance.
    test::expect_color(gl.color("transmittance"), std::pow(0.5, 0.5), std::pow(0.25, 0.5), 1.0,
                       1e-7);
    // Textures: base colour and emission sRGB (§3.9.2, §3.9.5), metallic-roughness linear
    // (§3.9.3); the factors are the tints (emission × KHR_materials_emissive_strength).
    const ParamValues& he = scene.materials[4].params;
    EXPECT_EQ(scene.materials[4].type, "pbr");
    // glTF 2.0 §3.9.2: factors are linear Rec.709, converted into the rendering space later.
    EXPECT_EQ(scene.materials[4].colorspace, k_builtin_lin_rec709);
    EXPECT_DOUBLE_EQ(he.number("metallic"), 0.75);
    EXPECT_DOUBLE_EQ(he.number("roughness"), 0.5);
    auto texture = [&](const char* name) {
        const auto* t = std::get_if<TextureDescPtr>(&he.value(name));
        EXPECT_TRUE(t && *t) << name;
        return t ? *t : TextureDescPtr{};
    };
    const TextureDescPtr base = texture("base_color"), mr = texture("metallic_roughness"),
                         emission = texture("emission");
    ASSERT_TRUE(base && mr && emission);
    EXPECT_EQ(base->type, "image");
    EXPECT_EQ(base->params.string("colorspace"), "srgb_encoded");
    test::expect_color(base->params.color("tint"), 0.5, 0.25, 1, 1e-7);
    EXPECT_EQ(mr->params.string("colorspace"), "data");
    test::expect_color(mr->params.color("tint"), 1, 1, 1, 0);
    EXPECT_EQ(emission->params.string("colorspace"), "srgb_encoded");
    test::expect_color(emission->params.color("tint"), 4.0, 2.0, 1.0, 1e-7);
    EXPECT_EQ(base->params.string("file"), mr->params.string("file")); // one cached image
    EXPECT_EQ(scene.shapes.size(), 4u);
    EXPECT_EQ(scene.shapes[2].material, 3u);
}

TEST(GltfImport, OverridesByName) {
    const fs::path dir = temp_dir("overrides");
    test::GltfBuilder b = textured_quad(dir);
    ASSERT_TRUE(b.write((dir / "model.glb").string(), false, true));
    const std::string file = (dir / "model.glb").string();
    const SceneDesc scene = test::scene_desc(
        "glint: 1\ncamera: {gltf: Cam}\n"
        "materials: {red: {type: hall, color: [1, 0, 0]}}\n"
        "shapes: [{type: gltf, file: " +
        file +
        ", materials: {Painted: red}, lights: {Bulb: {type: point, position: [0, 9, 0]}}},\n"
        "         {type: gltf, file: " +
        file + ", materials: {Painted: {type: hall, preset: mirror}}, lights: false}]\n");
    // The file is placed twice, with other overrides each time: two imports, each one definition
    // (docs/gltf.md "Placed many times") placed by an instance, with its own materials.
    ASSERT_EQ(scene.shapes.size(), 2u);
    ASSERT_EQ(scene.shapes[0].kind, ShapeKind::instance);
    ASSERT_EQ(scene.shapes[1].kind, ShapeKind::instance);
    ASSERT_NE(scene.shapes[0].definition, scene.shapes[1].definition);
    const auto material_of = [&](std::size_t i) -> const PluginDesc& {
        return scene.materials[scene.definitions[scene.shapes[i].definition].shapes.at(0).material];
    };
    EXPECT_EQ(material_of(0).name, "red");
    EXPECT_EQ(material_of(1).params.string("preset"), "mirror");
    ASSERT_EQ(scene.lights.size(), 1u);
    expect_vec(scene.lights[0].params.vec3("position"), Vec3d(0, 9, 0), 0.0);
    expect_vec(scene.camera.position, Vec3d(0, 0, 5), 1e-12);
    EXPECT_NEAR(scene.camera.fov_degrees, 0.5 * 180 / k_pi, 1e-12);

    try {
        (void)test::scene_desc("glint: 1\ncamera: {gltf: Nope}\nshapes: [{type: gltf, file: " +
                               file + ", materials: {Paint: red}}]\n");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        ASSERT_EQ(e.diagnostics().size(), 2u);
        EXPECT_EQ(e.diagnostics()[0].format(),
                  "test.yaml:3:" + std::to_string(43 + file.size()) +
                      ": error: shapes[0] key \"materials\": no material \"Paint\" in model.glb "
                      "(expected one of: Painted)");
        EXPECT_EQ(e.diagnostics()[1].format(),
                  "test.yaml:2:16: error: camera key \"gltf\": no camera \"Nope\" in the "
                  "scene's glTF files (expected one of: Cam, or the index 0)");
    }
}

TEST(GltfImport, DataUriImageIsCachedByContent) {
    const fs::path dir = temp_dir("data_uri");
    const std::vector<unsigned char> png = png_bytes(dir);
    // RFC 4648 base64.
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string b64;
    for (std::size_t i = 0; i < png.size(); i += 3) {
        const unsigned v = (png[i] << 16) | ((i + 1 < png.size() ? png[i + 1] : 0) << 8) |
                           (i + 2 < png.size() ? png[i + 2] : 0);
        b64 += table[(v >> 18) & 63];
        b64 += table[(v >> 12) & 63];
        b64 += i + 1 < png.size() ? table[(v >> 6) & 63] : '=';
        b64 += i + 2 < png.size() ? table[v & 63] : '=';
    }
    test::GltfBuilder b = textured_quad(dir);
    b.model.images[0].bufferView = -1;
    // tinygltf's writer embeds only decoded pixels; so write a placeholder uri and put the data
    // URI into the JSON text.
    b.model.images[0].uri = "placeholder.png";
    tinygltf::TinyGLTF writer;
    ASSERT_TRUE(writer.WriteGltfSceneToFile(&b.model, (dir / "datauri.gltf").string(), false, true,
                                            true, false));
    std::string json;
    {
        std::ifstream text(dir / "datauri.gltf");
        json.assign(std::istreambuf_iterator<char>(text), std::istreambuf_iterator<char>());
    }
    const std::size_t at = json.find("placeholder.png");
    ASSERT_NE(at, std::string::npos);
    json.replace(at, 15, "data:image/png;base64," + b64);
    std::ofstream(dir / "datauri.gltf") << json;
    const GltfAsset a = import_gltf((dir / "datauri.gltf").string());
    const ir::MapEntry* color = a.materials[0].params->find("base_color");
    ASSERT_TRUE(color && color->value->find("file"));
    const std::string cached = color->value->find("file")->value->scalar;
    EXPECT_EQ(fs::path(cached).extension(), ".png");
    std::ifstream in(cached, std::ios::binary);
    EXPECT_EQ((std::vector<unsigned char>{std::istreambuf_iterator<char>(in),
                                          std::istreambuf_iterator<char>()}),
              png);
}

TEST(GltfImport, GpuInstancingDequantizesNormalizedRotations) {
    // EXT_mesh_gpu_instancing's ROTATION may be normalized BYTE or SHORT (its README's table;
    // glTF 2.0 §3.11: f = max(c/32767, −1)). Two instances under a node translated by (0, 0, 5):
    // 180° about y (0, 32767, 0, 0) at (1, 2, 3), and the identity (0, 0, 0, 32767) with scale 2.
    const fs::path dir = temp_dir("gpu_instancing");
    test::GltfBuilder b;
    std::vector<float> p, n, uv;
    std::vector<std::uint16_t> idx;
    test::quad(p, n, uv, idx);
    tinygltf::Node node;
    node.mesh = b.add_mesh(p, n, {}, idx, -1);
    node.translation = {0, 0, 5};
    const std::int16_t q[8] = {0, 32767, 0, 0, 0, 0, 0, 32767};
    const int r = b.add_accessor(b.add_view(q, sizeof q), TINYGLTF_COMPONENT_TYPE_SHORT,
                                 TINYGLTF_TYPE_VEC4, 2);
    b.model.accessors[static_cast<std::size_t>(r)].normalized = true;
    const int t = b.add_floats({1, 2, 3, 0, 0, 0}, TINYGLTF_TYPE_VEC3, 3);
    const int s = b.add_floats({1, 1, 1, 2, 2, 2}, TINYGLTF_TYPE_VEC3, 3);
    node.extensions["EXT_mesh_gpu_instancing"] =
        test::object_value({{"attributes", test::object_value({{"ROTATION", tinygltf::Value(r)},
                                                               {"TRANSLATION", tinygltf::Value(t)},
                                                               {"SCALE", tinygltf::Value(s)}})}});
    b.add_node(node);
    b.use_extension("EXT_mesh_gpu_instancing");
    const std::string file = (dir / "instanced.glb").string();
    ASSERT_TRUE(b.write(file, false, true));
    const GltfAsset a = import_gltf(file);
    EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
    ASSERT_EQ(a.definitions.size(), 1u);
    ASSERT_EQ(a.shapes.size(), 2u);
    // Imath's row-vector matrices: the rows are the images of x, y, z and the translation.
    const Mat4d first(-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 1, 2, 8, 1);
    const Mat4d second(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 5, 1);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(a.shapes[static_cast<std::size_t>(i)].kind, ShapeKind::instance);
        EXPECT_EQ(a.shapes[static_cast<std::size_t>(i)].definition, 0u);
        const Mat4d& m = a.shapes[static_cast<std::size_t>(i)].transform;
        const Mat4d& e = i == 0 ? first : second;
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                EXPECT_NEAR(m[row][col], e[row][col], 1e-12) << i << ": " << row << "," << col;
    }
}
