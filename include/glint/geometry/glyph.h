#pragma once
// One glyph of a `text` solid (POV-Ray 3.7 manual §3.4.5.1.16 "Text"): the glyph's outline, a set
// of closed contours of quadratic Bézier segments in the text's own xy plane (1 unit = the font's
// em), extruded along z from z0 to z1. The glyph region is the outline's filled area by the fill
// rule the font states (TrueType: non-zero winding, Apple TrueType Reference Manual ch. 1
// "Digitizing Letterform Designs"; FreeType's FT_OUTLINE_EVEN_ODD_FILL flag otherwise).
#include "glint/core/math.h"

#include <vector>

namespace glint {

// A quadratic Bézier p0 → p2 with control point p1; a straight segment has p1 at its midpoint,
// which is the same curve (degree elevation), so one intersection routine serves both. A cubic
// one (`cubic`: a prism's cubic or Bézier spline) runs p0 → p3 with control points p1, p2.
struct GlyphSegment {
    double x0, y0, x1, y1, x2, y2;
    double x3 = 0.0, y3 = 0.0;
    bool cubic = false;
    double end_x() const { return cubic ? x3 : x2; }
    double end_y() const { return cubic ? y3 : y2; }
};

struct GlyphOutline {
    std::vector<GlyphSegment> segments; // closed contours, in text space (pen position applied)
    double lo[2] = {0.0, 0.0}, hi[2] = {0.0, 0.0}; // xy box of every control point
    double z0 = 0.0, z1 = 1.0;                     // the extrusion, z0 < z1
    bool even_odd = false;                         // fill rule: false = non-zero winding
    // A prism's conic_sweep: the outline scaled by z, {z·(x, y) : (x, y) in the region} at each
    // z in [z0, z1] (both of one sign), the cone from the origin (measured against POV-Ray's
    // trace(): at height 0.5 of a conic prism the outline is half size).
    bool conic = false;
};

// A `prism` shape (docs/scene-format.md "prism") is held as a glyph outline extruded along the
// glyph's z: its frame swaps y and z (row vectors: glyph (x, y, z) · frame = prism (x, z, y)),
// and is its own inverse.
inline Mat4d prism_frame() {
    return Mat4d(1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
}

// The winding number of the outline about the 2D point (x, y), counted with the same crossing
// rule the ray intersection uses (solid_glyph.cpp), so both agree on every point.
int glyph_winding(const GlyphOutline& g, double x, double y);

// True when a winding number is inside by the outline's fill rule.
inline bool glyph_filled(const GlyphOutline& g, int winding) {
    return g.even_odd ? (winding & 1) != 0 : winding != 0;
}

} // namespace glint
