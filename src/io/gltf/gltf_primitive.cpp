// glTF mesh primitives (glTF 2.0 §3.7.2) -> glint triangle meshes.
#include "gltf_walk.h"

#include "gltf_accessor.h"

#include <algorithm>
#include <cmath>

namespace glint::gltf {

std::vector<ShapeDesc> Importer::mesh_shapes(int mesh) {
    std::vector<ShapeDesc> out;
    const auto& prims = m_model.meshes[static_cast<std::size_t>(mesh)].primitives;
    const std::string where = "/meshes/" + std::to_string(mesh) + "/primitives/";
    for (std::size_t p = 0; p < prims.size(); ++p)
        add_primitive(prims[p], where + std::to_string(p), out);
    return out;
}

// One mesh placed once: its primitives carry the node's world matrix. Placed several times: a
// definition placed by instances (glTF 2.0 §3.7.1: "a mesh may be instantiated by several
// nodes").
void Importer::place_meshes() {
    for (int mesh : m_mesh_order) {
        std::vector<ShapeDesc> shapes = mesh_shapes(mesh);
        if (shapes.empty()) continue;
        const std::vector<Mat4d>& worlds = m_placements[mesh];
        if (worlds.size() == 1) {
            for (ShapeDesc& s : shapes) {
                s.transform = worlds.front();
                m_asset.shapes.push_back(std::move(s));
            }
            continue;
        }
        DefinitionDesc def;
        def.name = "/meshes/" + std::to_string(mesh);
        def.loc = loc();
        def.shapes = std::move(shapes);
        const auto index = static_cast<std::uint32_t>(m_asset.definitions.size());
        m_asset.definitions.push_back(std::move(def));
        for (const Mat4d& world : worlds) {
            ShapeDesc instance;
            instance.kind = ShapeKind::instance;
            instance.loc = loc();
            instance.definition = index;
            instance.transform = world;
            m_asset.shapes.push_back(std::move(instance));
        }
    }
}

namespace {

// Component types of the attributes glint reads: the core table (glTF 2.0 §3.7.2.1), or with
// KHR_mesh_quantization ("Extending Mesh Attributes") also integers, normalized (§3.11) or not,
// for POSITION and TEXCOORD_n, and normalized BYTE / SHORT for NORMAL. The normalized flag
// is read_accessor's business; NORMAL's is checked below.
struct AttributeTypes {
    std::vector<int> position, normal, texcoord;
};

AttributeTypes attribute_types(const tinygltf::Model& model) {
    const bool quantized = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                                     "KHR_mesh_quantization") != model.extensionsUsed.end();
    constexpr int f = TINYGLTF_COMPONENT_TYPE_FLOAT, b = TINYGLTF_COMPONENT_TYPE_BYTE,
                  ub = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, s = TINYGLTF_COMPONENT_TYPE_SHORT,
                  us = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    if (!quantized) return {{f}, {f}, {f, ub, us}};
    return {{f, b, ub, s, us}, {f, b, s}, {f, b, ub, s, us}};
}

} // namespace

void Importer::add_primitive(const tinygltf::Primitive& p, const std::string& where,
                             std::vector<ShapeDesc>& out) {
    // Modes (§3.7.2.1): triangles, strips and fans become triangles; points and lines have no
    // area for a ray to hit and are skipped with a warning.
    if (p.mode == TINYGLTF_MODE_POINTS || p.mode == TINYGLTF_MODE_LINE ||
        p.mode == TINYGLTF_MODE_LINE_LOOP || p.mode == TINYGLTF_MODE_LINE_STRIP) {
        m_asset.warnings.push_back(where + "/mode: points and lines are skipped (" +
                                   std::to_string(p.mode) + ")");
        return;
    }
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        p.mode != TINYGLTF_MODE_TRIANGLE_FAN && p.mode != -1) {
        m_d.error(loc(), where + "/mode: " + std::to_string(p.mode) +
                             " is not a primitive mode (expected 0 to 6)");
        return;
    }
    const std::size_t errors = m_d.list().size();
    ShapeDesc shape;
    if (p.material >= 0 || p.material < -1) {
        if (check_index(p.material, m_model.materials.size(), where + "/material", "material"))
            shape.material = static_cast<std::uint32_t>(p.material) + 1;
    }
    auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) {
        m_d.error(loc(), where + "/attributes: has no POSITION");
        return;
    }
    const AttributeTypes types = attribute_types(m_model);
    const std::vector<double> pos = read_accessor(
        m_model,
        AccessorRequest{
            position->second, where + "/attributes/POSITION", {TINYGLTF_TYPE_VEC3}, types.position},
        m_file, m_d);
    poll();
    if (pos.empty()) return;
    const std::size_t n = pos.size() / 3;
    shape.kind = ShapeKind::mesh;
    shape.loc = loc();
    for (std::size_t i = 0; i < n; ++i) {
        poll(i);
        const Vec3d v(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        // glint's coordinate limit (validate.cpp); NaN fails the comparison too.
        if (!(std::fabs(v.x) <= 1e15 && std::fabs(v.y) <= 1e15 && std::fabs(v.z) <= 1e15)) {
            m_d.error(loc(), where + "/attributes/POSITION: element " + std::to_string(i) +
                                 " of accessor " + std::to_string(position->second) +
                                 " is not a finite coordinate within +-1e+15 (" +
                                 std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
                                 std::to_string(v.z) + ")");
            return;
        }
        shape.vertices.push_back(v);
    }
    if (auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
        const std::vector<double> nrm = read_accessor(
            m_model,
            AccessorRequest{
                it->second, where + "/attributes/NORMAL", {TINYGLTF_TYPE_VEC3}, types.normal},
            m_file, m_d);
        poll();
        const tinygltf::Accessor* a =
            nrm.empty() ? nullptr : &m_model.accessors[static_cast<std::size_t>(it->second)];
        if (a && a->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a->normalized) {
            m_d.error(loc(), where + "/attributes/NORMAL: accessor " + std::to_string(it->second) +
                                 " has integer components that are not normalized "
                                 "(KHR_mesh_quantization)");
        } else if (!nrm.empty() && nrm.size() != pos.size()) {
            m_d.error(loc(), where + "/attributes/NORMAL: accessor " + std::to_string(it->second) +
                                 " has " + std::to_string(nrm.size() / 3) +
                                 " elements (expected one per POSITION, " + std::to_string(n) +
                                 ")");
        } else if (!nrm.empty()) {
            for (std::size_t i = 0; i < n; ++i) {
                poll(i);
                Vec3d v(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
                if (!std::isfinite(v.length()) || v.length() == 0.0) v = Vec3d(0.0, 0.0, 1.0);
                shape.normals.push_back(v.normalized());
            }
        }
    }
    if (auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
        // FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (§3.7.2.1 attribute table); more
        // with KHR_mesh_quantization.
        const std::vector<double> uv = read_accessor(
            m_model,
            AccessorRequest{
                it->second, where + "/attributes/TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, types.texcoord},
            m_file, m_d);
        poll();
        if (!uv.empty() && uv.size() != 2 * n) {
            m_d.error(loc(),
                      where + "/attributes/TEXCOORD_0: accessor " + std::to_string(it->second) +
                          " has " + std::to_string(uv.size() / 2) +
                          " elements (expected one per POSITION, " + std::to_string(n) + ")");
        } else if (std::all_of(uv.begin(), uv.end(), [](double x) { return std::isfinite(x); })) {
            shape.uvs = uv;
        }
    }
    if (auto it = p.attributes.find("COLOR_0"); it != p.attributes.end()) {
        // VEC3 or VEC4 (alpha not used), FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT,
        // linear (§3.7.2.1 attribute table); it multiplies the base colour.
        int components = 0;
        const std::vector<double> c = read_accessor(
            m_model,
            AccessorRequest{it->second,
                            where + "/attributes/COLOR_0",
                            {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                            {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}},
            m_file, m_d, &components);
        poll();
        if (!c.empty() && c.size() != static_cast<std::size_t>(components) * n) {
            m_d.error(loc(), where + "/attributes/COLOR_0: accessor " + std::to_string(it->second) +
                                 " has " + std::to_string(c.size() / components) +
                                 " elements (expected one per POSITION, " + std::to_string(n) +
                                 ")");
        } else if (!c.empty()) {
            for (std::size_t i = 0; i < n; ++i)
                for (int k = 0; k < 3; ++k) {
                    const double x = c[i * static_cast<std::size_t>(components) + k];
                    shape.colors.push_back(std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 1.0);
                }
        }
    }
    std::vector<std::uint32_t> vertex_order;
    if (p.indices >= 0) {
        const std::vector<double> idx =
            read_accessor(m_model,
                          AccessorRequest{p.indices,
                                          where + "/indices",
                                          {TINYGLTF_TYPE_SCALAR},
                                          {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}},
                          m_file, m_d);
        for (std::size_t i = 0; i < idx.size(); ++i) {
            poll(i);
            if (idx[i] >= static_cast<double>(n)) {
                m_d.error(loc(), where + "/indices: index " +
                                     std::to_string(static_cast<unsigned long long>(idx[i])) +
                                     " at element " + std::to_string(i) + " of accessor " +
                                     std::to_string(p.indices) +
                                     " is out of range (the primitive has " + std::to_string(n) +
                                     " vertices)");
                return;
            }
            vertex_order.push_back(static_cast<std::uint32_t>(idx[i]));
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) vertex_order.push_back(static_cast<std::uint32_t>(i));
    }
    if (m_d.list().size() != errors) return;
    const std::size_t k = vertex_order.size();
    if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Triangle i is (i, i+1+(i%2), i+2-(i%2)), keeping the winding (§3.7.2.1).
        for (std::size_t i = 0; i + 2 < k; ++i)
            for (std::size_t j : {i, i + 1 + (i % 2), i + 2 - (i % 2)})
                shape.indices.push_back(vertex_order[j]);
    } else if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        // Triangle i is (i+1, i+2, 0) (§3.7.2.1).
        for (std::size_t i = 0; i + 2 < k; ++i)
            for (std::size_t j : {i + 1, i + 2, std::size_t(0)})
                shape.indices.push_back(vertex_order[j]);
    } else {
        if (k % 3 != 0)
            m_asset.warnings.push_back(where + ": " + std::to_string(k) +
                                       " indices is not a multiple of 3; the last " +
                                       std::to_string(k % 3) + " are ignored");
        shape.indices.assign(vertex_order.begin(),
                             vertex_order.begin() + static_cast<std::ptrdiff_t>(k - k % 3));
    }
    if (shape.indices.empty()) {
        m_asset.warnings.push_back(where + ": no triangles; skipped");
        return;
    }
    if (!p.targets.empty())
        m_asset.warnings.push_back(where + "/targets: morph targets are ignored");
    out.push_back(std::move(shape));
}

} // namespace glint::gltf
