#include "glint/render/pixel_estimator.h"

#include "glint/render/sampler.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace glint {

namespace {

float spread(const Color (&c)[4]) {
    float s = 0.0f;
    for (int b = 0; b < Color::k_bands; ++b) {
        const float lo = std::min({c[0][b], c[1][b], c[2][b], c[3][b]});
        const float hi = std::max({c[0][b], c[1][b], c[2][b], c[3][b]});
        s = std::max(s, hi - lo);
    }
    return s;
}

Color mean(const Color (&c)[4]) {
    Color m;
    for (int b = 0; b < Color::k_bands; ++b)
        m[b] = static_cast<float>((double(c[0][b]) + c[1][b] + c[2][b] + c[3][b]) * 0.25);
    return m;
}

} // namespace

PixelEstimator::PixelEstimator(const RenderScene& scene, std::uint32_t seed)
    : m_scene(scene), m_shading(scene.shading()), m_seed(seed),
      m_filter(scene.quality.filter, scene.quality.filter_radius) {}

// A non-finite sample is counted (with the first pixel) and kept out: it becomes black in an
// adaptive square and is skipped in a sample average.
Color PixelEstimator::sample_at(double px, double py, int x, int y, RenderStats& stats) const {
    Ray ray = m_scene.camera->generate(px, py);
    ++stats.rays.camera;
    const Color c = m_scene.integrator->radiance(ray, m_shading, stats.rays);
    if (c.is_finite()) return c;
    if (stats.nonfinite_samples++ == 0) {
        stats.first_nonfinite_x = x;
        stats.first_nonfinite_y = y;
    }
    return Color(std::numeric_limits<float>::quiet_NaN());
}

Color PixelEstimator::samples(int x, int y, RenderStats& stats) const {
    const auto spp = static_cast<std::uint32_t>(m_scene.image.samples_per_pixel);
    const auto pixel_index = static_cast<std::uint32_t>(y * m_scene.image.width + x);
    const bool random = m_scene.quality.pattern == SamplePattern::random;
    double sum[3] = {0.0, 0.0, 0.0};
    std::uint32_t finite = 0;
    for (std::uint32_t s = 0; s < spp; ++s) {
        // One stratified sample is the pixel centre, whatever the filter.
        const SamplePoint sp = random ? random_pixel_sample(pixel_index, s, m_seed)
                                      : pixel_sample(pixel_index, s, spp, m_seed);
        const bool centre = !random && spp == 1;
        const double ox = centre ? 0.0 : m_filter.offset(sp.x);
        const double oy = centre ? 0.0 : m_filter.offset(sp.y);
        const Color c = sample_at(x + 0.5 + ox, y + 0.5 + oy, x, y, stats);
        if (!c.is_finite()) continue;
        for (int b = 0; b < 3; ++b) sum[b] += c[b];
        ++finite;
    }
    if (finite == 0) return Color(0.0f);
    return Color(static_cast<float>(sum[0] / finite), static_cast<float>(sum[1] / finite),
                 static_cast<float>(sum[2] / finite));
}

Color PixelEstimator::refine(double x, double y, double size, const Color (&c)[4], int depth,
                             int px, int py, RenderStats& stats) const {
    if (depth >= m_scene.quality.adaptive_depth ||
        spread(c) <= static_cast<float>(m_scene.quality.adaptive_threshold))
        return mean(c);
    const double h = size * 0.5;
    auto at = [&](double sx, double sy) {
        const Color v = sample_at(sx, sy, px, py, stats);
        return v.is_finite() ? v : Color(0.0f);
    };
    const Color top = at(x + h, y), left = at(x, y + h), mid = at(x + h, y + h),
                right = at(x + size, y + h), bottom = at(x + h, y + size);
    const Color q[4] = {
        refine(x, y, h, {c[0], top, left, mid}, depth + 1, px, py, stats),
        refine(x + h, y, h, {top, c[1], mid, right}, depth + 1, px, py, stats),
        refine(x, y + h, h, {left, mid, c[2], bottom}, depth + 1, px, py, stats),
        refine(x + h, y + h, h, {mid, right, bottom, c[3]}, depth + 1, px, py, stats)};
    return mean(q);
}

void PixelEstimator::render_block(const Region& block, Film& film, RenderStats& stats, int film_x0,
                                  int film_y0) const {
    if (m_scene.quality.adaptive_threshold <= 0.0) {
        for (int y = block.y0; y < block.y1; ++y)
            for (int x = block.x0; x < block.x1; ++x)
                film.set_pixel(x - film_x0, y - film_y0, samples(x, y, stats));
        return;
    }
    // The block's corner grid first: (w + 1) × (h + 1) samples at integer positions.
    const int w = block.width(), h = block.height();
    std::vector<Color> corners(static_cast<std::size_t>(w + 1) * (h + 1));
    for (int j = 0; j <= h; ++j)
        for (int i = 0; i <= w; ++i) {
            const int px = std::min(block.x0 + i, block.x1 - 1);
            const int py = std::min(block.y0 + j, block.y1 - 1);
            const Color v = sample_at(block.x0 + i, block.y0 + j, px, py, stats);
            corners[static_cast<std::size_t>(j) * (w + 1) + i] = v.is_finite() ? v : Color(0.0f);
        }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            auto corner = [&](int di, int dj) {
                return corners[static_cast<std::size_t>(j + dj) * (w + 1) + i + di];
            };
            const Color c[4] = {corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1)};
            const int x = block.x0 + i, y = block.y0 + j;
            film.set_pixel(x - film_x0, y - film_y0, refine(x, y, 1.0, c, 0, x, y, stats));
        }
}

Color PixelEstimator::pixel(int x, int y, RenderStats& stats) const {
    Film one(1, 1);
    render_block(Region{x, y, x + 1, y + 1}, one, stats, x, y);
    return one.pixel(0, 0);
}

} // namespace glint
