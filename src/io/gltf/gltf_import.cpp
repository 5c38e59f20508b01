// glTF 2.0 import: tinygltf parses the file (JSON, GLB chunks, base64 data URIs, external
// buffers); this file checks the structure tinygltf leaves unchecked and walks the node
// hierarchy (glTF 2.0 §3.5) into meshes, lights and cameras.
#include "glint/io/gltf_import.h"

#include "gltf_accessor.h"
#include "gltf_material.h"

#include <Imath/ImathQuat.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace glint {

namespace {

namespace fs = std::filesystem;
using gltf::AccessorRequest;

// tinygltf calls this for every image it reads; the encoded bytes are kept as they are (the
// `image` texture decodes them through OpenImageIO), so tinygltf's own decoder never runs.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// File access for tinygltf: no shell-style path expansion (tinygltf's default runs wordexp), and
// every file asked for but missing is remembered, so that a missing buffer is exit 3.
struct FileWatch {
    std::vector<std::string> missing;
};

bool file_exists(const std::string& path, void* user) {
    // tinygltf also looks in the current folder; glint resolves against the glTF file only (it is
    // given an absolute path, so its own candidates are absolute).
    if (fs::path(path).is_relative()) return false;
    std::error_code ec;
    const bool exists = fs::is_regular_file(path, ec);
    if (!exists) static_cast<FileWatch*>(user)->missing.push_back(path);
    return exists;
}

std::string keep_path(const std::string& path, void*) {
    return path;
}

bool read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (err) *err += "cannot read " + path + "\n";
        return false;
    }
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the importer writes no files\n";
    return false;
}

// tinygltf's messages end in newlines and sometimes hold several lines.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
            line.pop_back();
        if (!line.empty()) lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

bool has_glb_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::string(magic, 4) == "glTF";
}

class Importer {
  public:
    Importer(const tinygltf::Model& model, const std::string& file, Diagnostics& d,
             GltfAsset& asset)
        : m_model(model), m_file(file), m_d(d), m_asset(asset) {}

    void check_structure();
    void run();

  private:
    SourceLoc loc() const { return {m_file, 0, 0}; }
    bool check_index(int index, std::size_t size, const std::string& where, const char* what);
    Mat4d local_matrix(const tinygltf::Node& node, const std::string& where);
    void visit(int node, const Mat4d& parent, const std::string& where, std::set<int>& path);
    void add_mesh(int mesh, const Mat4d& world, const std::string& where);
    void add_primitive(const tinygltf::Primitive& p, const Mat4d& world, const std::string& where);
    void add_light(const tinygltf::Node& node, const Mat4d& world, const std::string& where);
    void add_camera(int camera, const Mat4d& world, const std::string& where);

    const tinygltf::Model& m_model;
    const std::string& m_file;
    Diagnostics& m_d;
    GltfAsset& m_asset;
};

bool Importer::check_index(int index, std::size_t size, const std::string& where,
                           const char* what) {
    if (index >= 0 && static_cast<std::size_t>(index) < size) return true;
    m_d.error(loc(), where + ": " + what + " " + std::to_string(index) +
                         " does not exist (the file has " + std::to_string(size) + ")");
    return false;
}

// Checks what tinygltf parses without checking; also run on the partial model tinygltf leaves
// when it fails, so that its vaguer message is replaced by one with a JSON path.
void Importer::check_structure() {
    gltf::check_buffer_views(m_model, m_file, m_d);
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
    // TRS: M = T·R·S for column vectors (§3.5.2), so S·R·T for Imath's row vectors.
    Mat4d s, r, t;
    if (!n.scale.empty()) {
        if (n.scale.size() != 3 || !finite(n.scale)) {
            m_d.error(loc(), where + "/scale: expected 3 finite numbers");
        } else {
            s.setScale(Vec3d(n.scale[0], n.scale[1], n.scale[2]));
        }
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4 || !finite(n.rotation)) {
            m_d.error(loc(), where + "/rotation: expected a quaternion of 4 finite numbers");
        } else {
            // glTF stores (x, y, z, w); a unit quaternion (§3.5.2), normalised here anyway.
            const double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
            const double len = std::sqrt(x * x + y * y + z * z + w * w);
            if (len == 0.0) {
                m_d.error(loc(), where + "/rotation: zero quaternion (expected a unit one)");
            } else {
                Imath::Quatd q(w / len, x / len, y / len, z / len);
                r = q.toMatrix44();
            }
        }
    }
    if (!n.translation.empty()) {
        if (n.translation.size() != 3 || !finite(n.translation)) {
            m_d.error(loc(), where + "/translation: expected 3 finite numbers");
        } else {
            t.setTranslation(Vec3d(n.translation[0], n.translation[1], n.translation[2]));
        }
    }
    return s * r * t;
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
    for (std::size_t i = 0; i < m_model.materials.size(); ++i)
        m_asset.materials.push_back(
            gltf::map_material(m_model, static_cast<int>(i), m_file, m_asset.warnings, m_d));
}

void Importer::visit(int index, const Mat4d& parent, const std::string& where,
                     std::set<int>& path) {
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
        if (check_index(node.mesh, m_model.meshes.size(), self + "/mesh", "mesh"))
            add_mesh(node.mesh, world, "/meshes/" + std::to_string(node.mesh));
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

void Importer::add_mesh(int mesh, const Mat4d& world, const std::string& where) {
    const auto& prims = m_model.meshes[static_cast<std::size_t>(mesh)].primitives;
    for (std::size_t p = 0; p < prims.size(); ++p)
        add_primitive(prims[p], world, where + "/primitives/" + std::to_string(p));
}

void Importer::add_primitive(const tinygltf::Primitive& p, const Mat4d& world,
                             const std::string& where) {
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
    const std::vector<double> pos =
        gltf::read_accessor(m_model,
                            AccessorRequest{position->second,
                                            where + "/attributes/POSITION",
                                            {TINYGLTF_TYPE_VEC3},
                                            {TINYGLTF_COMPONENT_TYPE_FLOAT}},
                            m_file, m_d);
    if (pos.empty()) return;
    const std::size_t n = pos.size() / 3;
    shape.kind = ShapeKind::mesh;
    shape.loc = loc();
    shape.transform = world;
    for (std::size_t i = 0; i < n; ++i) {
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
        const std::vector<double> nrm =
            gltf::read_accessor(m_model,
                                AccessorRequest{it->second,
                                                where + "/attributes/NORMAL",
                                                {TINYGLTF_TYPE_VEC3},
                                                {TINYGLTF_COMPONENT_TYPE_FLOAT}},
                                m_file, m_d);
        if (!nrm.empty() && nrm.size() != pos.size()) {
            m_d.error(loc(), where + "/attributes/NORMAL: accessor " + std::to_string(it->second) +
                                 " has " + std::to_string(nrm.size() / 3) +
                                 " elements (expected one per POSITION, " + std::to_string(n) +
                                 ")");
        } else if (!nrm.empty()) {
            for (std::size_t i = 0; i < n; ++i) {
                Vec3d v(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
                if (!std::isfinite(v.length()) || v.length() == 0.0) v = Vec3d(0.0, 0.0, 1.0);
                shape.normals.push_back(v.normalized());
            }
        }
    }
    if (auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
        // FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (§3.7.2.1 attribute table).
        const std::vector<double> uv = gltf::read_accessor(
            m_model,
            AccessorRequest{it->second,
                            where + "/attributes/TEXCOORD_0",
                            {TINYGLTF_TYPE_VEC2},
                            {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}},
            m_file, m_d);
        if (!uv.empty() && uv.size() != 2 * n) {
            m_d.error(loc(),
                      where + "/attributes/TEXCOORD_0: accessor " + std::to_string(it->second) +
                          " has " + std::to_string(uv.size() / 2) +
                          " elements (expected one per POSITION, " + std::to_string(n) + ")");
        } else if (std::all_of(uv.begin(), uv.end(), [](double x) { return std::isfinite(x); })) {
            shape.uvs = uv;
        }
    }
    std::vector<std::uint32_t> vertex_order;
    if (p.indices >= 0) {
        const std::vector<double> idx =
            gltf::read_accessor(m_model,
                                AccessorRequest{p.indices,
                                                where + "/indices",
                                                {TINYGLTF_TYPE_SCALAR},
                                                {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}},
                                m_file, m_d);
        for (std::size_t i = 0; i < idx.size(); ++i) {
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
    m_asset.shapes.push_back(std::move(shape));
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

} // namespace

bool is_gltf_file(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

GltfAsset import_gltf(const std::string& path) {
    GltfAsset asset;
    asset.file = path;
    const std::string name = fs::path(path).filename().string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(ErrorKind::missing_file, SourceLoc{path, 0, 0}, "glTF file does not exist");

    tinygltf::TinyGLTF loader;
    FileWatch watch;
    loader.SetFsCallbacks(
        tinygltf::FsCallbacks{&file_exists, &keep_path, &read_file, &refuse_write, &watch});
    loader.SetImageLoader(&keep_encoded_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string absolute = fs::absolute(path, ec).string();
    bool ok = false;
    try {
        ok = has_glb_magic(path) ? loader.LoadBinaryFromFile(&model, &err, &warn, absolute)
                                 : loader.LoadASCIIFromFile(&model, &err, &warn, absolute);
    } catch (const std::exception& e) {
        // tinygltf reports through `err`; its JSON library may still throw on odd input.
        throw Error(ErrorKind::scene, SourceLoc{path, 0, 0},
                    std::string("not a valid glTF file (tinygltf: ") + e.what() + ")");
    }
    Diagnostics d;
    Importer importer(model, path, d, asset);
    if (!ok) {
        // A buffer file that does not exist: tinygltf stops at the first, model.buffers.size().
        for (const std::string& missing : watch.missing) {
            // (A missing image is only a warning to tinygltf; a buffer stops it with this error.)
            if (err.find("File not found") == std::string::npos) continue;
            const std::string where = "/buffers/" + std::to_string(model.buffers.size()) + "/uri";
            throw Error(ErrorKind::missing_file, SourceLoc{path, 0, 0},
                        where + ": \"" + fs::path(missing).filename().string() +
                            "\" does not exist (looked for " + missing + ")");
        }
        importer.check_structure();
        d.throw_if_any();
        std::vector<Diagnostic> list;
        for (const std::string& line : lines_of(err))
            list.push_back(
                {SourceLoc{path, 0, 0}, "not a valid glTF file (tinygltf: " + line + ")"});
        if (list.empty())
            list.push_back({SourceLoc{path, 0, 0}, "not a valid glTF file (tinygltf failed)"});
        throw Error(ErrorKind::scene, list);
    }
    for (const std::string& line : lines_of(warn))
        // tinygltf reports a missing image only as a warning; the material mapping makes it exit 3.
        if (line.find("external 'uri' for image") == std::string::npos)
            asset.warnings.push_back("tinygltf: " + line);

    // glTF 2.0 §3.12: a required extension the loader does not support means the asset cannot be
    // loaded; a used one can be ignored.
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i)
        if (!gltf::is_supported_extension(model.extensionsRequired[i]))
            d.error({path, 0, 0}, "/extensionsRequired/" + std::to_string(i) + ": extension \"" +
                                      model.extensionsRequired[i] + "\" is not supported");
    std::string unsupported;
    for (const std::string& e : model.extensionsUsed)
        if (!gltf::is_supported_extension(e)) unsupported += (unsupported.empty() ? "" : ", ") + e;
    if (!unsupported.empty())
        asset.warnings.push_back("unsupported extensions ignored: " + unsupported);
    d.throw_if_any();

    importer.check_structure();
    d.throw_if_any();
    importer.run();
    d.throw_if_any();
    for (std::string& w : asset.warnings) w = name + ": " + w;
    return asset;
}

} // namespace glint
