// TrueType outlines through FreeType (FreeType 2 API reference, "Outline Processing":
// FT_Outline_Decompose hands every contour over as move/line/conic/cubic segments, with the
// implied on-curve midpoints of consecutive TrueType off-curve points already inserted).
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
    bool open = false;

    void close() {
        if (open && (cx != sx || cy != sy)) line(sx, sy);
        open = false;
    }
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

int move_to(const FT_Vector* to, void* user) {
    auto& d = *static_cast<Decomposer*>(user);
    d.close();
    d.cx = d.sx = d.X(to);
    d.cy = d.sy = d.Y(to);
    d.open = true;
    return 0;
}
int line_to(const FT_Vector* to, void* user) {
    auto& d = *static_cast<Decomposer*>(user);
    d.line(d.X(to), d.Y(to));
    return 0;
}
int conic_to(const FT_Vector* c, const FT_Vector* to, void* user) {
    auto& d = *static_cast<Decomposer*>(user);
    d.conic(d.X(c), d.Y(c), d.X(to), d.Y(to));
    return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto& d = *static_cast<Decomposer*>(user);
    d.cubic(d.X(c1), d.Y(c1), d.X(c2), d.Y(c2), d.X(to), d.Y(to));
    return 0;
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
    FT_Outline_Funcs funcs{};
    funcs.move_to = move_to;
    funcs.line_to = line_to;
    funcs.conic_to = conic_to;
    funcs.cubic_to = cubic_to;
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
        FT_Outline_Decompose(&slot->outline, &funcs, &d);
        d.close();
        g->even_odd = (slot->outline.flags & FT_OUTLINE_EVEN_ODD_FILL) != 0;
        g->z0 = shift.z;
        g->z1 = shift.z + thickness;
        if (!g->segments.empty()) {
            g->lo[0] = g->lo[1] = INFINITY;
            g->hi[0] = g->hi[1] = -INFINITY;
            for (const GlyphSegment& s : g->segments) {
                for (const double x : {s.x0, s.x1, s.x2}) {
                    g->lo[0] = std::min(g->lo[0], x);
                    g->hi[0] = std::max(g->hi[0], x);
                }
                for (const double y : {s.y0, s.y1, s.y2}) {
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
