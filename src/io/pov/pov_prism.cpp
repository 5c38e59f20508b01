// prism { [SPLINE] [SWEEP] Height_1, Height_2, Number_Of_Points, <P1>, … <Pn> … } (POV-Ray 3.7
// manual §3.4.5.1.11) with linear_spline and linear_sweep, its defaults: the points are split
// into sub-prisms as the manual says (a point equal to its sub-prism's first point closes it,
// the next one starts another; the last one closes itself). The other splines need curves
// glint's extruded outline does not have (cubic ones) or whose exact form the manual does not
// give (quadratic_spline), and conic_sweep a scaled sweep: each is reported unsupported.
#include "pov_reader.h"

#include <cmath>

namespace glint::pov {

bool Reader::prism_body(Object& o) {
    for (;;) {
        const Token& t = peek();
        if (t.is_word("linear_spline") || t.is_word("linear_sweep")) {
            next();
        } else if (t.is_word("quadratic_spline") || t.is_word("cubic_spline") ||
                   t.is_word("bezier_spline") || t.is_word("conic_sweep")) {
            unsupported(t, "prism " + t.text);
            return false;
        } else {
            break;
        }
    }
    o.kind = Object::Kind::prism;
    o.number = number();
    optional_comma();
    o.number2 = number();
    optional_comma();
    const Token at = peek();
    const double n = number();
    if (!(n >= 3.0 && n <= 1e6) || std::floor(n) != n)
        fail(at.loc, "prism number of points " + std::to_string(n) +
                         " (expected an integer in [3, 1000000])");
    std::vector<std::array<double, 2>> current;
    for (int i = 0; i < static_cast<int>(n); ++i) {
        optional_comma();
        const Vec3d p = vec3(); // <x, z>: a 2-D vector, its third component 0
        const std::array<double, 2> point{p.x, p.y};
        if (!current.empty() && point == current.front()) {
            o.contours.push_back(std::move(current));
            current.clear();
            continue;
        }
        current.push_back(point);
    }
    if (!current.empty()) o.contours.push_back(std::move(current));
    return true;
}

} // namespace glint::pov
