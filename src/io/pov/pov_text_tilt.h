#pragma once
// POV-Ray 3.7 renders a text object turned by 0.001 degrees about its own z axis (docs/
// povray-compat.md "Text is turned by 0.001 degrees"). Measured with POV-Ray 3.7.0.10, an
// orthographic camera and scan lines of 2000 pixels across glyph edges, cyrvetic.ttf "L"
// scaled 1000: the stem's left edge (x = 0) lies at x = -0.00165 at y = 100 and -0.01045 at
// y = 600, the top edge (y = 728) at y + 0.00030 at x = 20 and + 0.00135 at x = 80; timrom.ttf
// scaled 100: -0.00087 at y = 50. All are x' = x - t y, y' = y + t x with t = 1.745e-5 =
// tan(0.001 degrees), a box in the same scene is not moved. Along a string the turn moves the
// last glyphs by up to 1e-4 of the font size, enough to put a pixel centre on the other side of
// an edge (animations/vect1.pov, pixel 143,98).
#include "glint/core/math.h"
#include "glint/geometry/transform.h"

namespace glint::pov {

inline constexpr double k_text_tilt_degrees = 0.001;

// The object-space turn POV-Ray applies to a text object before its own transforms.
inline Mat4d text_tilt() {
    return rotation(Vec3d(0.0, 0.0, 1.0), k_text_tilt_degrees);
}

} // namespace glint::pov
