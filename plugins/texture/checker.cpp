// Texture `checker`: alternating colours on unit cells of `size`. `solid` (default) uses the
// world position, (⌊x⌋ + ⌊y⌋ + ⌊z⌋) mod 2, as POV-Ray 3.7's checker pattern does (measured:
// POV-Ray adds no tolerance; points 1e-6 past a cell edge already take the next cell);
// `uv` uses the surface parameterisation, (⌊u⌋ + ⌊v⌋) mod 2. Hit points on planes are
// projected exactly onto the plane, so a plane at an integer coordinate does not flicker.
// `transform` places the solid pattern: it is evaluated at inverse(transform)·p.
// `filter: box` (default) averages the checker over the pixel's footprint when the renderer
// gives one (ray differentials), in closed form: see box_mean(). `filter: point` samples it.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <algorithm>
#include <cmath>

namespace {

using namespace glint;

// The integral of the unit square wave w(x) = +1 on cells with ⌊x⌋ even, −1 on odd ones, from
// 0 to x: a triangle wave of period 2 rising 0 → 1 on [0, 1] and falling back on [1, 2]
// (pbrt-v3 §10.5.1, "Closed-form box filtering": the checkerboard's box-filtered integral,
// there written as a bump function).
double square_wave_integral(double x) {
    return 1.0 - std::fabs(x - 2.0 * std::floor(x / 2.0) - 1.0);
}

// The mean of w over [x − r, x + r]: (W(x + r) − W(x − r)) / 2r; w(x) itself for r = 0.
double box_mean(double x, double r) {
    if (!(r > 1e-12)) return std::floor(x) - 2.0 * std::floor(x / 2.0) == 0.0 ? 1.0 : -1.0;
    if (r >= 1e6) return 0.0; // many cells: the mean (and W − W would lose every digit)
    return (square_wave_integral(x + r) - square_wave_integral(x - r)) / (2.0 * r);
}

class CheckerTexture final : public Texture {
  public:
    CheckerTexture(TexturePtr even, TexturePtr odd, double size, bool uv, const Mat4d& transform,
                   WarpList warps, bool filtered)
        : m_even(std::move(even)), m_odd(std::move(odd)), m_inv_size(1.0 / size), m_uv(uv),
          m_space(transform, std::move(warps)), m_filtered(filtered) {}

    Color eval(const TextureContext& c) const override {
        // Twice over, so that a checker without warps pays nothing for them (measured with
        // callgrind: testing for warps at each of its three lookups cost 25 instructions an
        // evaluation).
        if (m_space.has_warps()) [[unlikely]]
            return eval_in(c, [this](const Vec3d& w) { return m_space(w); });
        return eval_in(c, [this](const Vec3d& w) { return m_space.plain(w); });
    }
    bool uses_uv() const override { return m_uv || m_even->uses_uv() || m_odd->uses_uv(); }
    // As a texture_map's pattern (a POV-Ray checker of textures): 0 on the cells of color1, 1
    // on those of color2, point-sampled as POV-Ray samples.
    bool selects() const override { return true; }
    double select_value(const TextureContext& c) const override {
        return static_cast<double>((m_uv ? uv_cell(c) : solid_cell(m_space(c.position))) & 1);
    }
    bool uses_differentials() const override {
        return m_filtered || m_even->uses_differentials() || m_odd->uses_differentials();
    }

  private:
    template <class Space>
    [[gnu::always_inline]] Color eval_in(const TextureContext& c, const Space& space) const {
        if (m_filtered) {
            // The product of square waves along each axis is +1 on even cells and −1 on odd
            // ones ((−1)^(⌊x⌋+⌊y⌋+⌊z⌋)); its mean over an axis-aligned box is the product of
            // the means along each axis. The box is the one bounding the pixel's footprint,
            // the parallelogram p ± ½·dp/dx ± ½·dp/dy: half-width ½(|∂x| + |∂y|) per axis
            // (pbrt-v3 §10.5.1 takes ±max(|∂x|, |∂y|), twice as wide, for its wider pixel
            // filters; glint's default pixel filter is a one-pixel box). m is the mean; the
            // even cells cover (1 + m)/2.
            double m = 1.0;
            bool point = true;
            if (m_uv) {
                const double ru = 0.5 * (std::fabs(c.dudx) + std::fabs(c.dudy)) * m_inv_size;
                const double rv = 0.5 * (std::fabs(c.dvdx) + std::fabs(c.dvdy)) * m_inv_size;
                point = ru == 0.0 && rv == 0.0;
                m = box_mean(c.u * m_inv_size, ru) * box_mean(c.v * m_inv_size, rv);
            } else {
                const Vec3d p = space(c.position);
                // Footprint vectors in pattern space: the transform is affine.
                const Vec3d ex = space(c.position + c.dpdx) - p,
                            ey = space(c.position + c.dpdy) - p;
                const Vec3d q = p * m_inv_size;
                for (int i = 0; i < 3; ++i) {
                    const double r = 0.5 * (std::fabs(ex[i]) + std::fabs(ey[i])) * m_inv_size;
                    point = point && r == 0.0;
                    m *= box_mean(q[i], r);
                }
            }
            if (!point) {
                const float even = static_cast<float>(0.5 * (1.0 + m));
                if (even >= 1.0f) return m_even->eval(c);
                if (even <= 0.0f) return m_odd->eval(c);
                return m_even->eval(c) * even + m_odd->eval(c) * (1.0f - even);
            }
        }
        const long long cell = m_uv ? uv_cell(c) : solid_cell(space(c.position));
        return (cell & 1) ? m_odd->eval(c) : m_even->eval(c);
    }

    // The cell of the context's uv, ⌊u/s⌋ + ⌊v/s⌋, and of pattern-space point p,
    // ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋: even on color1's cells.
    [[gnu::always_inline]] long long uv_cell(const TextureContext& c) const {
        return static_cast<long long>(std::floor(c.u * m_inv_size) + std::floor(c.v * m_inv_size));
    }
    [[gnu::always_inline]] long long solid_cell(const Vec3d& p) const {
        const Vec3d q = p * m_inv_size;
        return static_cast<long long>(std::floor(q.x) + std::floor(q.y) + std::floor(q.z));
    }

    TexturePtr m_even, m_odd;
    double m_inv_size;
    bool m_uv;
    PatternSpace m_space;
    bool m_filtered;
};

const std::vector<ParamSpec> k_params = {
    {"color1",
     ParamType::color,
     Color(1.0f),
     0.0,
     1e6,
     "colour of the cell containing the origin",
     {},
     false,
     true},
    {"color2",
     ParamType::color,
     Color(0.0f),
     0.0,
     1e6,
     "colour of the neighbouring cells",
     {},
     false,
     true},
    {"size",
     ParamType::number,
     1.0,
     1e-9,
     1e15,
     "cell size (world units, or uv units)",
     {},
     false,
     false},
    {"mapping",
     ParamType::string,
     std::string("solid"),
     0,
     0,
     "solid: cubes in world space; uv: squares in the surface parameterisation",
     {"solid", "uv"},
     false,
     false},
    {"filter",
     ParamType::string,
     std::string("box"),
     0,
     0,
     "box: average the cells over the pixel's footprint (ray differentials; removes the "
     "aliasing of distant or grazing checkers); point: the cell at the hit point only, as "
     "POV-Ray",
     {"box", "point"},
     false,
     false},
    texture_transform_param(),
    texture_warps_param(),
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    if (p.string("mapping") == "uv" && !p.warps("warps").empty())
        throw Error(ErrorKind::scene, "checker texture: warps move the point of the solid "
                                      "checker (mapping solid), not uv");
    return std::make_unique<CheckerTexture>(
        p.texture("color1"), p.texture("color2"), p.number("size"), p.string("mapping") == "uv",
        p.transform("transform"), p.warps("warps"), p.string("filter") == "box");
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "checker", "Checker: two colours (or textures) alternating on cubes (solid) or uv squares.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
