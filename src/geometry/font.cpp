// TrueType outlines through FreeType: FreeType reads the font (glyph points, on/off-curve tags,
// contour ends, advances, kerning), and the contours are turned into segments here, in double:
// between two consecutive off-curve points of a TrueType contour lies an implied on-curve point
// at their midpoint (Apple TrueType Reference Manual ch. 1, "Digitizing Letterform Designs";
// FreeType's outline tags). FT_Outline_Decompose is not used because it computes those
// midpoints in integer font units, rounding them down by up to half a unit (measured: curved
// edges 1–2 pixels off POV-Ray's at 2000 pixels per em until this was done in double).
// FreeType is initialised here only, so only scenes with a text pay for it.
#include "glint/geometry/font.h"

#include "glint/core/error.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

// Owns one FreeType library and face for the length of one layout.
struct Face {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    ~Face() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }
};

// Decoding into code points; false on malformed UTF-8 (RFC 3629 §3).
bool decode_utf8(const std::string& s, std::vector<std::uint32_t>& out) {
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const int n = c < 0x80         ? 0
                      : (c >> 5) == 6  ? 1
                      : (c >> 4) == 14 ? 2
                      : (c >> 3) == 30 ? 3
                                       : -1;
        if (n < 0 || s.size() - i <= static_cast<std::size_t>(n)) return false;
        std::uint32_t cp = n == 0 ? c : c & (0x3F >> n);
        for (int k = 1; k <= n; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + k]);
            if ((cc >> 6) != 2) return false;
            cp = (cp << 6) | (cc & 0x3F);
        }
        if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        out.push_back(cp);
        i += static_cast<std::size_t>(n) + 1;
    }
    return true;
}

// Collects one glyph's segments, scaled to em units and moved to the pen.
struct Decomposer {
    GlyphOutline* g;
    double scale, px, py;
    double cx = 0.0, cy = 0.0; // current point
    double sx = 0.0, sy = 0.0; // start of the contour
    void line(double x, double y) {
        g->segments.push_back({cx, cy, 0.5 * (cx + x), 0.5 * (cy + y), x, y});
        cx = x;
        cy = y;
    }
    void conic(double x1, double y1, double x, double y) {
        g->segments.push_back({cx, cy, x1, y1, x, y});
        cx = x;
        cy = y;
    }
    // A cubic (CFF/OpenType fonts only; TrueType has none) is split into quadratics: the
    // quadratic through the cubic's ends with control (3(P1 + P2) − P0 − P3)/4 is within
    // √3/36·|P3 − 3P2 + 3P1 − P0| of it (T. F. Hain et al., "Fast, precise flattening of cubic
    // Bézier path and offset curves", 2005, §4), and halving the parameter interval divides that
    // by 8, so pieces are halved until below 1e-7 em.
    void cubic(double x1, double y1, double x2, double y2, double x3, double y3, int depth = 0) {
        const double ex = x3 - 3.0 * x2 + 3.0 * x1 - cx, ey = y3 - 3.0 * y2 + 3.0 * y1 - cy;
        if (depth >= 10 || std::sqrt(3.0) / 36.0 * std::hypot(ex, ey) <= 1e-7) {
            conic(0.25 * (3.0 * (x1 + x2) - cx - x3), 0.25 * (3.0 * (y1 + y2) - cy - y3), x3, y3);
            return;
        }
        // de Casteljau at s = 1/2.
        const double ax = 0.5 * (cx + x1), ay = 0.5 * (cy + y1);
        const double bx = 0.5 * (x1 + x2), by = 0.5 * (y1 + y2);
        const double qx = 0.5 * (x2 + x3), qy = 0.5 * (y2 + y3);
        const double abx = 0.5 * (ax + bx), aby = 0.5 * (ay + by);
        const double bqx = 0.5 * (bx + qx), bqy = 0.5 * (by + qy);
        const double mx = 0.5 * (abx + bqx), my = 0.5 * (aby + bqy);
        cubic(ax, ay, abx, aby, mx, my, depth + 1);
        cubic(bqx, bqy, qx, qy, x3, y3, depth + 1);
    }
    double X(const FT_Vector* v) const { return px + scale * static_cast<double>(v->x); }
    double Y(const FT_Vector* v) const { return py + scale * static_cast<double>(v->y); }
};

// Every contour of the glyph's outline as segments (see the file comment for the rule).
void decompose(const FT_Outline& outline, Decomposer& d) {
    struct Point {
        double x, y;
        int kind; // 0 on the curve, 1 conic (quadratic) control, 2 cubic control
    };
    int first = 0;
    for (int c = 0; c < outline.n_contours; ++c) {
        const int last = outline.contours[c];
        const int n = last - first + 1;
        auto at = [&](int i) {
            const FT_Vector& v = outline.points[first + i];
            const char tag = outline.tags[first + i];
            const int kind = (tag & 1) ? 0 : (tag & 2) ? 2 : 1;
            return Point{d.X(&v), d.Y(&v), kind};
        };
        if (n < 2) {
            first = last + 1;
            continue;
        }
        int start = -1;
        for (int i = 0; i < n && start < 0; ++i)
            if (at(i).kind == 0) start = i;
        std::vector<Point> list;
        Point begin;
        if (start < 0) {
            // Only conic controls: the contour starts at the implied point between the last
            // and the first.
            const Point p0 = at(n - 1), p1 = at(0);
            begin = Point{0.5 * (p0.x + p1.x), 0.5 * (p0.y + p1.y), 0};
            for (int i = 0; i < n; ++i) list.push_back(at(i));
        } else {
            begin = at(start);
            for (int k = 1; k < n; ++k) list.push_back(at((start + k) % n));
        }
        list.push_back(begin); // closed back to where it began
        d.cx = d.sx = begin.x;
        d.cy = d.sy = begin.y;
        for (std::size_t i = 0; i < list.size();) {
            const Point& p = list[i];
            if (p.kind == 0) {
                d.line(p.x, p.y);
                ++i;
            } else if (p.kind == 1) {
                Point ctrl = p;
                for (++i; i < list.size(); ++i) {
                    const Point& q = list[i];
                    if (q.kind == 0) {
                        d.conic(ctrl.x, ctrl.y, q.x, q.y);
                        ++i;
                        break;
                    }
                    d.conic(ctrl.x, ctrl.y, 0.5 * (ctrl.x + q.x), 0.5 * (ctrl.y + q.y));
                    ctrl = q;
                }
            } else {
                // Cubic controls come in pairs followed by an on-curve point (CFF outlines).
                const Point& c2 = list[i + 1]; // exists: the list ends on the curve
                const Point& e = i + 2 < list.size() ? list[i + 2] : begin;
                d.cubic(p.x, p.y, c2.x, c2.y, e.x, e.y);
                i += 3;
            }
        }
        first = last + 1;
    }
}

std::string describe(std::uint32_t cp) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(cp));
    return text;
}

} // namespace

TextLayout layout_text(const std::string& font_path, const std::string& utf8, double thickness,
                       const Vec3d& offset, const SourceLoc& where) {
    std::vector<std::uint32_t> code_points;
    if (!decode_utf8(utf8, code_points))
        throw Error(ErrorKind::scene, where, "text string: not valid UTF-8");
    Face f;
    if (FT_Init_FreeType(&f.library) != 0)
        throw Error(ErrorKind::render, where, "cannot initialise FreeType");
    if (FT_New_Face(f.library, font_path.c_str(), 0, &f.face) != 0)
        throw Error(ErrorKind::missing_file, where,
                    "font \"" + font_path + "\": FreeType cannot read it as a TrueType font");
    const double units = f.face->units_per_EM > 0 ? f.face->units_per_EM : 1000.0;
    const double scale = 1.0 / units;
    const bool kerning = FT_HAS_KERNING(f.face);
    TextLayout out;
    double pen_x = 0.0;
    FT_UInt previous = 0;
    for (std::size_t i = 0; i < code_points.size(); ++i) {
        const FT_UInt index = FT_Get_Char_Index(f.face, code_points[i]);
        if (index == 0) out.missing.push_back(describe(code_points[i]));
        if (FT_Load_Glyph(f.face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) != 0 ||
            f.face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
            continue;
        const FT_GlyphSlot slot = f.face->glyph;
        // Measured (docs/povray-compat.md "text"): the first glyph's left side bearing is
        // cancelled, so its ink starts at x = 0.
        if (i == 0) pen_x = -scale * static_cast<double>(slot->metrics.horiBearingX);
        if (kerning && previous != 0) {
            FT_Vector k{0, 0};
            if (FT_Get_Kerning(f.face, previous, index, FT_KERNING_UNSCALED, &k) == 0)
                pen_x += scale * static_cast<double>(k.x);
        }
        const Vec3d shift = offset * static_cast<double>(i);
        auto g = std::make_shared<GlyphOutline>();
        Decomposer d{g.get(), scale, pen_x + shift.x, shift.y};
        decompose(slot->outline, d);
        g->even_odd = (slot->outline.flags & FT_OUTLINE_EVEN_ODD_FILL) != 0;
        g->z0 = shift.z;
        g->z1 = shift.z + thickness;
        if (!g->segments.empty()) {
            g->lo[0] = g->lo[1] = INFINITY;
            g->hi[0] = g->hi[1] = -INFINITY;
            for (const GlyphSegment& s : g->segments) {
                for (const double x : {s.x0, s.x1, s.x2, s.end_x()}) {
                    g->lo[0] = std::min(g->lo[0], x);
                    g->hi[0] = std::max(g->hi[0], x);
                }
                for (const double y : {s.y0, s.y1, s.y2, s.end_y()}) {
                    g->lo[1] = std::min(g->lo[1], y);
                    g->hi[1] = std::max(g->hi[1], y);
                }
            }
            out.glyphs.push_back(std::move(g));
        }
        pen_x += scale * static_cast<double>(slot->advance.x);
        previous = index;
    }
    return out;
}

} // namespace glint
