#include "glint/render/renderer.h"

#include "glint/core/error.h"
#include "glint/render/pixel_estimator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <pmmintrin.h>
#include <xmmintrin.h>

namespace glint {

namespace {

// Flush denormals to zero in every render thread (Embree's recommendation; numerics.md §0
// item 10). It changes only results below 1e-38.
void enable_ftz_daz() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

} // namespace

Color render_pixel(const RenderScene& scene, int x, int y, std::uint32_t seed, RenderStats& stats,
                   const std::atomic<bool>* cancel) {
    enable_ftz_daz();
    return PixelEstimator(scene, seed, cancel).pixel(x, y, stats);
}

Region effective_region(const RenderScene& scene, const RenderOptions& options) {
    const int width = scene.image.width, height = scene.image.height;
    if (options.region.empty()) return Region{0, 0, width, height};
    const Region& r = options.region;
    return Region{std::clamp(r.x0, 0, width), std::clamp(r.y0, 0, height),
                  std::clamp(r.x1, 0, width), std::clamp(r.y1, 0, height)};
}

RenderResult render(const RenderScene& scene, const RenderOptions& options, Film* partial) {
    const auto start = std::chrono::steady_clock::now();
    const int width = scene.image.width, height = scene.image.height;
    const Region region = effective_region(scene, options);
    const int tile = options.tile_size > 0 ? options.tile_size : 32;
    // Tiles cover the region only; a pixel's value never depends on the tiling (seeds are per
    // pixel and sample), so any split of a frame gives the same bits.
    const int tiles_x = (region.x1 - region.x0 + tile - 1) / tile;
    const int tiles_y = (region.y1 - region.y0 + tile - 1) / tile;
    const int tile_count = std::max(0, tiles_x * tiles_y);

    RenderResult result{make_film(scene, width, height), RenderStats{}};
    std::vector<char> done(static_cast<std::size_t>(tile_count), 0);
    // A checkpoint resumes only into a film of the same channels (alpha and AOV layers).
    auto same_channels = [&](const Film& f) {
        if (f.alpha.size() != result.film.alpha.size()) return false;
        if (f.layers.size() != result.film.layers.size()) return false;
        for (std::size_t i = 0; i < f.layers.size(); ++i)
            if (f.layers[i].channels != result.film.layers[i].channels) return false;
        return true;
    };
    if (options.tiles_done && options.resume_film && options.tiles_done->size() == done.size() &&
        options.resume_film->width == width && options.resume_film->height == height &&
        same_channels(*options.resume_film)) {
        done = *options.tiles_done;
        result.film = *options.resume_film;
    }
    const PixelEstimator estimator(scene, options.seed, options.cancel);
    std::mutex merge_mutex;
    int tiles_finished = static_cast<int>(std::count(done.begin(), done.end(), 1));
    std::atomic<bool> interrupted{false};

    auto render_tiles = [&](const tbb::blocked_range<int>& range) {
        enable_ftz_daz();
        for (int t = range.begin(); t != range.end(); ++t) {
            if (done[static_cast<std::size_t>(t)]) continue;
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                interrupted = true;
                return;
            }
            RenderStats local;
            local.rays.record = options.record_queries;
            const int x0 = region.x0 + (t % tiles_x) * tile, y0 = region.y0 + (t / tiles_x) * tile;
            const int x1 = std::min(x0 + tile, region.x1), y1 = std::min(y0 + tile, region.y1);
            if (!estimator.render_block(Region{x0, y0, x1, y1}, result.film, local)) {
                // Stopped within the tile: it stays undone, exactly as a stop between tiles
                // leaves it (a checkpoint records only finished tiles; resume renders it anew).
                interrupted = true;
                return;
            }

            std::lock_guard<std::mutex> lock(merge_mutex);
            done[static_cast<std::size_t>(t)] = 1;
            RenderStats& total = result.stats;
            total.rays += local.rays;
            if (local.nonfinite_samples > 0) {
                // Keep the first bad pixel in scan order, whatever order tiles finish in.
                const long long mine = static_cast<long long>(local.first_nonfinite_y) * width +
                                       local.first_nonfinite_x;
                const long long theirs = static_cast<long long>(total.first_nonfinite_y) * width +
                                         total.first_nonfinite_x;
                if (total.nonfinite_samples == 0 || mine < theirs) {
                    total.first_nonfinite_x = local.first_nonfinite_x;
                    total.first_nonfinite_y = local.first_nonfinite_y;
                }
                total.nonfinite_samples += local.nonfinite_samples;
            }
            ++tiles_finished;
            if (options.progress) options.progress(tiles_finished, tile_count);
        }
    };

    const int concurrency =
        options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(concurrency);
    arena.execute(
        [&] { tbb::parallel_for(tbb::blocked_range<int>(0, tile_count, 1), render_tiles); });

    result.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.tiles_done) *options.tiles_done = done;
    if (interrupted) {
        if (partial) *partial = std::move(result.film);
        throw Error(ErrorKind::interrupted, "render interrupted");
    }
    return result;
}

} // namespace glint
