#pragma once
// Reads a `transform` list of operations (translate, rotate, scale, matrix) into one matrix
// (Imath row-vector convention: the operations apply first to last). `subject` names the key in
// messages ("shapes[0] (sphere) key \"transform\""). Every problem is reported to
// `diagnostics` and the operation skipped.
#include "glint/core/error.h"
#include "glint/core/math.h"
#include "glint/scene/ir.h"

#include <string>

namespace glint {

Mat4d read_transform_ops(const ir::Node& node, const std::string& subject,
                         Diagnostics& diagnostics);

} // namespace glint
