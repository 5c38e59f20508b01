#include "gltf_walk.h"

#include "gltf_accessor.h"
#include "gltf_material.h"

#include <Imath/ImathQuat.h>

#include <algorithm>
#include <cmath>

namespace glint::gltf {

bool Importer::check_index(int index, std::size_t size, const std::string& where,
                           const char* what) {
    if (index >= 0 && static_cast<std::size_t>(index) < size) return true;
    m_d.error(loc(), where + ": " + what + " " + std::to_string(index) +
                         " does not exist (the file has " + std::to_string(size) + ")");
    return false;
}

void Importer::check_structure() {
    check_buffer_views(m_model, m_file, m_d);
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m) {
        const auto& prims = m_model.meshes[m].primitives;
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const std::string where =
                "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p);
            if (prims[p].indices >= 0)
                check_index(prims[p].indices, m_model.accessors.size(), where + "/indices",
                            "accessor");
        }
    }
}

Mat4d Importer::local_matrix(const tinygltf::Node& n, const std::string& where) {
    // glTF 2.0 §3.5.2: `matrix` is column-major for column vectors; Imath uses row vectors, i.e.
    // the transpose, which has the same 16 numbers in row-major order.
    Mat4d m;
    auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16 || !finite(n.matrix)) {
            m_d.error(loc(), where + "/matrix: expected 16 finite numbers");
            return m;
        }
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n.matrix[static_cast<std::size_t>(i)];
        return m;
    }
    const auto three = [&](const std::vector<double>& v, const char* name) -> const double* {
        if (v.empty()) return nullptr;
        if (v.size() == 3 && finite(v)) return v.data();
        m_d.error(loc(), where + "/" + name + ": expected 3 finite numbers");
        return nullptr;
    };
    const double* s = three(n.scale, "scale");
    const double* t = three(n.translation, "translation");
    const double* r = nullptr;
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4 || !finite(n.rotation))
            m_d.error(loc(), where + "/rotation: expected a quaternion of 4 finite numbers");
        else if (!(quaternion_length(n.rotation.data()) > 0.0))
            m_d.error(loc(), where + "/rotation: zero quaternion (expected a unit one)");
        else
            r = n.rotation.data();
    }
    return trs_matrix(t, r, s);
}

double quaternion_length(const double* q) {
    return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

Mat4d trs_matrix(const double* t, const double* r, const double* s) {
    // TRS: M = T·R·S for column vectors (§3.5.2), so S·R·T for Imath's row vectors. Nodes and
    // EXT_mesh_gpu_instancing's instances share this, so that an instance and a node with the
    // same numbers get the same matrix to the bit.
    Mat4d sm, rm, tm;
    if (s) sm.setScale(Vec3d(s[0], s[1], s[2]));
    if (r) {
        // glTF stores (x, y, z, w); a unit quaternion (§3.5.2), normalised here anyway.
        const double x = r[0], y = r[1], z = r[2], w = r[3];
        const double len = quaternion_length(r);
        const Imath::Quatd q(w / len, x / len, y / len, z / len);
        rm = q.toMatrix44();
    }
    if (t) tm.setTranslation(Vec3d(t[0], t[1], t[2]));
    return sm * rm * tm;
}

void Importer::run() {
    std::vector<int> roots;
    if (!m_model.scenes.empty()) {
        const int scene = m_model.defaultScene >= 0 ? m_model.defaultScene : 0;
        if (!check_index(scene, m_model.scenes.size(), "/scene", "scene")) return;
        const auto& nodes = m_model.scenes[static_cast<std::size_t>(scene)].nodes;
        for (std::size_t i = 0; i < nodes.size(); ++i)
            if (check_index(nodes[i], m_model.nodes.size(),
                            "/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(i),
                            "node"))
                roots.push_back(nodes[i]);
    } else {
        // No scene: every node that is nobody's child is a root (§3.5.1 leaves this open).
        std::vector<bool> child(m_model.nodes.size(), false);
        for (const tinygltf::Node& n : m_model.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < child.size())
                    child[static_cast<std::size_t>(c)] = true;
        for (std::size_t i = 0; i < child.size(); ++i)
            if (!child[i]) roots.push_back(static_cast<int>(i));
    }
    for (int root : roots) {
        std::set<int> path;
        visit(root, Mat4d(), "/nodes/" + std::to_string(root), path);
    }
    if (m_over_limit) return;
    place_meshes();
    for (std::size_t i = 0; i < m_model.materials.size(); ++i)
        m_asset.materials.push_back(
            map_material(m_model, static_cast<int>(i), m_file, m_asset.warnings, m_d));
}

void Importer::visit(int index, const Mat4d& parent, const std::string& where,
                     std::set<int>& path) {
    if (m_over_limit) return;
    if (path.size() >= k_max_node_depth) {
        m_d.error(loc(), where + ": node " + std::to_string(index) +
                             ": the node hierarchy is deeper than " +
                             std::to_string(k_max_node_depth) +
                             " levels (a limit, see the README's \"Limits\")");
        m_over_limit = true;
        return;
    }
    if (++m_paths > k_max_node_paths) {
        m_d.error(loc(), where + ": node " + std::to_string(index) +
                             ": the nodes are placed along more than " +
                             std::to_string(k_max_node_paths) +
                             " paths from the scene's roots (a node with several parents is "
                             "placed once per path; a limit, see the README's \"Limits\")");
        m_over_limit = true;
        return;
    }
    if (!path.insert(index).second) {
        m_d.error(loc(), where + ": node " + std::to_string(index) +
                             " is its own ancestor (the node hierarchy must be a tree, §3.5.1)");
        return;
    }
    const tinygltf::Node& node = m_model.nodes[static_cast<std::size_t>(index)];
    const std::string self = "/nodes/" + std::to_string(index);
    // A node's world matrix is its local one followed by its parent's (§3.5.3).
    const Mat4d world = local_matrix(node, self) * parent;
    if (node.mesh >= 0 || node.mesh < -1) {
        if (check_index(node.mesh, m_model.meshes.size(), self + "/mesh", "mesh")) {
            std::vector<Mat4d>& placements = m_placements[node.mesh];
            if (placements.empty()) m_mesh_order.push_back(node.mesh);
            if (node.extensions.count("EXT_mesh_gpu_instancing")) {
                // WorldPosition = NodeWorldXform · InstanceXform · VertexPosition (the
                // extension's "Transformation Order", column vectors): the instance matrix
                // first for Imath's row vectors.
                for (const Mat4d& instance : instance_matrices(node, self))
                    placements.push_back(instance * world);
                if (m_over_limit) return;
            } else {
                placements.push_back(world);
            }
        }
    } else if (node.extensions.count("EXT_mesh_gpu_instancing")) {
        m_asset.warnings.push_back(self + "/extensions/EXT_mesh_gpu_instancing: ignored on a "
                                          "node without a mesh (the extension defines none)");
    }
    if (node.camera != -1 &&
        check_index(node.camera, m_model.cameras.size(), self + "/camera", "camera"))
        add_camera(node.camera, world, self);
    if (node.extensions.count("KHR_lights_punctual")) add_light(node, world, self);
    if (node.skin >= 0) m_asset.warnings.push_back(self + "/skin: skinning is ignored");
    for (std::size_t c = 0; c < node.children.size(); ++c) {
        const std::string child_where = self + "/children/" + std::to_string(c);
        if (check_index(node.children[c], m_model.nodes.size(), child_where, "node"))
            visit(node.children[c], world, child_where, path);
    }
    path.erase(index);
}

void Importer::add_light(const tinygltf::Node& node, const Mat4d& world, const std::string& where) {
    const tinygltf::Value& ext = node.extensions.at("KHR_lights_punctual");
    const std::string at = where + "/extensions/KHR_lights_punctual/light";
    if (!ext.Has("light") || !ext.Get("light").IsInt()) {
        m_d.error(loc(), at + ": missing or not an integer (expected a light index)");
        return;
    }
    const int index = ext.Get("light").GetNumberAsInt();
    if (!check_index(index, m_model.lights.size(), at, "light")) return;
    const tinygltf::Light& l = m_model.lights[static_cast<std::size_t>(index)];
    GltfLight light;
    light.name = l.name.empty() ? "light" + std::to_string(index) : l.name;
    const std::string self = "/extensions/KHR_lights_punctual/lights/" + std::to_string(index);
    if (l.type == "point") {
        light.type = GltfLightType::point;
    } else if (l.type == "spot") {
        light.type = GltfLightType::spot;
        light.inner_cone = l.spot.innerConeAngle;
        light.outer_cone = l.spot.outerConeAngle;
        if (!(light.inner_cone >= 0.0 && light.inner_cone < light.outer_cone &&
              light.outer_cone <= 1.5707963267948966)) {
            m_d.error(loc(), self + "/spot: cone angles out of range (expected 0 <= "
                                    "innerConeAngle < outerConeAngle <= pi/2)");
            return;
        }
    } else if (l.type == "directional") {
        light.type = GltfLightType::directional;
    } else {
        m_d.error(loc(), self + "/type: unknown light type \"" + l.type +
                             "\" (expected directional, point or spot)");
        return;
    }
    for (std::size_t i = 0; i < 3 && i < l.color.size(); ++i)
        light.color[static_cast<int>(i)] = static_cast<float>(std::clamp(l.color[i], 0.0, 1e6));
    if (!(l.intensity >= 0.0 && l.intensity < 1e15)) {
        m_d.error(loc(), self + "/intensity: out of range (expected a finite number >= 0)");
        return;
    }
    light.intensity = l.intensity;
    if (l.range > 0.0)
        m_asset.warnings.push_back(self + "/range: ignored (glint lights have no cut-off)");
    world.multVecMatrix(Vec3d(0.0), light.position);
    world.multDirMatrix(Vec3d(0.0, 0.0, -1.0), light.direction);
    if (!(light.direction.length() > 0.0)) {
        m_d.error(loc(), where + ": the node's transform is singular (the light has no direction)");
        return;
    }
    light.direction.normalize();
    m_asset.lights.push_back(light);
}

void Importer::add_camera(int index, const Mat4d& world, const std::string& where) {
    const tinygltf::Camera& c = m_model.cameras[static_cast<std::size_t>(index)];
    const std::string self = "/cameras/" + std::to_string(index);
    GltfCamera cam;
    cam.name = c.name.empty() ? "camera" + std::to_string(index) : c.name;
    CameraDesc& d = cam.camera;
    // §3.10.1: the camera looks down its node's −Z with +Y up, right-handed, as glint's
    // camera (forward × up = right).
    world.multVecMatrix(Vec3d(0.0), d.position);
    Vec3d forward, up;
    world.multDirMatrix(Vec3d(0.0, 0.0, -1.0), forward);
    world.multDirMatrix(Vec3d(0.0, 1.0, 0.0), up);
    if (!(forward.length() > 0.0) || !(up.length() > 0.0) ||
        forward.normalized().cross(up.normalized()).length() < 1e-9) {
        m_d.error(loc(), where + ": the camera node's transform is singular");
        return;
    }
    d.look_at = d.position + forward.normalized();
    d.up = up.normalized();
    if (c.type == "perspective") {
        // §3.10.2: yfov is the vertical field of view in radians; aspectRatio optional.
        const double fov = c.perspective.yfov * 180.0 / 3.14159265358979323846;
        if (!(fov > 0.0 && fov < 180.0)) {
            m_d.error(loc(), self + "/perspective/yfov: out of range (expected radians in "
                                    "(0, pi))");
            return;
        }
        d.type = CameraType::perspective;
        d.fov_degrees = fov;
        if (c.perspective.aspectRatio > 0.0 && std::isfinite(c.perspective.aspectRatio))
            d.aspect = c.perspective.aspectRatio;
    } else if (c.type == "orthographic") {
        // §3.10.3: xmag and ymag are half the view's width and height.
        const double xmag = c.orthographic.xmag, ymag = c.orthographic.ymag;
        if (!(ymag > 0.0 && ymag < 1e15 && xmag > 0.0 && xmag < 1e15)) {
            m_d.error(loc(), self + "/orthographic: xmag and ymag out of range (expected "
                                    "positive numbers)");
            return;
        }
        d.type = CameraType::orthographic;
        d.height = 2.0 * ymag;
        d.aspect = xmag / ymag;
    } else {
        m_d.error(loc(), self + "/type: unknown camera type \"" + c.type +
                             "\" (expected perspective or orthographic)");
        return;
    }
    m_asset.cameras.push_back(cam);
}

} // namespace glint::gltf
