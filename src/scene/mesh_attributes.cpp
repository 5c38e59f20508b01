#include "mesh_attributes.h"

#include "number_tuples.h"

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
    const std::size_t count = NumberTuples(*list).size();
    if (count != vertex_count) {
        r.error(key, "wrong count (expected one per vertex, " + std::to_string(vertex_count) +
                         ", got " + std::to_string(count) + ")");
        return nullptr;
    }
    return list;
}

} // namespace

std::vector<Vec3d> read_mesh_normals(ObjectReader& r, std::size_t vertex_count) {
    std::vector<Vec3d> normals;
    const ir::Node* list = per_vertex_list(r, "normals", vertex_count, "[x, y, z] normals");
    if (!list) return normals;
    const NumberTuples t(*list);
    bool ok = true;
    normals.reserve(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Built only for a problem, or for yaml-cpp's nodes.
        auto subject = [&] { return r.subject("normals") + "[" + std::to_string(i) + "]"; };
        if (t.length(i) != 3) { // as read_vec3 reports it
            r.diagnostics().error(t.loc(i), subject() +
                                                ": not a vector (expected a list of 3 numbers, "
                                                "got " +
                                                t.describe(i) + ")");
            ok = false;
            continue;
        }
        Vec3d n;
        bool numbers = true;
        for (std::size_t k = 0; k < 3; ++k) {
            const auto c = t.number(
                i, k, [&] { return subject() + "[" + std::to_string(k) + "]"; }, r.diagnostics());
            if (c)
                n[static_cast<int>(k)] = *c;
            else
                numbers = false;
        }
        if (!numbers) {
            ok = false;
            continue;
        }
        // Components below 1e-150 would underflow when squared for the length.
        if (max_abs_component(n) < 1e-150) {
            r.diagnostics().error(t.loc(i), subject() + ": zero vector (expected a direction)");
            ok = false;
            continue;
        }
        normals.push_back(n / n.length());
    }
    if (!ok) normals.clear();
    return normals;
}

std::vector<double> read_mesh_uvs(ObjectReader& r, std::size_t vertex_count) {
    std::vector<double> uvs;
    const ir::Node* list = per_vertex_list(r, "uvs", vertex_count, "[u, v] pairs");
    if (!list) return uvs;
    const NumberTuples t(*list);
    bool ok = true;
    uvs.reserve(2 * t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Built only for a problem, or for yaml-cpp's nodes.
        auto subject = [&] { return r.subject("uvs") + "[" + std::to_string(i) + "]"; };
        if (t.length(i) != 2) {
            r.diagnostics().error(t.loc(i), subject() +
                                                ": not a uv pair (expected a list of 2 "
                                                "numbers [u, v], got " +
                                                t.describe(i) + ")");
            ok = false;
            continue;
        }
        for (std::size_t k = 0; k < 2; ++k) {
            auto component = [&] { return subject() + "[" + std::to_string(k) + "]"; };
            auto c = t.number(i, k, component, r.diagnostics());
            if (!c) {
                ok = false;
                continue;
            }
            if (std::fabs(*c) > 1e15) {
                r.diagnostics().error(t.loc(i, k),
                                      component() +
                                          ": out of range (expected a number within +-1e+15, "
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
