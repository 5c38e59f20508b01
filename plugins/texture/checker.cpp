// Texture `checker`: alternating colours on unit cells of `size`. `solid` (default) uses the
// world position, (⌊x⌋ + ⌊y⌋ + ⌊z⌋) mod 2, as POV-Ray 3.7's checker pattern does (measured:
// POV-Ray adds no tolerance; points 1e-6 past a cell edge already take the next cell);
// `uv` uses the surface parameterisation, (⌊u⌋ + ⌊v⌋) mod 2. Hit points on planes are
// projected exactly onto the plane, so a plane at an integer coordinate does not flicker.
// `transform` places the solid pattern: it is evaluated at inverse(transform)·p.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class CheckerTexture final : public Texture {
  public:
    CheckerTexture(TexturePtr even, TexturePtr odd, double size, bool uv, const Mat4d& transform)
        : m_even(std::move(even)), m_odd(std::move(odd)), m_inv_size(1.0 / size), m_uv(uv),
          m_space(transform) {}

    Color eval(const TextureContext& c) const override {
        long long cell = 0;
        if (m_uv) {
            cell =
                static_cast<long long>(std::floor(c.u * m_inv_size) + std::floor(c.v * m_inv_size));
        } else {
            const Vec3d p = m_space(c.position) * m_inv_size;
            cell = static_cast<long long>(std::floor(p.x) + std::floor(p.y) + std::floor(p.z));
        }
        return (cell & 1) ? m_odd->eval(c) : m_even->eval(c);
    }
    bool uses_uv() const override { return m_uv || m_even->uses_uv() || m_odd->uses_uv(); }

  private:
    TexturePtr m_even, m_odd;
    double m_inv_size;
    bool m_uv;
    PatternSpace m_space;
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
    texture_transform_param(),
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<CheckerTexture>(p.texture("color1"), p.texture("color2"),
                                            p.number("size"), p.string("mapping") == "uv",
                                            p.transform("transform"));
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "checker", "Checker: two colours (or textures) alternating on cubes (solid) or uv squares.",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
