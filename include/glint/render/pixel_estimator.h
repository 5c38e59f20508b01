#pragma once
// What one pixel's value is: the samples a pixel gets and how they are combined. Either spp
// samples (stratified or random, placed by the pixel filter) averaged, or Whitted's adaptive
// supersampling (CACM 23(6) 1980, §4; POV-Ray's +AM2): the pixel's corners are traced, and a
// square whose corners differ by more than the threshold (largest per-channel spread) is split
// in four, up to adaptive_depth times; a square's value is the mean of its corners or of its
// quarters. Every sample is a function of its image position and the seed only, so corners
// shared by neighbouring pixels are traced once per block and the result never depends on the
// tiling.
#include "glint/image/film.h"
#include "glint/render/pixel_filter.h"
#include "glint/render/render_scene.h"
#include "glint/render/renderer.h"

namespace glint {

class PixelEstimator {
  public:
    PixelEstimator(const RenderScene& scene, std::uint32_t seed);
    // Renders the pixels of `block` into `film`, whose pixel (0, 0) is image pixel
    // (film_x0, film_y0).
    void render_block(const Region& block, Film& film, RenderStats& stats, int film_x0 = 0,
                      int film_y0 = 0) const;
    // One pixel, exactly as render_block gives it.
    Color pixel(int x, int y, RenderStats& stats) const;

  private:
    Color sample_at(double px, double py, int x, int y, RenderStats& stats) const;
    Color samples(int x, int y, RenderStats& stats) const;
    Color refine(double x, double y, double size, const Color (&c)[4], int depth, int px, int py,
                 RenderStats& stats) const;

    const RenderScene& m_scene;
    ShadingScene m_shading;
    std::uint32_t m_seed;
    PixelFilterSampler m_filter;
};

} // namespace glint
