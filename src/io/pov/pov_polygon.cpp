// polygon { Number_Of_Points, <P1>, … <Pn> } (POV-Ray 3.7 manual §3.4.5.2.5): the points split
// into sub-polygons, each closed by repeating its first point ("When you repeat the first point
// of a sub-polygon, it closes it and starts a new sub-polygon's point sequence"; an unclosed last
// one is closed with a warning, as POV-Ray does), then read by the even-odd rule as outlines with
// holes (glint/geometry/polygon.h). 2-D points have z = 0. The modifiers follow in object().
#include "pov_reader.h"

#include <cmath>
#include <sstream>

namespace glint::pov {

void Reader::polygon_body(Object& o) {
    o.kind = Object::Kind::polygon;
    const Token at = peek();
    const double n = number();
    if (!(n >= 3.0 && n <= 1e6) || std::floor(n) != n) {
        std::ostringstream shown;
        shown << n;
        fail(at.loc,
             "polygon number of points " + shown.str() + " (expected an integer in [3, 1000000])");
    }
    std::vector<std::vector<Vec3d>> loops(1);
    for (int i = 0; i < static_cast<int>(n); ++i) {
        optional_comma();
        const Vec3d p = vec3();
        std::vector<Vec3d>& loop = loops.back();
        if (loop.size() >= 1 && p == loop.front()) {
            loops.emplace_back(); // closed: the next point starts a sub-polygon
            continue;
        }
        loop.push_back(p);
    }
    if (loops.back().empty()) {
        loops.pop_back();
    } else if (m_log) {
        m_log->warn(at.loc.to_string() + ": polygon not closed (its last point is not its first)");
    }
    for (std::size_t i = 0; i < loops.size(); ++i)
        if (loops[i].size() < 3)
            fail(at.loc, "polygon sub-polygon " + std::to_string(i) + " has " +
                             std::to_string(loops[i].size()) +
                             " distinct points (expected at least 3)");
    std::string problem;
    o.regions = even_odd_regions(loops, problem);
    if (!problem.empty()) {
        unsupported(at, "polygon whose sub-polygons cross, or touch one inside the other");
        o.regions.clear();
        return;
    }
    for (const PolygonRegion& r : o.regions) {
        const Triangulation t = triangulate_polygon(r.outline, r.holes);
        if (!t.problem.empty()) fail(at.loc, "polygon " + t.problem);
    }
}

} // namespace glint::pov
