// lathe { [SPLINE_TYPE] Number_Of_Points, <P1>, … <Pn> [sturm] … } (POV-Ray 3.7 manual
// §3.4.5.1.8): the spline (linear_spline by default) and its <r, y> points, with POV-Ray's own
// count rules and messages. `sturm` is accepted and changes nothing: glint's lathe isolates
// every root (solid_lathe.cpp). The modifiers follow in object().
#include "pov_reader.h"

#include <cmath>
#include <sstream>

namespace glint::pov {

bool Reader::spline_keyword(LatheSpline& spline) {
    const Token& t = peek();
    for (LatheSpline k :
         {LatheSpline::linear, LatheSpline::quadratic, LatheSpline::cubic, LatheSpline::bezier})
        if (t.is_word((std::string(lathe_spline_name(k)) + "_spline").c_str())) {
            spline = k;
            next();
            return true;
        }
    return false;
}

void Reader::lathe_body(Object& o) {
    o.kind = Object::Kind::lathe;
    o.lathe_spline = LatheSpline::linear;
    while (spline_keyword(o.lathe_spline)) {
    }
    const Token at = peek();
    const double n = number();
    if (!(n >= 1.0 && n <= 1e6) || std::floor(n) != n) {
        std::ostringstream shown;
        shown << n;
        fail(at.loc,
             "lathe number of points " + shown.str() + " (expected an integer in [1, 1000000])");
    }
    const std::string problem =
        lathe_point_count_problem(o.lathe_spline, static_cast<std::size_t>(n));
    if (!problem.empty()) fail(at.loc, "lathe with " + problem);
    for (int i = 0; i < static_cast<int>(n); ++i) {
        optional_comma();
        const Vec3d p = vec3(); // <r, y>: a 2-D vector, its third component 0
        o.lathe_points.push_back({p.x, p.y});
    }
}

} // namespace glint::pov
