#pragma once
// Shapes POV-Ray 3.7 renders although glint's solids refuse them (docs/povray-compat.md
// "Degenerate shapes"). Measured with POV-Ray 3.7.0.10 at 64x48 (ambient 1, diffuse 0):
// - a box whose corners agree in one coordinate, <-1.5,-1,0>, <-0.5,1,0>, shows its full
//   rectangle in the box's colour seen along +z, from behind (rotate y*180) and obliquely
//   (rotate y*30): the importer gives glint a polygon with the rectangle's corners;
// - a box flat in two axes (<-1,-1,0>, <-1,1,0>, and <0,0,-1>, <0,0,1> rotated) and a box
//   scaled <7.77e-15, 1, 7.77e-15> (advanced/swirlbox.pov's last box) leave every pixel black,
//   while <0.5, 1, 7.77e-15> shows its rectangle: the importer leaves out what shows nothing,
//   with a warning.
#include "glint/core/math.h"
#include "pov_value.h"

#include <array>
#include <optional>
#include <string>

namespace glint::pov {

// The rectangle of the box with opposite corners a and b when exactly one coordinate of the
// two corners is equal (counter-clockwise around that axis); nothing otherwise.
std::optional<std::array<Vec3d, 4>> flat_box_rectangle(const Vec3d& a, const Vec3d& b);

// Why POV-Ray shows nothing of `o` on its own or in a union ("box flat in two axes", "scale
// factors below 1e-09 in its transform (7.77e-15)"), or "" when it shows something.
std::string invisible_reason(const Object& o);

} // namespace glint::pov
