// Transform operations (docs/scene-format.md "Transform operations"), read for shapes,
// instances, glTF placements and texture parameters alike.
#include "transform_reader.h"

#include "glint/geometry/transform.h"
#include "object_reader.h"
#include "validate_gltf.h"

#include <cmath>

namespace glint {

namespace {
constexpr double k_max_coordinate = 1e15; // as every coordinate of a scene (validate.cpp)
} // namespace

Mat4d read_transform_ops(const ir::Node& node, const std::string& subject,
                         Diagnostics& diagnostics) {
    Mat4d m; // identity
    if (node.kind != ir::NodeKind::sequence) {
        diagnostics.error(node.loc, subject +
                                        ": not a list (expected a list of operations "
                                        "such as {translate: [x, y, z]}, got " +
                                        node.describe() + ")");
        return m;
    }
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const ir::Node& op = *node.items[i];
        const std::string op_subject = subject + "[" + std::to_string(i) + "]";
        if (op.kind != ir::NodeKind::map || op.entries.size() != 1) {
            diagnostics.error(op.loc, op_subject + ": not an operation (expected a map with one "
                                                   "of translate, rotate, scale, matrix)");
            continue;
        }
        const ir::MapEntry& e = op.entries[0];
        const ir::Node& v = *e.value;
        const std::string value_subject = op_subject + " " + e.key;
        if (e.key == "translate") {
            if (auto t = read_vec3(v, value_subject, diagnostics)) {
                if (max_abs_component(*t) > k_max_coordinate) {
                    diagnostics.error(v.loc, value_subject + ": out of range (expected "
                                                             "components within +-1e+15)");
                    continue;
                }
                m = m * translation(*t);
            }
        } else if (e.key == "scale") {
            std::optional<Vec3d> s;
            if (v.kind == ir::NodeKind::scalar) {
                if (auto u = read_number(v, value_subject, diagnostics)) s = Vec3d(*u);
            } else {
                s = read_vec3(v, value_subject, diagnostics);
            }
            if (!s) continue;
            if (s->x == 0.0 || s->y == 0.0 || s->z == 0.0) {
                diagnostics.error(v.loc, value_subject + ": zero scale (expected non-zero "
                                                         "factors; the shape would vanish)");
                continue;
            }
            m = m * scaling(*s);
        } else if (e.key == "rotate") {
            if (v.kind == ir::NodeKind::sequence) {
                // Euler angles in degrees, applied about x, then y, then z (as POV-Ray).
                if (auto r = read_vec3(v, value_subject, diagnostics)) {
                    if (max_abs_component(*r) > 1e6) {
                        diagnostics.error(v.loc, value_subject + ": out of range (expected "
                                                                 "angles within +-1e+06 degrees)");
                        continue;
                    }
                    m = m * rotation({1, 0, 0}, r->x) * rotation({0, 1, 0}, r->y) *
                        rotation({0, 0, 1}, r->z);
                }
            } else if (v.kind != ir::NodeKind::map) {
                diagnostics.error(v.loc, value_subject +
                                             ": not a rotation (expected [rx, ry, rz] "
                                             "in degrees or {axis: [x, y, z], angle: "
                                             "degrees}, got " +
                                             v.describe() + ")");
            } else {
                ObjectReader r(v, value_subject, diagnostics);
                auto axis = r.required_vec3("axis");
                const double angle = r.number("angle", 0.0, -1e6, 1e6);
                r.finish();
                if (!axis) continue;
                if (axis->length() == 0.0) {
                    r.error("axis", "zero vector (expected a rotation axis)");
                    continue;
                }
                m = m * rotation(*axis, angle);
            }
        } else if (e.key == "matrix") {
            // Written as four rows of the column-vector matrix [R t; 0 0 0 1], as in maths
            // texts; Imath stores the transpose.
            if (v.kind != ir::NodeKind::sequence || v.items.size() != 4) {
                diagnostics.error(v.loc, value_subject +
                                             ": not a matrix (expected 4 rows of 4 "
                                             "numbers, got " +
                                             v.describe() + ")");
                continue;
            }
            Mat4d mm;
            bool ok = true;
            for (int row = 0; row < 4 && ok; ++row) {
                const ir::Node& rn = *v.items[row];
                if (rn.kind != ir::NodeKind::sequence || rn.items.size() != 4) {
                    diagnostics.error(rn.loc, value_subject + " row " + std::to_string(row) +
                                                  ": expected 4 numbers, got " + rn.describe());
                    ok = false;
                    break;
                }
                for (int col = 0; col < 4; ++col) {
                    auto x = read_number(*rn.items[col], value_subject, diagnostics);
                    if (!x)
                        ok = false;
                    else
                        mm[col][row] = *x;
                }
            }
            if (!ok) continue;
            if (mm[0][3] != 0 || mm[1][3] != 0 || mm[2][3] != 0 || mm[3][3] != 1) {
                diagnostics.error(v.loc, value_subject + ": not affine (expected the last row "
                                                         "to be [0, 0, 0, 1])");
                continue;
            }
            if (std::fabs(mm.determinant()) < 1e-300 || !std::isfinite(mm.determinant())) {
                diagnostics.error(v.loc, value_subject + ": singular (expected an invertible "
                                                         "matrix)");
                continue;
            }
            m = m * mm;
        } else {
            diagnostics.error(e.key_loc, op_subject + ": unknown operation \"" + e.key +
                                             "\" (expected one of: matrix, rotate, scale, "
                                             "translate)");
        }
    }
    if (const double factor = scale_out_of_range(m); factor != 0.0)
        diagnostics.error(node.loc, subject + ": " + scale_range_problem(factor));
    return m;
}

} // namespace glint
