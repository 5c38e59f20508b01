#pragma once
// Files a farm job reads and writes besides its images: completeness checks, checkpoints,
// per-frame stats, and merging tiles into a frame.
#include "glint/image/film.h"
#include "glint/render/renderer.h"
#include "stderr_logger.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glint::cli {

// An output of a frame that needs no rendering again (--skip-existing; README "Farm"): an EXR
// that reads in full, carries glint:complete, is no checkpoint, has a width×height display
// window, `window` as its data window and only finite pixels; a PNG, JPEG or TIFF that decodes
// in full to window's size (a JPEG also ends with its EOI marker).
bool is_complete_output(const std::string& path, int width, int height, const Region& window);

// A checkpoint is an EXR of the partial frame marked glint:checkpoint, with the finished tiles
// and the frame settings in its header.
void write_checkpoint(const std::string& path, const Film& film, const std::string& settings,
                      const Region& window, const std::vector<char>& tiles_done);
// usable: `film` (width x height) and `tiles_done` are filled. other_settings: it belongs to
// another render (other settings, size or window). corrupt: unreadable, not a checkpoint, a
// damaged tile list or non-finite pixels (`problem` says which).
enum class CheckpointStatus { usable, other_settings, corrupt };
CheckpointStatus read_checkpoint(const std::string& path, const std::string& settings, int width,
                                 int height, const Region& window, Film& film,
                                 std::vector<char>& tiles_done, std::string& problem);

// glint render --bare-embree: a second render recorded the plain render's queries, and
// Embree traced them again in `seconds`.
struct BareEmbreeStats {
    double seconds = 0.0;
    std::uint64_t queries = 0;       // recorded by the second render
    double recording_render_s = 0.0; // that render's own time (slower: it records)
    bool same_rays = false;          // its ray counters equal the plain render's
};

// What the commit stage was given: each mesh shape (top level or in a definition) is one Embree
// triangle geometry, each definition placed by instances one Embree scene built once.
struct GeometryCounts {
    std::size_t shapes = 0; // top-level shapes, instances included
    std::size_t meshes = 0; // mesh shapes, top level and in definitions
    std::size_t definitions = 0;
    std::size_t instances = 0;
};

// `total_s` is the frame's whole wall time: for the first frame from the start of the command
// (load, build, render, write and what lies between them), for later ones from the previous
// frame's end.
void write_stats(const std::string& path, int frame, int threads, const Region& window, int spp,
                 unsigned seed, double load_s, double build_s, const RenderStats& stats,
                 double write_s, double total_s, const std::vector<std::string>& outputs,
                 const BareEmbreeStats* bare = nullptr, const GeometryCounts* geometry = nullptr);

// What identifies a scene for merging tiles and resuming checkpoints: SHA-256 (FIPS 180-4) over
// the SHA-256 of each file's bytes, in order (the scene, its includes, glTF files, textures), so
// the spelling of the paths does not matter and any change of content does. A file that cannot
// be read contributes "unreadable".
std::string content_sha256(const std::vector<std::string>& files);

// glint merge -o FRAME TILE...: checks that the tiles come from one frame's render settings,
// do not overlap and cover the frame, then writes it.
int run_merge(const std::vector<std::string>& tiles, const std::string& output,
              const std::string& ocio_config, StderrLogger& log);

} // namespace glint::cli
