#pragma once
// Stage 1, load: scene text -> IR. Resolves `include:` (paths relative to the including file),
// detects include cycles, and merges included sections into one document.
#include "glint/core/stop.h"
#include "glint/scene/ir.h"

#include <string>
#include <vector>

namespace glint {

// Parses one YAML/JSON text; `file_name` is used for locations only. `stop` (if given) is
// polled while the text is parsed (core/stop.h).
ir::NodePtr parse_yaml_text(const std::string& text, const std::string& file_name,
                            const StopToken* stop = nullptr);

// Loads a scene file and its includes. Throws Error(missing_file) when a file cannot be read and
// Error(scene) for syntax errors, conflicting includes and the limits of the README's "Limits"
// (include depth and count, alias expansion, nesting depth). `files` (if given) receives the
// canonical path of every file read: the scene file first, then its includes.
// `stop` (if given) is polled before each file is read and parsed (core/stop.h).
ir::NodePtr load_scene_file(const std::string& path, std::vector<std::string>* files = nullptr,
                            const StopToken* stop = nullptr);

// Applies one `--set key.path=value` override to a loaded document. The path's parent must exist
// (an override that matches nothing is an error); the last key may be new, so that a defaulted
// parameter can be set, and validation then rejects it if it is misspelt.
void apply_override(ir::Node& document, const std::string& assignment);

// Replaces every keyframed value ({keys: {frame: value}, interpolation: linear|smooth}) by its
// value at `frame`. Returns whether the document had any. Throws Error(scene) for bad keys.
bool evaluate_animation(ir::NodePtr& document, double frame);

} // namespace glint
