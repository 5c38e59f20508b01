#include "glint/render/pixel_estimator.h"

#include "glint/image/cryptomatte.h"
#include "glint/render/sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace glint {

namespace {

// The adaptive criterion looks at the colour only (the first three values), as before there
// were other values to carry.
template <std::size_t N> float spread(const std::array<float, N> (&c)[4]) {
    float s = 0.0f;
    for (int b = 0; b < Color::k_bands; ++b) {
        const float lo = std::min({c[0][b], c[1][b], c[2][b], c[3][b]});
        const float hi = std::max({c[0][b], c[1][b], c[2][b], c[3][b]});
        s = std::max(s, hi - lo);
    }
    return s;
}

template <std::size_t N> std::array<float, N> mean(const std::array<float, N> (&c)[4]) {
    std::array<float, N> m;
    for (std::size_t b = 0; b < N; ++b)
        m[b] = static_cast<float>((double(c[0][b]) + c[1][b] + c[2][b] + c[3][b]) * 0.25);
    return m;
}

template <std::size_t N> bool all_finite(const std::array<float, N>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

// Where sample s of a pixel's spp lies, as an offset from the pixel centre: stratified or
// random, placed by the pixel filter; one stratified sample is the centre, whatever the filter.
// The colour and cryptomatte use the same positions.
struct SampleOffset {
    double x, y;
};
SampleOffset sample_offset(const PixelFilterSampler& filter, std::uint32_t pixel_index,
                           std::uint32_t s, std::uint32_t spp, std::uint32_t seed, bool random) {
    const SamplePoint sp = random ? random_pixel_sample(pixel_index, s, seed)
                                  : pixel_sample(pixel_index, s, spp, seed);
    if (!random && spp == 1) return {0.0, 0.0};
    return {filter.offset(sp.x), filter.offset(sp.y)};
}

} // namespace

Film make_film(const RenderScene& scene, int width, int height) {
    Film film(width, height);
    film.alpha.assign(static_cast<std::size_t>(width) * height, 0.0f);
    for (Aov aov : scene.image.aovs) {
        FilmLayer layer{aov_channels(aov), {}};
        layer.data.assign(static_cast<std::size_t>(width) * height * layer.channels.size(), 0.0f);
        film.layers.push_back(std::move(layer));
    }
    return film;
}

PixelEstimator::PixelEstimator(const RenderScene& scene, std::uint32_t seed,
                               const std::atomic<bool>* cancel)
    : m_scene(scene), m_shading(scene.shading()), m_seed(seed), m_cancel(cancel),
      m_filter(scene.quality.filter, scene.quality.filter_radius) {
    for (std::size_t i = 0; i < scene.image.aovs.size(); ++i) {
        const Aov aov = scene.image.aovs[i];
        (is_first_hit_aov(aov) ? m_first_hit
         : is_hall_aov(aov)    ? m_hall
                               : m_crypto)
            .emplace_back(aov, i);
    }
    if (!m_crypto.empty())
        for (std::size_t m = 0; m < scene.material_names.size(); ++m)
            m_material_ids.push_back(cryptomatte_id(
                cryptomatte_material_name(scene.material_names[m], static_cast<std::uint32_t>(m))));
}

// A non-finite sample is counted (with the first pixel) and kept out: it becomes black in an
// adaptive square and is skipped in a sample average.
template <std::size_t N>
PixelEstimator::Value<N> PixelEstimator::sample_at(double px, double py, int x, int y,
                                                   RenderStats& stats) const {
    // Outside the projection (a fisheye's corners) POV-Ray shoots no ray and the pixel is
    // black; here the sample is black and transparent (docs/povray-compat.md "Angular cameras").
    if (!m_scene.camera->sees(px, py)) return Value<N>{};
    Ray ray = m_scene.camera->generate(px, py);
    // The footprint of one sample: a pixel at 1 spp, shrinking as 1/√spp with more samples
    // (each covers less of the pixel), never below 1/8 pixel (as pbrt-v4's
    // RayIntegrator::EvaluatePixelSample scales them, by max(1/8, 1/√spp)).
    RayDifferential differential;
    if (m_shading.uses_differentials) {
        const double spp = static_cast<double>(m_scene.image.samples_per_pixel);
        differential = m_scene.camera->differential(px, py, std::max(0.125, 1.0 / std::sqrt(spp)));
        ray.differential = &differential;
    }
    ++stats.rays.camera;
    bool hit = false;
    Value<N> v;
    Color c;
    if constexpr (N == k_plain) {
        c = m_scene.integrator->camera_radiance(ray, m_shading, stats.rays, hit, nullptr);
    } else {
        HallTerms terms;
        c = m_scene.integrator->camera_radiance(ray, m_shading, stats.rays, hit, &terms);
        for (std::size_t k = 0; k < k_hall_term_count; ++k)
            for (int b = 0; b < 3; ++b) v[4 + 3 * k + b] = terms[k][b];
    }
    for (int b = 0; b < 3; ++b) v[b] = c[b];
    v[3] = hit ? 1.0f : 0.0f;
    if (all_finite(v)) return v;
    if (stats.nonfinite_samples++ == 0) {
        stats.first_nonfinite_x = x;
        stats.first_nonfinite_y = y;
    }
    v.fill(std::numeric_limits<float>::quiet_NaN());
    return v;
}

template <std::size_t N>
PixelEstimator::Value<N> PixelEstimator::samples(int x, int y, RenderStats& stats) const {
    const auto spp = static_cast<std::uint32_t>(m_scene.image.samples_per_pixel);
    const auto pixel_index = static_cast<std::uint32_t>(y * m_scene.image.width + x);
    const bool random = m_scene.quality.pattern == SamplePattern::random;
    std::array<double, N> sum{};
    std::uint32_t finite = 0;
    for (std::uint32_t s = 0; s < spp; ++s) {
        if (stopped()) break; // the block is thrown away (render_block returns false)
        const SampleOffset o = sample_offset(m_filter, pixel_index, s, spp, m_seed, random);
        const Value<N> c = sample_at<N>(x + 0.5 + o.x, y + 0.5 + o.y, x, y, stats);
        if (!std::isfinite(c[0])) continue;
        for (std::size_t b = 0; b < N; ++b) sum[b] += c[b];
        ++finite;
    }
    Value<N> v;
    for (std::size_t b = 0; b < N; ++b)
        v[b] = finite == 0 ? 0.0f : static_cast<float>(sum[b] / finite);
    return v;
}

template <std::size_t N>
PixelEstimator::Value<N> PixelEstimator::refine(double x, double y, double size,
                                                const Value<N> (&c)[4], int depth, int px, int py,
                                                RenderStats& stats) const {
    if (depth >= m_scene.quality.adaptive_depth ||
        spread(c) <= static_cast<float>(m_scene.quality.adaptive_threshold))
        return mean(c);
    const double h = size * 0.5;
    auto at = [&](double sx, double sy) {
        const Value<N> v = sample_at<N>(sx, sy, px, py, stats);
        return std::isfinite(v[0]) ? v : Value<N>{};
    };
    const Value<N> top = at(x + h, y), left = at(x, y + h), mid = at(x + h, y + h),
                   right = at(x + size, y + h), bottom = at(x + h, y + size);
    const Value<N> q[4] = {
        refine<N>(x, y, h, {c[0], top, left, mid}, depth + 1, px, py, stats),
        refine<N>(x + h, y, h, {top, c[1], mid, right}, depth + 1, px, py, stats),
        refine<N>(x, y + h, h, {left, mid, c[2], bottom}, depth + 1, px, py, stats),
        refine<N>(x + h, y + h, h, {mid, right, bottom, c[3]}, depth + 1, px, py, stats)};
    return mean(q);
}

template <std::size_t N>
void PixelEstimator::store(Film& film, int x, int y, const Value<N>& v) const {
    film.set_pixel(x, y, Color(v[0], v[1], v[2]));
    if (!film.alpha.empty()) film.alpha[film.index(x, y)] = v[3];
    if constexpr (N == k_split)
        for (const auto& [aov, layer] : m_hall) {
            const std::size_t k = hall_term_index(aov);
            float* p = film.layers[layer].at(film.width, x, y);
            for (int b = 0; b < 3; ++b) p[b] = v[4 + 3 * k + b];
        }
}

template <std::size_t N>
void PixelEstimator::render_values(const Region& block, Film& film, RenderStats& stats, int film_x0,
                                   int film_y0) const {
    if (m_scene.quality.adaptive_threshold <= 0.0) {
        for (int y = block.y0; y < block.y1 && !stopped(); ++y)
            for (int x = block.x0; x < block.x1; ++x)
                store<N>(film, x - film_x0, y - film_y0, samples<N>(x, y, stats));
        return;
    }
    // The block's corner grid first: (w + 1) × (h + 1) samples at integer positions.
    const int w = block.width(), h = block.height();
    std::vector<Value<N>> corners(static_cast<std::size_t>(w + 1) * (h + 1));
    for (int j = 0; j <= h; ++j) {
        if (stopped()) return;
        for (int i = 0; i <= w; ++i) {
            const int px = std::min(block.x0 + i, block.x1 - 1);
            const int py = std::min(block.y0 + j, block.y1 - 1);
            const Value<N> v = sample_at<N>(block.x0 + i, block.y0 + j, px, py, stats);
            corners[static_cast<std::size_t>(j) * (w + 1) + i] =
                std::isfinite(v[0]) ? v : Value<N>{};
        }
    }
    for (int j = 0; j < h && !stopped(); ++j)
        for (int i = 0; i < w; ++i) {
            auto corner = [&](int di, int dj) {
                return corners[static_cast<std::size_t>(j + dj) * (w + 1) + i + di];
            };
            const Value<N> c[4] = {corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1)};
            const int x = block.x0 + i, y = block.y0 + j;
            store<N>(film, x - film_x0, y - film_y0, refine<N>(x, y, 1.0, c, 0, x, y, stats));
        }
}

void PixelEstimator::first_hit(int x, int y, Film& film, int fx, int fy, RenderStats& stats) const {
    const Ray ray = m_scene.camera->generate(x + 0.5, y + 0.5);
    const bool seen = m_scene.camera->sees(x + 0.5, y + 0.5);
    if (seen) ++stats.rays.camera;
    const Hit hit = seen ? m_shading.queries->intersect(ray, stats.rays) : Hit{};
    const Vec3d origin = ray.has_precise ? ray.precise_origin : to_double(ray.origin);
    const Vec3d d = (ray.has_precise ? ray.precise_direction : to_double(ray.direction));
    for (const auto& [aov, layer] : m_first_hit) {
        float* p = film.layers[layer].at(film.width, fx, fy);
        const std::size_t n = film.layers[layer].channels.size();
        if (!hit.valid()) {
            std::fill(p, p + n, 0.0f); // no surface: 0 in every first-hit AOV (docs/aovs.md)
            continue;
        }
        auto put = [p](const Vec3d& v) {
            p[0] = static_cast<float>(v.x);
            p[1] = static_cast<float>(v.y);
            p[2] = static_cast<float>(v.z);
        };
        switch (aov) {
        case Aov::depth: // distance from the camera plane, along the view axis
            p[0] = static_cast<float>(
                (hit.precise_position - origin).dot(m_scene.camera->forward().normalized()));
            break;
        case Aov::position:
            put(hit.precise_position + m_scene.render_origin);
            break;
        case Aov::normal:
            put(to_double(shading_normal_facing(hit, ray.direction)));
            break;
        case Aov::geometric_normal:
            put(to_double(hit.geometric_normal));
            break;
        case Aov::albedo: {
            const Vec3f facing = shading_normal_facing(hit, ray.direction);
            const Color a = (*m_shading.materials)[hit.material]->albedo(
                m_shading.surface_point(hit, facing, to_float(-d.normalized())));
            for (int b = 0; b < 3; ++b) p[b] = a[b];
            break;
        }
        case Aov::object_id: {
            const std::uint32_t shape = m_scene.accel->shape_of(hit.primitive);
            p[0] = shape == k_invalid_id ? 0.0f : static_cast<float>(shape + 1);
            break;
        }
        case Aov::material_id:
            p[0] = static_cast<float>(hit.material + 1);
            break;
        default:
            break;
        }
    }
}

// The ranking filter of Friedman & Jones (SIGGRAPH 2015 poster; Cryptomatte Specification,
// "Ranking Pixel Filter"): every camera sample's first hit gives one id per cryptomatte AOV; the
// samples are weighted equally (the pixel filter places them, filter importance sampling), each
// id's coverage is its share of the pixel's samples, and the ids are ranked by coverage. The
// samples are the stratified (or random) image.spp positions of `samples`, the colour's own
// without adaptive supersampling; with it too, since the adaptive corners are shared by
// neighbouring pixels and no per-pixel weight exists for them. Samples that miss add no id: the
// coverages of a pixel sum to its share of hits (its alpha without adaptive supersampling).
void PixelEstimator::cryptomatte(int x, int y, Film& film, int fx, int fy,
                                 RenderStats& stats) const {
    const auto spp = static_cast<std::uint32_t>(m_scene.image.samples_per_pixel);
    const auto pixel_index = static_cast<std::uint32_t>(y * m_scene.image.width + x);
    const bool random = m_scene.quality.pattern == SamplePattern::random;
    struct Count {
        float id;
        std::uint32_t n;
    };
    std::vector<Count> counts[2]; // objects, materials
    for (std::uint32_t s = 0; s < spp; ++s) {
        if (stopped()) break; // the block is thrown away (render_block returns false)
        const SampleOffset o = sample_offset(m_filter, pixel_index, s, spp, m_seed, random);
        if (!m_scene.camera->sees(x + 0.5 + o.x, y + 0.5 + o.y)) continue; // no ray: no id
        const Ray ray = m_scene.camera->generate(x + 0.5 + o.x, y + 0.5 + o.y);
        ++stats.rays.camera;
        const Hit hit = m_shading.queries->intersect(ray, stats.rays);
        if (!hit.valid()) continue;
        const std::uint32_t shape = m_scene.accel->shape_of(hit.primitive);
        const float ids[2] = {
            shape == k_invalid_id ? 0.0f : cryptomatte_id(cryptomatte_object_name(shape)),
            hit.material < m_material_ids.size() ? m_material_ids[hit.material] : 0.0f};
        for (int k = 0; k < 2; ++k) {
            if (ids[k] == 0.0f) continue;
            auto it = std::find_if(counts[k].begin(), counts[k].end(),
                                   [&](const Count& c) { return c.id == ids[k]; });
            if (it == counts[k].end())
                counts[k].push_back({ids[k], 1});
            else
                ++it->n;
        }
    }
    for (const auto& [aov, layer] : m_crypto) {
        std::vector<Count>& c = counts[aov == Aov::crypto_object ? 0 : 1];
        // Highest coverage first; equal coverages by id bits, so the order is reproducible.
        std::sort(c.begin(), c.end(), [](const Count& a, const Count& b) {
            return a.n != b.n ? a.n > b.n : cryptomatte_bits(a.id) < cryptomatte_bits(b.id);
        });
        float* p = film.layers[layer].at(film.width, fx, fy);
        for (std::size_t r = 0; r < static_cast<std::size_t>(k_cryptomatte_ranks); ++r) {
            const bool has = r < c.size();
            p[2 * r] = has ? c[r].id : 0.0f;
            p[2 * r + 1] =
                has ? static_cast<float>(static_cast<double>(c[r].n) / static_cast<double>(spp))
                    : 0.0f;
        }
    }
}

bool PixelEstimator::render_block(const Region& block, Film& film, RenderStats& stats, int film_x0,
                                  int film_y0) const {
    if (m_hall.empty())
        render_values<k_plain>(block, film, stats, film_x0, film_y0);
    else
        render_values<k_split>(block, film, stats, film_x0, film_y0);
    if (!m_first_hit.empty())
        for (int y = block.y0; y < block.y1; ++y)
            for (int x = block.x0; x < block.x1; ++x)
                first_hit(x, y, film, x - film_x0, y - film_y0, stats);
    if (!m_crypto.empty())
        for (int y = block.y0; y < block.y1; ++y)
            for (int x = block.x0; x < block.x1; ++x)
                cryptomatte(x, y, film, x - film_x0, y - film_y0, stats);
    // The flag is never reset: unset now means no sample was skipped.
    return !stopped();
}

Color PixelEstimator::pixel(int x, int y, RenderStats& stats) const {
    Film one = make_film(m_scene, 1, 1);
    render_block(Region{x, y, x + 1, y + 1}, one, stats, x, y);
    return one.pixel(0, 0);
}

} // namespace glint
