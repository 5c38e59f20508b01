#pragma once
// Numbers, vectors and matrices as POV-Ray SDL text, for export-pov (pov_export.cpp) and its
// warps (pov_warp_text.cpp): 17 significant digits, so that a double reads back as itself.
#include "glint/core/math.h"

#include <cstdio>
#include <string>

namespace glint::pov_text {

inline std::string num(double v) {
    if (v == 0.0) v = 0.0; // no "-0" in the file
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

inline std::string vec(const Vec3d& v) {
    return "<" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ">";
}

// POV-Ray's `matrix` takes the row-vector form p' = p·M, which is Imath's layout.
inline std::string matrix(const Mat4d& m) {
    return "matrix <" + num(m[0][0]) + ", " + num(m[0][1]) + ", " + num(m[0][2]) + ", " +
           num(m[1][0]) + ", " + num(m[1][1]) + ", " + num(m[1][2]) + ", " + num(m[2][0]) + ", " +
           num(m[2][1]) + ", " + num(m[2][2]) + ", " + num(m[3][0]) + ", " + num(m[3][1]) + ", " +
           num(m[3][2]) + ">";
}

} // namespace glint::pov_text
