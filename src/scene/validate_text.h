#pragma once
// The `text` shape of a scene file (docs/scene-format.md "text"): finds the font, checks the keys
// and lays the string out into glyph solids (glint/geometry/font.h).
#include "glint/scene/scene_desc.h"
#include "object_reader.h"

namespace glint {

// Problems go to the reader's diagnostics; a font that is not found throws
// Error(ErrorKind::missing_file) naming the folders searched.
void read_text_shape(ObjectReader& reader, double max_coordinate, ShapeDesc& shape);

} // namespace glint
