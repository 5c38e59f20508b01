// prism { [SPLINE] [SWEEP] Height_1, Height_2, Number_Of_Points, <P1>, … <Pn> … } (POV-Ray 3.7
// manual §3.4.5.1.11) with linear_sweep, its default: the points are split into sub-prisms as
// the manual says for each spline:
//   linear_spline:    a point equal to its sub-prism's first point closes it, the next one
//                     starts another; the last one closes itself;
//   quadratic_spline: a control point, then the sub-prism's first point, which ends it when it
//                     comes again;
//   cubic_spline:     the same, and one more control point after the repeated first point;
//   bezier_spline:    four points per segment; a segment ending at the sub-prism's first point
//                     closes it.
// The curves are the lathe's (glint/geometry/lathe.h); conic_sweep scales the outline by the
// height (glint/geometry/glyph.h).
#include "pov_reader.h"

#include <cmath>

namespace glint::pov {

bool Reader::prism_body(Object& o) {
    o.lathe_spline = LatheSpline::linear;
    for (;;) {
        if (spline_keyword(o.lathe_spline)) continue;
        const Token& t = peek();
        if (t.is_word("linear_sweep")) {
        } else if (t.is_word("conic_sweep")) {
            o.conic = true;
        } else {
            break;
        }
        next();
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
    std::vector<std::array<double, 2>> points;
    for (int i = 0; i < static_cast<int>(n); ++i) {
        optional_comma();
        const Vec3d p = vec3(); // <x, z>: a 2-D vector, its third component 0
        points.push_back({p.x, p.y});
    }
    std::vector<std::array<double, 2>> current;
    auto close = [&]() {
        if (!current.empty()) o.contours.push_back(std::move(current));
        current.clear();
    };
    const std::size_t count = points.size();
    switch (o.lathe_spline) {
    case LatheSpline::linear:
        for (const auto& point : points) {
            if (!current.empty() && point == current.front()) {
                close();
                continue;
            }
            current.push_back(point);
        }
        break;
    case LatheSpline::quadratic:
    case LatheSpline::cubic: {
        // [control, first, …, first (, control)]
        const std::size_t extra = o.lathe_spline == LatheSpline::cubic ? 1 : 0;
        for (std::size_t i = 0; i < count; ++i) {
            current.push_back(points[i]);
            if (current.size() >= 3 && points[i] == current[1]) {
                for (std::size_t k = 0; k < extra && i + 1 < count; ++k)
                    current.push_back(points[++i]);
                close();
            }
        }
        break;
    }
    case LatheSpline::bezier:
        for (std::size_t i = 0; i < count; ++i) {
            current.push_back(points[i]);
            if (current.size() % 4 == 0 && points[i] == current.front()) close();
        }
        break;
    }
    close(); // an unclosed rest: validation names it
    return true;
}

} // namespace glint::pov
