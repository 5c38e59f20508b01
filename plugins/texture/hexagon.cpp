// Texture `hexagon`: POV-Ray's hexagon pattern (reference manual §3.4.7.2.4): hexagonal rods
// parallel to the y axis, sides one unit long, `color1` on the one centred at the origin,
// `color2` on the one in +z and `color3` on those to either side. Measured on POV-Ray 3.7
// (a top view of the x-z plane): the hexagons have vertices on ±x, so their centres are
// (1.5·i, √3·(j + i/2)), and the colour of centre (i, j) is (j - i) mod 3.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

class HexagonTexture final : public Texture {
  public:
    explicit HexagonTexture(const ParamValues& p)
        : m_colors{p.texture("color1"), p.texture("color2"), p.texture("color3")},
          m_space(p.transform("transform"), p.warps("warps")) {}

    Color eval(const TextureContext& c) const override {
        return m_colors[index(m_space(c.position))]->eval(c);
    }
    bool uses_uv() const override {
        return m_colors[0]->uses_uv() || m_colors[1]->uses_uv() || m_colors[2]->uses_uv();
    }
    // As a texture_map's pattern (a POV-Ray hexagon of textures): 0, ½ or 1 on the cells of
    // color1, color2 and color3 (a map's values lie in [0, 1]).
    bool selects() const override { return true; }
    double select_value(const TextureContext& c) const override {
        return 0.5 * index(m_space(c.position));
    }
    bool uses_differentials() const override {
        return m_colors[0]->uses_differentials() || m_colors[1]->uses_differentials() ||
               m_colors[2]->uses_differentials();
    }

    // The cell of the nearest lattice centre (the hexagons are the Voronoi cells of the
    // lattice); a point lies within 1 of its centre's x, so columns ⌊x/1.5⌋ and ⌊x/1.5⌋ + 1
    // hold it, and in each column the nearest centre is the rounded j.
    static int index(const Vec3d& p) {
        const double sqrt3 = std::sqrt(3.0);
        const double i0 = std::floor(p.x / 1.5);
        double best = INFINITY, bi = 0.0, bj = 0.0;
        for (double i = i0; i <= i0 + 1.0; i += 1.0) {
            const double j = std::round(p.z / sqrt3 - i / 2.0);
            const double dx = p.x - 1.5 * i, dz = p.z - sqrt3 * (j + i / 2.0);
            const double d = dx * dx + dz * dz;
            if (d < best) {
                best = d;
                bi = i;
                bj = j;
            }
        }
        const double k = std::fmod(bj - bi, 3.0);
        return static_cast<int>(k < 0.0 ? k + 3.0 : k);
    }

  private:
    TexturePtr m_colors[3];
    PatternSpace m_space;
};

const std::vector<ParamSpec> k_params = {
    {"color1",
     ParamType::color,
     Color(0.0f, 0.0f, 1.0f),
     0.0,
     1e6,
     "colour of the hexagon centred at the origin",
     {},
     false,
     true},
    {"color2",
     ParamType::color,
     Color(0.0f, 1.0f, 0.0f),
     0.0,
     1e6,
     "colour of the hexagon in +z",
     {},
     false,
     true},
    {"color3",
     ParamType::color,
     Color(1.0f, 0.0f, 0.0f),
     0.0,
     1e6,
     "colour of the hexagons to either side",
     {},
     false,
     true},
    texture_transform_param(),
    texture_warps_param(),
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<HexagonTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("hexagon",
                          "Hexagon: three colours on hexagonal rods along y (POV-Ray's hexagon).",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
