#pragma once
// Walks a parsed tinygltf model into a GltfAsset: the node hierarchy (glTF 2.0 §3.5), meshes
// (gltf_primitive.cpp), lights and cameras (gltf_walk.cpp), materials (gltf_material.cpp). Every
// index and byte range is checked first; problems go to Diagnostics with their JSON path.
#include "glint/io/gltf_import.h"

#include <tiny_gltf.h>

#include <map>
#include <set>

namespace glint::gltf {

// README "Limits". Depth: the walk recurses once per level (a chain of thousands of nodes
// overflowed the stack); real assets nest a few dozen levels. Paths: a node reached through
// several parents is placed once per path, so a DAG of 2 children per level doubles the
// placements with each level; the count stops the walk before they fill memory.
inline constexpr std::size_t k_max_node_depth = 256;
inline constexpr std::size_t k_max_node_paths = 1'000'000;

// T·R·S (glTF 2.0 §3.5.2) for Imath's row vectors, from a translation (x, y, z), a non-zero
// quaternion (x, y, z, w; normalised here) and a scale; a null part is the identity.
double quaternion_length(const double* xyzw);
Mat4d trs_matrix(const double* translation, const double* rotation, const double* scale);

class Importer {
  public:
    // `stop` (if given) is polled between accessors and every 2^20 elements of a primitive.
    Importer(const tinygltf::Model& model, const std::string& file, Diagnostics& d,
             GltfAsset& asset, const StopToken* stop = nullptr)
        : m_model(model), m_file(file), m_d(d), m_asset(asset), m_stop(stop) {}

    // Checks what tinygltf parses without checking; also run on the partial model tinygltf
    // leaves when it fails, so that its vaguer message is replaced by one with a JSON path.
    void check_structure();
    void run();

  private:
    SourceLoc loc() const { return {m_file, 0, 0}; }
    // Throws the stop (Error(interrupted)) when element `i` starts a new 2^20 and it is set.
    void poll(std::size_t i = 0) const {
        if ((i & 0xFFFFF) == 0 && m_stop) m_stop->check();
    }
    bool check_index(int index, std::size_t size, const std::string& where, const char* what);
    Mat4d local_matrix(const tinygltf::Node& node, const std::string& where);
    // EXT_mesh_gpu_instancing's instance matrices of `node` (gltf_instancing.cpp); empty after
    // an error, which also sets m_over_limit when the count passes the node-path limit.
    std::vector<Mat4d> instance_matrices(const tinygltf::Node& node, const std::string& self);
    void visit(int node, const Mat4d& parent, const std::string& where, std::set<int>& path);
    // The primitives of `mesh` as triangle meshes in mesh space (identity transform).
    std::vector<ShapeDesc> mesh_shapes(int mesh);
    void add_primitive(const tinygltf::Primitive& p, const std::string& where,
                       std::vector<ShapeDesc>& out);
    void place_meshes();
    void add_light(const tinygltf::Node& node, const Mat4d& world, const std::string& where);
    void add_camera(int camera, const Mat4d& world, const std::string& where);

    const tinygltf::Model& m_model;
    const std::string& m_file;
    Diagnostics& m_d;
    GltfAsset& m_asset;
    const StopToken* m_stop;
    // Mesh index -> the world matrices of the nodes that place it, in the order first seen.
    std::vector<int> m_mesh_order;
    std::map<int, std::vector<Mat4d>> m_placements;
    std::size_t m_paths = 0;   // nodes visited, once per path from a root
    bool m_over_limit = false; // a limit was reported: the walk stops
};

} // namespace glint::gltf
