#pragma once
// Test helper: builds small glTF 2.0 models in memory with tinygltf's own types and writes them
// with TinyGLTF::WriteGltfSceneToFile as .gltf (data-URI or separate buffers) or .glb, so that the
// importer is tested on files written by another implementation.
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace glint::test {

// This test process's folder for the files it writes, removed when the process ends.
inline const std::filesystem::path& gltf_temp_root() {
    struct Root {
        std::filesystem::path path;
        ~Root() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Root root{std::filesystem::temp_directory_path() /
                           ("glint-gltf-tests-" + std::to_string(::getpid()))};
    return root.path;
}

struct GltfBuilder {
    tinygltf::Model model;

    GltfBuilder() {
        model.asset.version = "2.0";
        model.buffers.emplace_back();
        model.scenes.emplace_back();
        model.defaultScene = 0;
    }

    // Appends bytes to buffer 0 (4-byte aligned) and returns a new bufferView.
    int add_view(const void* data, std::size_t bytes, int stride = 0) {
        auto& buf = model.buffers[0].data;
        while (buf.size() % 4) buf.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buf.size();
        view.byteLength = bytes;
        view.byteStride = static_cast<std::size_t>(stride);
        const auto* p = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), p, p + bytes);
        model.bufferViews.push_back(view);
        return static_cast<int>(model.bufferViews.size()) - 1;
    }

    int add_accessor(int view, int component_type, int type, std::size_t count,
                     std::vector<double> min = {}, std::vector<double> max = {}) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.byteOffset = 0;
        a.componentType = component_type;
        a.type = type;
        a.count = count;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size()) - 1;
    }

    int add_floats(const std::vector<float>& v, int type, int components) {
        std::vector<double> lo(static_cast<std::size_t>(components), 1e30),
            hi(static_cast<std::size_t>(components), -1e30);
        for (std::size_t i = 0; i < v.size(); ++i) {
            lo[i % components] = std::min(lo[i % components], double(v[i]));
            hi[i % components] = std::max(hi[i % components], double(v[i]));
        }
        const int view = add_view(v.data(), v.size() * sizeof(float));
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, v.size() / components,
                            type == TINYGLTF_TYPE_VEC3 ? lo : std::vector<double>{},
                            type == TINYGLTF_TYPE_VEC3 ? hi : std::vector<double>{});
    }

    int add_indices(const std::vector<std::uint16_t>& idx) {
        const int view = add_view(idx.data(), idx.size() * sizeof(std::uint16_t));
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                            idx.size());
    }

    // A mesh of one triangle primitive; empty normals/uvs/indices are left out.
    int add_mesh(const std::vector<float>& positions, const std::vector<float>& normals,
                 const std::vector<float>& uvs, const std::vector<std::uint16_t>& indices,
                 int material, const std::string& name = {}) {
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        p.attributes["POSITION"] = add_floats(positions, TINYGLTF_TYPE_VEC3, 3);
        if (!normals.empty()) p.attributes["NORMAL"] = add_floats(normals, TINYGLTF_TYPE_VEC3, 3);
        if (!uvs.empty()) p.attributes["TEXCOORD_0"] = add_floats(uvs, TINYGLTF_TYPE_VEC2, 2);
        if (!indices.empty()) p.indices = add_indices(indices);
        p.material = material;
        tinygltf::Mesh mesh;
        mesh.name = name;
        mesh.primitives.push_back(p);
        model.meshes.push_back(mesh);
        return static_cast<int>(model.meshes.size()) - 1;
    }

    // A node in the scene's roots.
    int add_node(tinygltf::Node node, bool root = true) {
        model.nodes.push_back(std::move(node));
        const int index = static_cast<int>(model.nodes.size()) - 1;
        if (root) model.scenes[0].nodes.push_back(index);
        return index;
    }

    int add_material(const std::string& name, std::vector<double> base, double metallic,
                     double roughness) {
        tinygltf::Material m;
        m.name = name;
        m.pbrMetallicRoughness.baseColorFactor = std::move(base);
        m.pbrMetallicRoughness.metallicFactor = metallic;
        m.pbrMetallicRoughness.roughnessFactor = roughness;
        model.materials.push_back(m);
        return static_cast<int>(model.materials.size()) - 1;
    }

    void use_extension(const std::string& name) {
        for (const std::string& e : model.extensionsUsed)
            if (e == name) return;
        model.extensionsUsed.push_back(name);
    }

    // `embed`: buffers as data URIs (ignored for .glb, which keeps them in its BIN chunk).
    bool write(const std::string& path, bool embed, bool binary) {
        if (model.buffers.empty()) {
        } else if (!embed && !binary)
            model.buffers[0].uri = std::filesystem::path(path).stem().string() + ".bin";
        else
            model.buffers[0].uri.clear();
        // A file without binary data has no buffer (an empty one is invalid, §3.6.1).
        if (model.buffers.size() == 1 && model.buffers[0].data.empty()) model.buffers.clear();
        tinygltf::TinyGLTF writer;
        return writer.WriteGltfSceneToFile(&model, path, embed, embed || binary, true, binary);
    }
};

// A unit square in the z = 0 plane, facing +z: 4 vertices, 2 triangles, uv (0,0) at the top left
// corner (−1, 1) as glTF's uv origin is the image's top left (§3.7.2.1).
inline void quad(std::vector<float>& p, std::vector<float>& n, std::vector<float>& uv,
                 std::vector<std::uint16_t>& idx, float half = 1.0f) {
    p = {-half, -half, 0, half, -half, 0, half, half, 0, -half, half, 0};
    n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    uv = {0, 1, 1, 1, 1, 0, 0, 0};
    idx = {0, 1, 2, 0, 2, 3};
}

// An axis-aligned box of half sizes h: 6 faces × 4 vertices with outward normals and a full
// [0, 1]² uv square per face, 12 triangles wound counter-clockwise seen from outside.
inline void box(std::vector<float>& p, std::vector<float>& n, std::vector<float>& uv,
                std::vector<std::uint16_t>& idx, float hx, float hy, float hz) {
    const float faces[6][3][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    const float h[3] = {hx, hy, hz};
    const float corners[4][4] = {{-1, -1, 0, 1}, {1, -1, 1, 1}, {1, 1, 1, 0}, {-1, 1, 0, 0}};
    p.clear(), n.clear(), uv.clear(), idx.clear();
    for (const auto& f : faces) {
        const auto base = static_cast<std::uint16_t>(p.size() / 3);
        for (const auto& c : corners) {
            for (int k = 0; k < 3; ++k) {
                p.push_back(h[k] * (f[0][k] + c[0] * f[1][k] + c[1] * f[2][k]));
                n.push_back(f[0][k]);
            }
            uv.push_back(c[2]);
            uv.push_back(c[3]);
        }
        for (int k : {0, 1, 2, 0, 2, 3}) idx.push_back(static_cast<std::uint16_t>(base + k));
    }
}

inline tinygltf::Value number_value(double v) {
    return tinygltf::Value(v);
}

inline tinygltf::Value object_value(std::map<std::string, tinygltf::Value> m) {
    return tinygltf::Value(tinygltf::Value::Object(m.begin(), m.end()));
}

inline tinygltf::Value array3(double a, double b, double c) {
    return tinygltf::Value(
        tinygltf::Value::Array{tinygltf::Value(a), tinygltf::Value(b), tinygltf::Value(c)});
}

} // namespace glint::test
