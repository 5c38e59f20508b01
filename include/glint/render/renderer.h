#pragma once
// Stage 5, render: tiles scheduled with TBB; per pixel, samples through the integrator, averaged
// with a box filter into the film. Non-finite samples are counted and kept out of the image.
#include "glint/image/film.h"
#include "glint/render/render_scene.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace glint {

struct RenderOptions {
    int threads = 0;             // 0 = every core TBB may use
    int tile_size = 32;          // pixels per tile side
    bool record_queries = false; // keep every scene query in RenderStats::rays.recorded
    std::uint32_t seed = 0;
    Region region; // only these pixels are rendered (the rest of the film stays 0)
    // Checked before every tile and every sample: when it becomes true the render stops
    // within one sample per thread and throws Error(interrupted); the tiles left unfinished
    // are not marked done.
    const std::atomic<bool>* cancel = nullptr;
    // Resume: tiles already rendered (1 = done, in tile order) with their pixels in `resume_film`;
    // on return (also when interrupted) it says which tiles the result holds.
    std::vector<char>* tiles_done = nullptr;
    const Film* resume_film = nullptr;
    // Called after each finished tile with (tiles done, tiles total); may be called from any
    // render thread, but never concurrently.
    std::function<void(int, int)> progress;
};

struct RenderStats {
    RayCounters rays;
    std::uint64_t nonfinite_samples = 0;
    int first_nonfinite_x = -1, first_nonfinite_y = -1; // lowest such pixel index
    double seconds = 0.0;
};

struct RenderResult {
    Film film;
    RenderStats stats;
};

// An empty film for `scene` at width × height: colour, coverage alpha and one layer per AOV
// the scene asks for (scene.image.aovs, in order).
Film make_film(const RenderScene& scene, int width, int height);

// Throws Error(interrupted) when options.cancel fires; the partial film is in `partial` then.
RenderResult render(const RenderScene& scene, const RenderOptions& options,
                    Film* partial = nullptr);

// The region rendered for `options` (the whole image when options.region is empty), clipped.
Region effective_region(const RenderScene& scene, const RenderOptions& options);

// Renders one pixel alone, exactly as `render` would (same samples), for debugging and tests.
// `cancel` (if given) is looked at before every sample; a stopped pixel's value is partial.
Color render_pixel(const RenderScene& scene, int x, int y, std::uint32_t seed, RenderStats& stats,
                   const std::atomic<bool>* cancel = nullptr);

} // namespace glint
