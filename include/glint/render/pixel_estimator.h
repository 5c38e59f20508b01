#pragma once
// What one pixel's value is: the samples a pixel gets and how they are combined. Either spp
// samples (stratified or random, placed by the pixel filter) averaged, or Whitted's adaptive
// supersampling (CACM 23(6) 1980, §4; POV-Ray's +AM2): the pixel's corners are traced, and a
// square whose corners differ by more than the threshold (largest per-channel spread) is split
// in four, up to adaptive_depth times; a square's value is the mean of its corners or of its
// quarters. Every sample is a function of its image position and the seed only, so corners
// shared by neighbouring pixels are traced once per block and the result never depends on the
// tiling.
//
// Coverage alpha (1 for a sample whose camera ray hits a surface the camera sees, else 0) and
// the Hall-term AOVs go through the same estimator as the colour, sample by sample, so they are
// coverage fractions and sum to the colour; the first-hit AOVs (depth, position, normals,
// albedo, ids) come from one ray through the pixel centre; cryptomatte from one intersect-only
// ray per sample position (docs/aovs.md).
#include "glint/image/film.h"
#include "glint/render/pixel_filter.h"
#include "glint/render/render_scene.h"
#include "glint/render/renderer.h"

#include <array>
#include <atomic>
#include <utility>
#include <vector>

namespace glint {

class PixelEstimator {
  public:
    // `cancel` (if given) is looked at before every sample: a stop ends a block within one
    // sample, however many samples a pixel has.
    PixelEstimator(const RenderScene& scene, std::uint32_t seed,
                   const std::atomic<bool>* cancel = nullptr);
    // Renders the pixels of `block` into `film` (made by make_film for this scene), whose
    // pixel (0, 0) is image pixel (film_x0, film_y0). Returns false when `cancel` stopped it:
    // the block's pixels are then incomplete and must not be used.
    bool render_block(const Region& block, Film& film, RenderStats& stats, int film_x0 = 0,
                      int film_y0 = 0) const;
    // One pixel, exactly as render_block gives it.
    Color pixel(int x, int y, RenderStats& stats) const;

  private:
    // A sample's values: colour, alpha, then (with Hall-term AOVs) the seven terms' colours.
    static constexpr std::size_t k_plain = 4;
    static constexpr std::size_t k_split = 4 + 3 * k_hall_term_count;
    template <std::size_t N> using Value = std::array<float, N>;

    template <std::size_t N>
    Value<N> sample_at(double px, double py, int x, int y, RenderStats& stats) const;
    template <std::size_t N> Value<N> samples(int x, int y, RenderStats& stats) const;
    template <std::size_t N>
    Value<N> refine(double x, double y, double size, const Value<N> (&c)[4], int depth, int px,
                    int py, RenderStats& stats) const;
    template <std::size_t N>
    void render_values(const Region& block, Film& film, RenderStats& stats, int film_x0,
                       int film_y0) const;
    template <std::size_t N> void store(Film& film, int x, int y, const Value<N>& v) const;
    // The first-hit AOVs of image pixel (x, y) into film pixel (fx, fy).
    void first_hit(int x, int y, Film& film, int fx, int fy, RenderStats& stats) const;
    // The cryptomatte AOVs of image pixel (x, y) into film pixel (fx, fy).
    void cryptomatte(int x, int y, Film& film, int fx, int fy, RenderStats& stats) const;

    const RenderScene& m_scene;
    ShadingScene m_shading;
    std::uint32_t m_seed;
    const std::atomic<bool>* m_cancel = nullptr;
    bool stopped() const { return m_cancel && m_cancel->load(std::memory_order_relaxed); }
    PixelFilterSampler m_filter;
    // (AOV, index in Film::layers) of the scene's first-hit, Hall-term and cryptomatte AOVs.
    std::vector<std::pair<Aov, std::size_t>> m_first_hit, m_hall, m_crypto;
    // The cryptomatte id of each material (RenderScene::material_names), when one is asked.
    std::vector<float> m_material_ids;
};

} // namespace glint
