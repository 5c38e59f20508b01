#pragma once
// Outputs may not replace inputs: `-o` and `--stats` naming the scene file or a file it includes
// (e.g. `--stats scene.yaml`) are refused before anything renders, as are outputs whose folder
// cannot be written.
#include <string>
#include <vector>

namespace glint::cli {

// `inputs`: canonical paths (SceneDesc::input_files). `outputs` and `stats` are templates
// expanded for every frame of `frames` when `numbered`. Throws Error(scene) naming the first
// output that is an input.
void refuse_outputs_naming_inputs(const std::vector<std::string>& inputs,
                                  const std::vector<std::string>& outputs, const std::string& stats,
                                  const std::vector<int>& frames, bool numbered);

// Every output's folder (and --stats's) exists and can be written, checked before the render so
// that a frame is not rendered for hours and then lost (exit 4 at write time). `outputs` and
// `stats` are templates as above. Throws Error(output) naming the first output whose folder is
// missing or not writable.
void require_output_folders(const std::vector<std::string>& outputs, const std::string& stats,
                            const std::vector<int>& frames, bool numbered);

} // namespace glint::cli
