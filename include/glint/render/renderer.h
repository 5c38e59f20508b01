#pragma once
// Stage 5, render: tiles scheduled with TBB; per pixel, samples through the integrator, averaged
// with a box filter into the film. Non-finite samples are counted and kept out of the image.
#include "glint/image/film.h"
#include "glint/render/render_scene.h"

#include <cstdint>
#include <functional>

namespace glint {

struct RenderOptions {
    int threads = 0;    // 0 = every core TBB may use
    int tile_size = 32; // pixels per tile side
    std::uint32_t seed = 0;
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

RenderResult render(const RenderScene& scene, const RenderOptions& options);

// Renders one pixel alone, exactly as `render` would (same samples), for debugging and tests.
Color render_pixel(const RenderScene& scene, int x, int y, std::uint32_t seed, RenderStats& stats);

} // namespace glint
