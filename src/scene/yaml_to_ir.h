#pragma once
// The first YAML document of a text straight into the IR, from yaml-cpp's parser events: no
// yaml-cpp node tree is built (it cost a few hundred bytes a node and a second walk), and the
// stop is polled while the parse runs, so a stop lands within one large file's parse too
// (issue 17, "stops are prompt everywhere").
#include "fast_lists.h"

#include "glint/core/error.h"
#include "glint/core/stop.h"
#include "glint/scene/ir.h"

#include <string>

namespace glint {

// README "Limits": maps and lists nested deeper than this are refused (every later stage walks
// the IR recursively; real scenes nest about 8 levels).
inline constexpr int k_max_nesting = 256;

// Every node carries the file's line and column of its start (`fast` maps positions in a text
// whose fast lists were cut back to the file's, and fills the lists' nodes). Map keys must be
// scalars and unique: the others go to `diagnostics`, their values unread. A syntax error throws
// yaml-cpp's YAML::Exception, with its mark in `text`; nesting past k_max_nesting throws
// Error(scene) once the text has parsed; `stop` (if given) throws Error(interrupted).
ir::NodePtr yaml_to_ir(const std::string& text, const std::string& file, FastLists& fast,
                       Diagnostics& diagnostics, const StopToken* stop);

} // namespace glint
