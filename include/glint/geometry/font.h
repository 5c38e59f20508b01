#pragma once
// Lays out a `text` shape's string in a TrueType font (POV-Ray 3.7 manual §3.4.5.1.16 "Text"),
// read with FreeType: one extruded outline per visible glyph, in text space (1 unit = the font's
// em). The layout is what POV-Ray 3.7 draws, measured by rendering (docs/povray-compat.md
// "text"): the pen starts so that the first glyph's left side bearing is cancelled, advances by
// each glyph's advance width plus the font's kerning ('kern' table) for the pair, and every
// character after the first is moved by `offset` more than the one before it.
#include "glint/core/error.h"
#include "glint/core/math.h"
#include "glint/geometry/glyph.h"

#include <memory>
#include <string>
#include <vector>

namespace glint {

struct TextLayout {
    std::vector<std::shared_ptr<const GlyphOutline>> glyphs; // visible glyphs only (not spaces)
    std::vector<std::string> missing;                        // characters the font lacks
};

// Throws Error(ErrorKind::missing_file) when FreeType cannot open the font and
// Error(ErrorKind::scene) when `utf8` is not valid UTF-8; `where` locates both.
TextLayout layout_text(const std::string& font_path, const std::string& utf8, double thickness,
                       const Vec3d& offset, const SourceLoc& where);

} // namespace glint
