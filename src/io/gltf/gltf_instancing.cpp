// EXT_mesh_gpu_instancing (github.com/KhronosGroup/glTF, extensions/2.0/Vendor/
// EXT_mesh_gpu_instancing/README.md): a node places its mesh once per instance, at
// NodeWorldXform · InstanceXform with InstanceXform = T·R·S ("Transformation Order"). Each
// instance becomes one placement of the mesh, so place_meshes makes the mesh one definition
// placed by Embree instances, as for a mesh placed by several nodes.
#include "gltf_walk.h"

#include "gltf_accessor.h"

#include <algorithm>
#include <cmath>

namespace glint::gltf {

namespace {

constexpr const char* k_instancing = "EXT_mesh_gpu_instancing";

} // namespace

std::vector<Mat4d> Importer::instance_matrices(const tinygltf::Node& node,
                                               const std::string& self) {
    const std::string at = self + "/extensions/" + k_instancing;
    const tinygltf::Value& ext = node.extensions.at(k_instancing);
    if (!ext.IsObject() || !ext.Has("attributes") || !ext.Get("attributes").IsObject()) {
        m_d.error(loc(), at + "/attributes: missing or not an object");
        return {};
    }
    const tinygltf::Value& attributes = ext.Get("attributes");
    // The README's attribute table: TRANSLATION and SCALE FLOAT VEC3; ROTATION VEC4, FLOAT or
    // normalized BYTE / SHORT. Names starting with "_" are the application's (not read).
    struct Attribute {
        const char* name;
        int type;
        std::vector<int> components;
        std::vector<double> values;
    };
    Attribute attrs[] = {
        {"TRANSLATION", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, {}},
        {"ROTATION",
         TINYGLTF_TYPE_VEC4,
         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
          TINYGLTF_COMPONENT_TYPE_SHORT},
         {}},
        {"SCALE", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, {}},
    };
    const std::size_t errors = m_d.list().size();
    std::size_t count = 0;
    const char* first = nullptr;
    for (Attribute& a : attrs) {
        if (!attributes.Has(a.name)) continue;
        const std::string where = at + "/attributes/" + a.name;
        const tinygltf::Value& v = attributes.Get(a.name);
        if (!v.IsInt()) {
            m_d.error(loc(), where + ": not an integer (expected an accessor index)");
            continue;
        }
        const int accessor = v.GetNumberAsInt();
        // README "Limits": every instance is a placement, counted with the node paths, and
        // checked before the accessor is read (its count alone could ask for gigabytes).
        if (accessor >= 0 && static_cast<std::size_t>(accessor) < m_model.accessors.size() &&
            m_model.accessors[static_cast<std::size_t>(accessor)].count >
                k_max_node_paths - std::min(m_paths, k_max_node_paths)) {
            m_d.error(loc(), where + ": accessor " + std::to_string(accessor) + " has " +
                                 std::to_string(
                                     m_model.accessors[static_cast<std::size_t>(accessor)].count) +
                                 " instances; with the nodes placed so far that is more than " +
                                 std::to_string(k_max_node_paths) +
                                 " placements (a limit, see the README's \"Limits\")");
            m_over_limit = true;
            return {};
        }
        int components = 0;
        a.values = read_accessor(m_model, AccessorRequest{accessor, where, {a.type}, a.components},
                                 m_file, m_d, &components);
        if (a.values.empty()) continue;
        const tinygltf::Accessor& acc = m_model.accessors[static_cast<std::size_t>(accessor)];
        if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !acc.normalized) {
            m_d.error(loc(), where + ": accessor " + std::to_string(accessor) +
                                 " has integer components that are not normalized "
                                 "(expected FLOAT, or normalized BYTE or SHORT)");
            continue;
        }
        const std::size_t n = a.values.size() / static_cast<std::size_t>(components);
        if (first && n != count) {
            m_d.error(loc(), where + ": accessor " + std::to_string(accessor) + " has " +
                                 std::to_string(n) + " elements, " + first + " has " +
                                 std::to_string(count) +
                                 " (all attributes of a node must have the same count)");
            continue;
        }
        for (std::size_t i = 0; i < a.values.size(); ++i)
            if (!std::isfinite(a.values[i])) {
                m_d.error(loc(), where + ": element " +
                                     std::to_string(i / static_cast<std::size_t>(components)) +
                                     " of accessor " + std::to_string(accessor) + " is not finite");
                break;
            }
        if (!first) first = a.name, count = n;
    }
    if (m_d.list().size() != errors) return {};
    if (!first) {
        // No transform attribute: the README gives no instance count, so the node places its
        // mesh once, as without the extension.
        m_asset.warnings.push_back(at + "/attributes: no TRANSLATION, ROTATION or SCALE; the "
                                        "mesh is placed once by its node");
        return {Mat4d()};
    }
    const std::vector<double>&t = attrs[0].values, &r = attrs[1].values, &s = attrs[2].values;
    for (std::size_t i = 0; i < r.size() / 4; ++i)
        if (!(quaternion_length(&r[4 * i]) > 0.0)) {
            m_d.error(loc(), at + "/attributes/ROTATION: element " + std::to_string(i) +
                                 " is a zero quaternion (expected a unit one)");
            return {};
        }
    m_paths += count;
    std::vector<Mat4d> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(trs_matrix(t.empty() ? nullptr : &t[3 * i], r.empty() ? nullptr : &r[4 * i],
                                 s.empty() ? nullptr : &s[3 * i]));
    return out;
}

} // namespace glint::gltf
