#include "mesh_attributes.h"

#include <cmath>
#include <string>

namespace glint {

namespace {

// The list under `key`, or nullptr (absent, or reported as not a list / wrong length).
const ir::Node* per_vertex_list(ObjectReader& r, const std::string& key, std::size_t vertex_count,
                                const char* what) {
    const ir::Node* list = r.get(key);
    if (!list) return nullptr;
    if (list->kind != ir::NodeKind::sequence) {
        r.error(key, std::string("not a list (expected a list of ") + what + ", got " +
                         list->describe() + ")");
        return nullptr;
    }
    if (list->items.size() != vertex_count) {
        r.error(key, "wrong count (expected one per vertex, " + std::to_string(vertex_count) +
                         ", got " + std::to_string(list->items.size()) + ")");
        return nullptr;
    }
    return list;
}

} // namespace

std::vector<Vec3d> read_mesh_normals(ObjectReader& r, std::size_t vertex_count) {
    std::vector<Vec3d> normals;
    const ir::Node* list = per_vertex_list(r, "normals", vertex_count, "[x, y, z] normals");
    if (!list) return normals;
    bool ok = true;
    for (std::size_t i = 0; i < list->items.size(); ++i) {
        const std::string subject = r.subject("normals") + "[" + std::to_string(i) + "]";
        auto n = read_vec3(*list->items[i], subject, r.diagnostics());
        if (!n) {
            ok = false;
            continue;
        }
        // Components below 1e-150 would underflow when squared for the length.
        if (max_abs_component(*n) < 1e-150) {
            r.diagnostics().error(list->items[i]->loc,
                                  subject + ": zero vector (expected a direction)");
            ok = false;
            continue;
        }
        normals.push_back(*n / n->length());
    }
    if (!ok) normals.clear();
    return normals;
}

std::vector<double> read_mesh_uvs(ObjectReader& r, std::size_t vertex_count) {
    std::vector<double> uvs;
    const ir::Node* list = per_vertex_list(r, "uvs", vertex_count, "[u, v] pairs");
    if (!list) return uvs;
    bool ok = true;
    for (std::size_t i = 0; i < list->items.size(); ++i) {
        const ir::Node& item = *list->items[i];
        const std::string subject = r.subject("uvs") + "[" + std::to_string(i) + "]";
        if (item.kind != ir::NodeKind::sequence || item.items.size() != 2) {
            r.diagnostics().error(item.loc, subject +
                                                ": not a uv pair (expected a list of 2 "
                                                "numbers [u, v], got " +
                                                item.describe() + ")");
            ok = false;
            continue;
        }
        for (int k = 0; k < 2; ++k) {
            auto c = read_number(*item.items[k], subject + "[" + std::to_string(k) + "]",
                                 r.diagnostics());
            if (!c) {
                ok = false;
                continue;
            }
            if (std::fabs(*c) > 1e15) {
                r.diagnostics().error(item.items[k]->loc,
                                      subject + "[" + std::to_string(k) +
                                          "]: out of range (expected a number within +-1e+15, "
                                          "got " +
                                          format_number(*c) + ")");
                ok = false;
                continue;
            }
            uvs.push_back(*c);
        }
    }
    if (!ok) uvs.clear();
    return uvs;
}

} // namespace glint
