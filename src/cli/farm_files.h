#pragma once
// Files a farm job reads and writes besides its images: completeness checks, checkpoints,
// per-frame stats, and merging tiles into a frame.
#include "glint/image/film.h"
#include "glint/render/renderer.h"
#include "stderr_logger.h"

#include <string>
#include <vector>

namespace glint::cli {

// An output that exists and, for EXR, carries glint's "complete" attribute. Outputs are renamed
// into place only when written in full, so existence already means complete for other formats.
bool is_complete_output(const std::string& path);

// A checkpoint is an EXR of the partial frame with the finished tiles and the frame settings in
// its header. read_checkpoint returns false when it belongs to other settings.
void write_checkpoint(const std::string& path, const Film& film, const std::string& settings,
                      const Region& window, const std::vector<char>& tiles_done);
bool read_checkpoint(const std::string& path, const std::string& settings, const Region& window,
                     Film& film, std::vector<char>& tiles_done);

void write_stats(const std::string& path, int frame, int threads, const Region& window, int spp,
                 unsigned seed, double load_s, double build_s, const RenderStats& stats,
                 double write_s, double total_s, const std::vector<std::string>& outputs,
                 double bare_embree_s = -1.0);

// glint merge -o FRAME TILE...: checks that the tiles come from one frame's render settings,
// do not overlap and cover the frame, then writes it.
int run_merge(const std::vector<std::string>& tiles, const std::string& output,
              const std::string& ocio_config, StderrLogger& log);

} // namespace glint::cli
