#include "validate_solid.h"
#include "validate_text.h"

#include "glint/geometry/glyph.h"
#include "glint/geometry/lathe.h"
#include "glint/geometry/polynomial.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint {

namespace {

const char* const k_solid_types[] = {"box",   "cylinder", "cone", "disc",           "torus", "text",
                                     "prism", "quadric",  "poly", "superellipsoid", "lathe"};

// A required point within the coordinate limit.
Vec3d point(ObjectReader& r, const std::string& key, double max_coordinate) {
    const auto v = r.required_vec3(key);
    if (!v) return Vec3d(0.0);
    for (int i = 0; i < 3; ++i) {
        if (std::fabs((*v)[i]) > max_coordinate) {
            r.diagnostics().error(r.loc(key), r.subject(key) + "[" + std::to_string(i) +
                                                  "]: out of range (expected a coordinate within "
                                                  "+-" +
                                                  format_number(max_coordinate) + ", got " +
                                                  format_number((*v)[i]) + ")");
            break;
        }
    }
    return *v;
}

// A required length: > 0, or ≥ 0 when `zero_ok`.
double length(ObjectReader& r, const std::string& key, bool zero_ok, double max_coordinate) {
    if (!r.has(key)) {
        r.error(key, std::string("missing (expected a number ") + (zero_ok ? ">= 0" : "> 0") + ")");
        return 1.0;
    }
    if (zero_ok) return r.number(key, 1.0, 0.0, max_coordinate);
    return r.positive_number(key, 1.0, max_coordinate);
}

void read_box(ObjectReader& r, double max_c, SolidShape& s) {
    const Vec3d c1 = point(r, "corner1", max_c), c2 = point(r, "corner2", max_c);
    // POV-Ray 3.7 manual §3.4.1.1: either pair of opposite corners, in any order.
    for (int i = 0; i < 3; ++i) {
        s.a[i] = std::min(c1[i], c2[i]);
        s.b[i] = std::max(c1[i], c2[i]);
    }
    for (int i = 0; i < 3; ++i) {
        if (s.a[i] == s.b[i]) {
            r.error("corner2", std::string("box of zero thickness along ") + "xyz"[i] +
                                   " (expected corner1 and corner2 to differ in every "
                                   "coordinate, got " +
                                   format_number(c1[i]) + " twice)");
            break;
        }
    }
}

void read_axis(ObjectReader& r, double max_c, SolidShape& s) {
    s.a = point(r, "base", max_c);
    s.b = point(r, "cap", max_c);
    if ((s.b - s.a).length() == 0.0)
        r.error("cap", "the same point as base (expected an axis of non-zero length)");
}

void read_cone(ObjectReader& r, double max_c, SolidShape& s) {
    read_axis(r, max_c, s);
    s.r0 = length(r, "base_radius", true, max_c);
    s.r1 = length(r, "cap_radius", true, max_c);
    if (s.r0 == 0.0 && s.r1 == 0.0)
        r.error("cap_radius", "both radii are 0 (expected at least one radius > 0)");
    s.open = r.boolean("open", false);
}

void read_disc(ObjectReader& r, double max_c, SolidShape& s) {
    s.a = point(r, "center", max_c);
    const auto n = r.required_vec3("normal");
    if (n && n->length() == 0.0)
        r.error("normal", "zero vector (expected a direction)");
    else if (n)
        s.b = n->normalized();
    s.r0 = length(r, "radius", false, max_c);
    s.r1 = r.number("hole_radius", 0.0, 0.0, max_c);
    // POV-Ray draws nothing when the hole is as large as the disc; here it is an error.
    if (s.r1 >= s.r0)
        r.error("hole_radius", "not smaller than radius (expected a number in [0, " +
                                   format_number(s.r0) + "), got " + format_number(s.r1) + ")");
}

void read_torus(ObjectReader& r, double max_c, SolidShape& s) {
    s.r0 = length(r, "major_radius", false, max_c);
    s.r1 = length(r, "minor_radius", false, max_c);
    // minor ≥ major is a spindle torus, whose quartic also holds the inner "lemon" surface;
    // glint's solver keeps only the tube (solid_torus.cpp), so it is refused rather than drawn
    // differently from POV-Ray.
    if (s.r1 >= s.r0)
        r.error("minor_radius", "not smaller than major_radius (expected a number in (0, " +
                                    format_number(s.r0) + "), got " + format_number(s.r1) +
                                    "; spindle tori are not supported)");
}

// superellipsoid {exponents: [e, n]} (solid_superellipsoid.cpp). POV-Ray asks only for e, n > 0;
// above 10 the shape is a thin star whose cusps the sampled root search would miss.
void read_superellipsoid(ObjectReader& r, SolidShape& s) {
    const char* expected = "expected [e, n], two numbers in (0, 10]";
    const ir::Node* list = r.get("exponents");
    if (!list) {
        r.error("exponents", std::string("missing (") + expected + ")");
        return;
    }
    if (list->kind != ir::NodeKind::sequence || list->items.size() != 2) {
        r.error("exponents", std::string(expected) + ", got " + list->describe());
        return;
    }
    double v[2];
    for (int i = 0; i < 2; ++i) {
        const auto x = read_number(*list->items[i], r.subject("exponents"), r.diagnostics());
        if (!x) return;
        if (!(*x > 0.0 && *x <= 10.0)) {
            r.diagnostics().error(list->items[i]->loc, r.subject("exponents") + "[" +
                                                           std::to_string(i) + "]: out of range (" +
                                                           expected + ", got " + format_number(*x) +
                                                           ")");
            return;
        }
        v[i] = *x;
    }
    s.r0 = v[0];
    s.r1 = v[1];
}

// quadric {coefficients: [A … J]} and poly {order, coefficients}: POV-Ray's lists as written
// (glint/geometry/polynomial.h). A quadric's A x² + B y² + C z² + D xy + E xz + F yz + G x +
// H y + I z + J is stored as the order-2 poly x², xy, xz, x, y², yz, y, z², z, 1.
void read_polynomial(ObjectReader& r, int order, bool quadric, SolidShape& s) {
    auto poly = std::make_shared<Polynomial3>();
    poly->order = order;
    const std::size_t count = static_cast<std::size_t>(poly_term_count(order));
    poly->c.assign(count, 0.0);
    const ir::Node* list = r.get("coefficients");
    const std::string expected = "expected a list of " + std::to_string(count) + " numbers" +
                                 (quadric ? "" : " for order " + std::to_string(order));
    if (!list) {
        r.error("coefficients", "missing (" + expected + ")");
    } else if (list->kind != ir::NodeKind::sequence || list->items.size() != count) {
        r.error("coefficients", "wrong length (" + expected + ", got " +
                                    (list->kind == ir::NodeKind::sequence
                                         ? std::to_string(list->items.size()) +
                                               (list->items.size() == 1 ? " number" : " numbers")
                                         : list->describe()) +
                                    ")");
    } else {
        std::vector<double> in(count, 0.0);
        bool ok = true;
        for (std::size_t i = 0; i < count; ++i) {
            const auto v = read_number(*list->items[i],
                                       r.subject("coefficients") + "[" + std::to_string(i) + "]",
                                       r.diagnostics());
            if (v)
                in[i] = *v;
            else
                ok = false;
        }
        if (ok) {
            if (quadric) {
                // A, B, C, D, E, F, G, H, I, J → x², xy, xz, x, y², yz, y, z², z, 1.
                const int to[10] = {0, 4, 7, 1, 2, 5, 3, 6, 8, 9};
                for (int i = 0; i < 10; ++i) poly->c[to[i]] = in[i];
            } else {
                poly->c = in;
            }
            bool any = false;
            for (std::size_t i = 0; i + 1 < count; ++i) any |= poly->c[i] != 0.0;
            if (!any)
                r.error("coefficients",
                        poly->c.back() == 0.0
                            ? "all coefficients are 0 (expected at least one term in x, y or z "
                              "that is not 0)"
                            : "only the constant term is not 0, so there is no surface "
                              "(expected at least one term in x, y or z that is not 0)");
        }
    }
    s.poly = std::move(poly);
}

// lathe {spline, points: [[r, y], ...]} (docs/scene-format.md "lathe"; POV-Ray 3.7 manual
// §3.4.5.1.8): the spline's point count as POV-Ray requires it (glint/geometry/lathe.h).
// The `spline` key of a lathe or prism (glint/geometry/lathe.h); false, with the error, for an
// unknown name.
bool read_spline(ObjectReader& r, LatheSpline& spline) {
    const std::string name = r.string("spline", "linear");
    for (LatheSpline k :
         {LatheSpline::linear, LatheSpline::quadratic, LatheSpline::cubic, LatheSpline::bezier})
        if (name == lathe_spline_name(k)) {
            spline = k;
            return true;
        }
    r.error("spline", "expected one of linear, quadratic, cubic, bezier, got '" + name + "'");
    return false;
}

void read_lathe(ObjectReader& r, double max_c, SolidShape& s) {
    LatheSpline spline = LatheSpline::linear;
    const bool known = read_spline(r, spline);
    std::vector<std::array<double, 2>> points;
    const ir::Node* list = r.get("points");
    const char* expected = "a list of [r, y] points";
    if (!list) {
        r.error("points", std::string("missing (expected ") + expected + ")");
    } else if (list->kind != ir::NodeKind::sequence) {
        r.error("points", std::string("expected ") + expected + ", got " + list->describe());
    } else {
        bool ok = true;
        for (std::size_t i = 0; i < list->items.size(); ++i) {
            const ir::Node& p = *list->items[i];
            const std::string at = r.subject("points") + "[" + std::to_string(i) + "]";
            if (p.kind != ir::NodeKind::sequence || p.items.size() != 2) {
                r.diagnostics().error(p.loc,
                                      at + ": expected an [r, y] point, got " + p.describe());
                ok = false;
                continue;
            }
            const auto pr = read_number(*p.items[0], at + "[0]", r.diagnostics());
            const auto py = read_number(*p.items[1], at + "[1]", r.diagnostics());
            if (!pr || !py) {
                ok = false;
                continue;
            }
            if (std::fabs(*pr) > max_c || std::fabs(*py) > max_c) {
                r.diagnostics().error(p.loc, at + ": out of range (expected coordinates within +-" +
                                                 format_number(max_c) + ")");
                ok = false;
                continue;
            }
            points.push_back({*pr, *py});
        }
        if (ok && known) {
            const std::string problem = lathe_point_count_problem(spline, points.size());
            if (!problem.empty()) r.error("points", problem);
        }
    }
    if (lathe_point_count_problem(spline, points.size()).empty())
        s.lathe = std::make_shared<LatheProfile>(make_lathe_profile(spline, std::move(points)));
    else // a stand-in that keeps later stages whole when validation has already failed
        s.lathe = std::make_shared<LatheProfile>(
            make_lathe_profile(LatheSpline::linear, {{1.0, 0.0}, {1.0, 1.0}}));
}

// One sub-prism of a curved spline: POV-Ray's point list of that spline, control points
// included (manual §3.4.5.1.11), drawn as the lathe's splines are; each segment as the cubic
// Bézier of the same curve, its ends exactly the points written.
void curved_contour(ObjectReader& r, LatheSpline spline,
                    const std::vector<std::array<double, 2>>& points, const SourceLoc& loc,
                    const std::string& subject, bool& first, GlyphOutline& outline) {
    const std::string problem = lathe_point_count_problem(spline, points.size());
    if (!problem.empty()) {
        r.diagnostics().error(loc, subject + ": " + problem);
        return;
    }
    const LatheProfile curve = make_lathe_profile(spline, points);
    const auto& start = curve.segments.front().from;
    const auto& end = curve.segments.back().to;
    if (start != end) {
        r.diagnostics().error(
            loc, subject + ": the curve ends at [" + format_number(end[0]) + ", " +
                     format_number(end[1]) + "], not where it starts (expected it closed at [" +
                     format_number(start[0]) + ", " + format_number(start[1]) + "])");
        return;
    }
    auto grow = [&](double x, double z) {
        outline.lo[0] = first ? x : std::min(outline.lo[0], x);
        outline.hi[0] = first ? x : std::max(outline.hi[0], x);
        outline.lo[1] = first ? z : std::min(outline.lo[1], z);
        outline.hi[1] = first ? z : std::max(outline.hi[1], z);
        first = false;
    };
    for (const LatheSegment& g : curve.segments) {
        // Power basis a + b t + c t² + d t³ to Bézier points: P1 = a + b / 3, P2 = P3 − c′(1) / 3
        // with c′(1) = b + 2c + 3d.
        GlyphSegment seg{g.from[0],
                         g.from[1],
                         g.r[0] + g.r[1] / 3.0,
                         g.y[0] + g.y[1] / 3.0,
                         g.to[0] - (g.r[1] + 2.0 * g.r[2] + 3.0 * g.r[3]) / 3.0,
                         g.to[1] - (g.y[1] + 2.0 * g.y[2] + 3.0 * g.y[3]) / 3.0};
        seg.x3 = g.to[0];
        seg.y3 = g.to[1];
        seg.cubic = true;
        grow(seg.x0, seg.y0);
        grow(seg.x1, seg.y1);
        grow(seg.x2, seg.y2);
        grow(seg.x3, seg.y3);
        outline.segments.push_back(seg);
    }
}

// prism (docs/scene-format.md "prism"; POV-Ray 3.7 manual §3.4.5.1.11 with linear_sweep):
// closed contours of [x, z] points in the xz plane, joined by the `spline` (straight segments,
// or curved_contour above), swept along y between the two heights; where an even number of
// contours overlap there is a hole. It is held as the extruded outline of a text glyph
// (glint/geometry/glyph.h, even-odd fill),
// whose extrusion runs along its own z: `shape.transform` gains the swap of y and z in front,
// so the glyph's (x, y, z) is the prism's (x, z, y). The exact intersection, inside test and
// bounds are the glyph solid's.
void read_prism(ObjectReader& r, double max_c, ShapeDesc& shape) {
    auto outline = std::make_shared<GlyphOutline>();
    outline->even_odd = true;
    LatheSpline spline = LatheSpline::linear;
    read_spline(r, spline);
    const std::string sweep = r.string("sweep", "linear");
    if (sweep == "conic")
        outline->conic = true;
    else if (sweep != "linear")
        r.error("sweep", "expected linear or conic, got '" + sweep + "'");
    const ir::Node* heights = r.get("heights");
    if (!heights) {
        r.error("heights", "missing (expected [y1, y2], two different numbers)");
    } else if (heights->kind != ir::NodeKind::sequence || heights->items.size() != 2) {
        r.error("heights", "expected [y1, y2], two different numbers, got " + heights->describe());
    } else {
        const auto y0 =
            read_number(*heights->items[0], r.subject("heights") + "[0]", r.diagnostics());
        const auto y1 =
            read_number(*heights->items[1], r.subject("heights") + "[1]", r.diagnostics());
        if (y0 && y1) {
            if (*y0 == *y1 || std::fabs(*y0) > max_c || std::fabs(*y1) > max_c)
                r.error("heights", "expected two different heights within +-" +
                                       format_number(max_c) + ", got " + format_number(*y0) +
                                       " and " + format_number(*y1));
            outline->z0 = std::min(*y0, *y1);
            outline->z1 = std::max(*y0, *y1);
            // A conic sweep is the cone from the origin; glint draws one side of its apex (a
            // height of 0 puts the apex on a cap).
            if (outline->conic && outline->z0 < 0.0 && outline->z1 > 0.0)
                r.error("heights", "a conic sweep's heights must lie on one side of 0 (the "
                                   "apex), got " +
                                       format_number(*y0) + " and " + format_number(*y1));
        }
    }
    const ir::Node* contours = r.get("contours");
    if (!contours || contours->kind != ir::NodeKind::sequence || contours->items.empty()) {
        r.error("contours", std::string(contours ? "expected" : "missing (expected") +
                                " a list of contours, each a list of at least 3 [x, z] points" +
                                (contours ? ", got " + contours->describe() : ")"));
    } else {
        bool first = true;
        for (std::size_t c = 0; c < contours->items.size(); ++c) {
            const ir::Node& contour = *contours->items[c];
            const std::string subject = r.subject("contours") + "[" + std::to_string(c) + "]";
            if (contour.kind != ir::NodeKind::sequence || contour.items.size() < 3) {
                r.diagnostics().error(contour.loc, subject +
                                                       ": expected a list of at least 3 "
                                                       "[x, z] points, got " +
                                                       contour.describe());
                continue;
            }
            std::vector<std::array<double, 2>> points;
            bool points_ok = true;
            for (std::size_t i = 0; i < contour.items.size(); ++i) {
                const ir::Node& p = *contour.items[i];
                const std::string at = subject + "[" + std::to_string(i) + "]";
                std::optional<double> x, z;
                if (p.kind == ir::NodeKind::sequence && p.items.size() == 2) {
                    x = read_number(*p.items[0], at + "[0]", r.diagnostics());
                    z = read_number(*p.items[1], at + "[1]", r.diagnostics());
                } else {
                    r.diagnostics().error(p.loc,
                                          at + ": expected an [x, z] point, got " + p.describe());
                }
                if (!x || !z || std::fabs(*x) > max_c || std::fabs(*z) > max_c) {
                    points_ok = false;
                    if (!x || !z) continue;
                    r.diagnostics().error(p.loc, at +
                                                     ": out of range (expected coordinates "
                                                     "within +-" +
                                                     format_number(max_c) + ")");
                    continue;
                }
                points.push_back({*x, *z});
            }
            if (!points_ok) continue;
            // Twice the signed area (the shoelace formula): 0 when every point is on one line.
            double area = 0.0;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const auto& a = points[i];
                const auto& b = points[(i + 1) % points.size()];
                area += a[0] * b[1] - a[1] * b[0];
            }
            if (area == 0.0) {
                r.diagnostics().error(contour.loc, subject + ": every point lies on one line "
                                                             "(expected an outline with area)");
                continue;
            }
            if (spline != LatheSpline::linear) {
                curved_contour(r, spline, points, contour.loc, subject, first, *outline);
                continue;
            }
            // Closed: the last point joins the first (a repeated first point adds nothing).
            for (std::size_t i = 0; i < points.size(); ++i) {
                const auto& a = points[i];
                const auto& b = points[(i + 1) % points.size()];
                if (a == b) continue;
                // A straight segment is the quadratic Bézier with its control point midway.
                outline->segments.push_back(
                    GlyphSegment{a[0], a[1], 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), b[0], b[1]});
                for (int k = 0; k < 2; ++k) {
                    outline->lo[k] = first ? a[k] : std::min(outline->lo[k], a[k]);
                    outline->hi[k] = first ? a[k] : std::max(outline->hi[k], a[k]);
                }
                first = false;
            }
        }
    }
    shape.solid.glyph = std::move(outline);
    // Row vectors: object (glyph) point · frame = prism point, then the prism's own transform.
    shape.transform = prism_frame() * shape.transform;
}

} // namespace

bool is_solid_type(const std::string& type) {
    return std::find(std::begin(k_solid_types), std::end(k_solid_types), type) !=
           std::end(k_solid_types);
}

void read_solid_shape(ObjectReader& r, const std::string& type, double max_c, ShapeDesc& shape) {
    SolidShape& s = shape.solid;
    if (type == "box") {
        shape.kind = ShapeKind::box;
        s.kind = SolidKind::box;
        read_box(r, max_c, s);
    } else if (type == "cylinder") {
        shape.kind = ShapeKind::cylinder;
        s.kind = SolidKind::cylinder;
        read_axis(r, max_c, s);
        s.r0 = length(r, "radius", false, max_c);
        s.open = r.boolean("open", false);
    } else if (type == "cone") {
        shape.kind = ShapeKind::cone;
        s.kind = SolidKind::cone;
        read_cone(r, max_c, s);
    } else if (type == "disc") {
        shape.kind = ShapeKind::disc;
        s.kind = SolidKind::disc;
        read_disc(r, max_c, s);
    } else if (type == "torus") {
        shape.kind = ShapeKind::torus;
        s.kind = SolidKind::torus;
        read_torus(r, max_c, s);
    } else if (type == "quadric") {
        shape.kind = ShapeKind::quadric;
        s.kind = SolidKind::quadric;
        read_polynomial(r, 2, true, s);
    } else if (type == "poly") {
        shape.kind = ShapeKind::poly;
        s.kind = SolidKind::poly;
        // Orders above 4 need a root finder for higher degrees (POV-Ray: up to 35, by Sturm
        // sequences); glint refuses them rather than draw them wrongly.
        if (!r.has("order"))
            r.error("order", "missing (expected an integer in [2, " +
                                 std::to_string(k_max_poly_order) + "])");
        const int order = r.integer("order", 0, 2, k_max_poly_order);
        if (order == 0) {
            // No order to count the coefficients by: only the order is reported.
            (void)r.get("coefficients");
            s.poly = std::make_shared<Polynomial3>(Polynomial3{2, std::vector<double>(10, 1.0)});
            return;
        }
        read_polynomial(r, order, false, s);
        // An order-2 poly is a quadric: the same surface, by the quadratic formula.
        if (order == 2) s.kind = SolidKind::quadric;
    } else if (type == "superellipsoid") {
        shape.kind = ShapeKind::superellipsoid;
        s.kind = SolidKind::superellipsoid;
        read_superellipsoid(r, s);
    } else if (type == "lathe") {
        shape.kind = ShapeKind::lathe;
        s.kind = SolidKind::lathe;
        read_lathe(r, max_c, s);
    } else if (type == "prism") {
        shape.kind = ShapeKind::prism;
        s.kind = SolidKind::glyph;
        read_prism(r, max_c, shape);
    } else if (type == "text") {
        shape.kind = ShapeKind::text;
        s.kind = SolidKind::glyph;
        read_text_shape(r, max_c, shape);
    }
}

} // namespace glint
