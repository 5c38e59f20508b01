#include "validate_spheres.h"

#include "fast_lists.h"
#include "glint/scene/sphere_array.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

namespace glint {

namespace fs = std::filesystem;

namespace {

// A scene of a million broken spheres reports the first few, not a million lines.
constexpr std::size_t k_max_reported = 10;

const char* const k_axis[3] = {"x", "y", "z"};

std::string coordinate_problem(const char* name, double v, double max_coordinate) {
    if (std::fabs(v) <= max_coordinate) return "";
    if (std::isnan(v)) return std::string(name) + " is NaN (expected a finite number)";
    if (!(std::fabs(v) <= max_coordinate))
        return std::string(name) + " " + format_number(v) +
               " is out of range (expected a coordinate within +-" + format_number(max_coordinate) +
               ")";
    return "";
}

std::string radius_problem(double r, double max_coordinate) {
    if (r > 0.0 && r <= max_coordinate) return ""; // the common case builds no text
    const std::string expected =
        " (expected a number > 0 and <= " + format_number(max_coordinate) + ")";
    if (std::isnan(r)) return "radius is NaN" + expected;
    if (r < 0.0) return "radius " + format_number(r) + " is negative" + expected;
    if (r == 0.0) return "radius 0 is zero" + expected;
    if (r > max_coordinate) return "radius " + format_number(r) + " is out of range" + expected;
    return "";
}

// Counts the problems of one array and reports the first k_max_reported of them.
struct Reporter {
    Diagnostics& diagnostics;
    std::size_t count = 0;
    void error(const SourceLoc& loc, const std::string& message) {
        if (count++ < k_max_reported) diagnostics.error(loc, message);
    }
    void finish(const SourceLoc& loc, const std::string& subject) {
        if (count > k_max_reported)
            diagnostics.error(loc, subject + ": " + std::to_string(count - k_max_reported) +
                                       " more problems not listed (" + std::to_string(count) +
                                       " in all)");
    }
};

std::size_t list_size(const ir::Node& list) {
    return is_fast_list(list) ? fast_list_size(list) : list.items.size();
}

// The place of item k of a flat list, whether yaml-cpp or the fast reader (fast_lists.h) read it.
SourceLoc loc_at(const ir::Node& list, std::size_t k) {
    return is_fast_list(list) ? fast_list_loc(list, k) : list.items[k]->loc;
}

// centers: [x0, y0, z0, x1, ...] or [[x0, y0, z0], ...]; radii: [r0, r1, ...] or radius: r.
void read_inline(ObjectReader& r, double max_coordinate, std::vector<double>& out) {
    Diagnostics& d = r.diagnostics();
    const ir::Node* centers = r.get("centers");
    const ir::Node* radii = r.get("radii");
    const bool has_radius = r.has("radius");
    const double radius = r.positive_number("radius", 1.0, max_coordinate);
    if (!centers) {
        r.error("centers", "missing (expected a list of x, y, z numbers, or a side-car in "
                           "\"data\")");
        return;
    }
    if (centers->kind != ir::NodeKind::sequence || list_size(*centers) == 0) {
        r.error("centers",
                "not a list of centres (expected [x, y, z, ...] or [[x, y, z], ...], got " +
                    centers->describe() + ")");
        return;
    }
    if (radii && has_radius) {
        r.error("radii", "not allowed with \"radius\" (expected one of radii or radius)");
        return;
    }
    const std::string csubject = r.subject("centers");
    Reporter report{d};
    // The values of a flat list, or of a list of triples, as (node, value) in order.
    const bool nested =
        !is_fast_list(*centers) && centers->items.front()->kind == ir::NodeKind::sequence;
    const std::size_t n = nested ? centers->items.size() : list_size(*centers) / 3;
    if (!nested && list_size(*centers) % 3 != 0) {
        r.error("centers", "not a whole number of centres (expected 3 numbers per sphere, got " +
                               std::to_string(list_size(*centers)) + ")");
        return;
    }
    if (radii && (radii->kind != ir::NodeKind::sequence || list_size(*radii) != n)) {
        r.error("radii", "not one radius per centre (expected a list of " + std::to_string(n) +
                             " numbers, got " + radii->describe() + ")");
        return;
    }
    out.resize(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        auto sphere_text = [i] { return "sphere " + std::to_string(i) + ": "; };
        const ir::Node* coordinate[3] = {nullptr, nullptr, nullptr};
        if (nested) {
            const ir::Node& triple = *centers->items[i];
            const std::string subject = csubject + "[" + std::to_string(i) + "]";
            if (triple.kind != ir::NodeKind::sequence || triple.items.size() != 3) {
                report.error(triple.loc, subject + ": not a centre (expected [x, y, z], got " +
                                             triple.describe() + ")");
                continue;
            }
            for (int k = 0; k < 3; ++k) coordinate[k] = triple.items[k].get();
        }
        for (int k = 0; k < 3; ++k) {
            const std::size_t at = nested ? i : 3 * i + k;
            // Subjects are built only for a problem: a million spheres would build 4 million.
            auto subject = [&] {
                return csubject + "[" + std::to_string(at) + "]" +
                       (nested ? "[" + std::to_string(k) + "]" : "");
            };
            Diagnostics local;
            const auto v = nested ? read_number(*coordinate[k], subject(), local)
                           : is_fast_list(*centers)
                               ? std::optional<double>(fast_list_value(*centers, at))
                               : read_number(*centers->items[at], subject(), local);
            if (!v) {
                report.error(local.list().front().loc, local.list().front().message);
                continue;
            }
            const std::string problem = coordinate_problem(k_axis[k], *v, max_coordinate);
            if (!problem.empty())
                report.error(nested ? coordinate[k]->loc : loc_at(*centers, at),
                             subject() + ": " + sphere_text() + problem);
            out[4 * i + k] = *v;
        }
        out[4 * i + 3] = radius;
        if (!radii) continue;
        auto subject = [&] { return r.subject("radii") + "[" + std::to_string(i) + "]"; };
        Diagnostics local;
        const auto v = is_fast_list(*radii) ? std::optional<double>(fast_list_value(*radii, i))
                                            : read_number(*radii->items[i], subject(), local);
        if (!v) {
            report.error(local.list().front().loc, local.list().front().message);
            continue;
        }
        const std::string problem = radius_problem(*v, max_coordinate);
        if (!problem.empty())
            report.error(loc_at(*radii, i), subject() + ": " + sphere_text() + problem);
        out[4 * i + 3] = *v;
    }
    report.finish(r.loc("centers"), csubject);
}

// data: FILE (relative to the scene file that names it), layout: [x, y, z, r] or [x, y, z]
// with radius: r, and optionally count: N to check the file against.
void read_sidecar(ObjectReader& r, double max_coordinate, std::vector<double>& out,
                  std::vector<std::string>& input_files) {
    Diagnostics& d = r.diagnostics();
    const auto file = r.required_string("data");
    bool with_radius = true;
    if (const ir::Node* layout = r.get("layout")) {
        std::string text;
        if (layout->kind == ir::NodeKind::sequence)
            for (const auto& item : layout->items)
                text += (text.empty() ? "" : ", ") +
                        (item->kind == ir::NodeKind::scalar ? item->scalar : "?");
        if (text == "x, y, z")
            with_radius = false;
        else if (text != "x, y, z, r")
            r.error("layout", "unknown layout (expected [x, y, z, r] or [x, y, z], got " +
                                  (layout->kind == ir::NodeKind::sequence ? "[" + text + "]"
                                                                          : layout->describe()) +
                                  ")");
    }
    const bool has_radius = r.has("radius");
    const double radius = r.positive_number("radius", 1.0, max_coordinate);
    if (with_radius && has_radius)
        r.error("radius", "not allowed with layout [x, y, z, r] (the side-car holds the radii; "
                          "expected layout [x, y, z])");
    const bool has_count = r.has("count");
    const double count = r.number("count", 0.0, 1.0, 4294967295.0);
    if (has_count && std::floor(count) != count) r.error("count", "not an integer");
    if (!file || !d.empty()) return;
    fs::path path(*file);
    if (path.is_relative()) path = fs::path(r.node().loc.file).parent_path() / path;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(ErrorKind::missing_file, r.loc("data"),
                    r.subject("data") + ": side-car \"" + path.string() + "\" does not exist");
    input_files.push_back(fs::weakly_canonical(path, ec).string());
    const std::size_t stride = with_radius ? 4 : 3;
    const std::string subject = r.subject("data") + ": " + *file;
    std::string problem = read_sphere_sidecar(path.string(), stride, out);
    const std::size_t n = out.size() / stride;
    if (problem.empty() && has_count && static_cast<double>(n) != count)
        problem = "holds " + std::to_string(n) + " spheres (expected \"count\" " +
                  format_number(count) + ", " + format_number(count * double(stride * 8)) +
                  " bytes)";
    if (problem.empty() && n > 4294967295u)
        problem = "holds " + std::to_string(n) + " spheres (expected at most 4294967295)";
    if (!problem.empty()) {
        d.error(r.loc("data"), subject + ": " + problem);
        out.clear();
        return;
    }
    if (!with_radius) {
        // x, y, z → x, y, z, r in place, from the back so that nothing is overwritten unread.
        out.resize(4 * n);
        for (std::size_t i = n; i-- > 0;) {
            for (int k = 2; k >= 0; --k) out[4 * i + k] = out[3 * i + k];
            out[4 * i + 3] = radius;
        }
    }
    Reporter report{d};
    for (std::size_t i = 0; i < n; ++i) {
        const std::string why = sphere_problem(&out[4 * i], max_coordinate);
        if (!why.empty())
            report.error(r.loc("data"), subject + ": sphere " + std::to_string(i) + ": " + why);
    }
    report.finish(r.loc("data"), subject);
}

} // namespace

std::string sphere_problem(const double* xyzr, double max_coordinate) {
    for (int k = 0; k < 3; ++k) {
        std::string p = coordinate_problem(k_axis[k], xyzr[k], max_coordinate);
        if (!p.empty()) return p;
    }
    return radius_problem(xyzr[3], max_coordinate);
}

void read_sphere_array(ObjectReader& r, double max_coordinate, ShapeDesc& shape,
                       std::vector<std::string>& input_files) {
    shape.kind = ShapeKind::sphere; // with vertices and uvs: an array (sphere_array.h)
    auto data = std::make_shared<std::vector<double>>();
    const std::size_t before = r.diagnostics().list().size();
    if (r.has("data")) {
        if (r.has("centers") || r.has("radii"))
            r.error(r.has("centers") ? "centers" : "radii",
                    "not allowed with \"data\" (expected the spheres inline or in a side-car)");
        read_sidecar(r, max_coordinate, *data, input_files);
    } else {
        read_inline(r, max_coordinate, *data);
    }
    if (r.diagnostics().list().size() != before) return;
    const std::size_t n = data->size() / 4;
    shape.vertices.resize(n);
    shape.uvs.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        shape.vertices[i] = Vec3d((*data)[4 * i], (*data)[4 * i + 1], (*data)[4 * i + 2]);
        shape.uvs[i] = (*data)[4 * i + 3];
    }
}

} // namespace glint
