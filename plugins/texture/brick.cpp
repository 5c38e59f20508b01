// Texture `brick`: POV-Ray's brick pattern (reference manual §3.4.7.1.4): bricks of
// `brick_size` (mortar included) in courses along y, `mortar` thick, `color1` the mortar and
// `color2` the brick. Measured on POV-Ray 3.7 with the default <8, 3, 4.5> and 0.5 (planes
// z = 0.01 and z = 2 seen head on): within each cell the mortar is the top `mortar` of every
// axis, [size - mortar, size); courses with an odd ⌊y / size.y⌋ are shifted by half a brick
// along x, the even ones by half a brick along z.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

// Whether t (in units of cells of `size`, shifted by `shift` cells) falls in the mortar.
bool in_mortar(double t, double size, double shift, double mortar) {
    const double u = t / size + shift;
    return (u - std::floor(u)) * size >= size - mortar;
}

class BrickTexture final : public Texture {
  public:
    explicit BrickTexture(const ParamValues& p)
        : m_mortar_color(p.texture("color1")), m_brick_color(p.texture("color2")),
          m_size(p.vec3("brick_size")), m_mortar(p.number("mortar")),
          m_space(p.transform("transform"), p.warps("warps")) {}

    Color eval(const TextureContext& c) const override {
        return (in_mortar_at(m_space(c.position)) ? m_mortar_color : m_brick_color)->eval(c);
    }
    // As a texture_map's pattern (a POV-Ray brick of textures): 0 in the mortar (color1), 1 in
    // the bricks (color2).
    bool selects() const override { return true; }
    double select_value(const TextureContext& c) const override {
        return in_mortar_at(m_space(c.position)) ? 0.0 : 1.0;
    }
    bool uses_uv() const override { return m_mortar_color->uses_uv() || m_brick_color->uses_uv(); }
    bool uses_differentials() const override {
        return m_mortar_color->uses_differentials() || m_brick_color->uses_differentials();
    }

  private:
    // Whether pattern-space point q lies in the mortar: at the top of every course, and at the
    // ends of the bricks, shifted by half a brick along x and z on alternate courses.
    bool in_mortar_at(const Vec3d& q) const {
        const bool odd = static_cast<long long>(std::floor(q.y / m_size.y)) & 1;
        return in_mortar(q.y, m_size.y, 0.0, m_mortar) ||
               in_mortar(q.x, m_size.x, odd ? 0.5 : 0.0, m_mortar) ||
               in_mortar(q.z, m_size.z, odd ? 0.0 : 0.5, m_mortar);
    }

    TexturePtr m_mortar_color, m_brick_color;
    Vec3d m_size;
    double m_mortar;
    PatternSpace m_space;
};

const std::vector<ParamSpec> k_params = {
    {"color1", ParamType::color, Color(0.5f), 0.0, 1e6, "colour of the mortar", {}, false, true},
    {"color2",
     ParamType::color,
     Color(0.6f, 0.15f, 0.15f),
     0.0,
     1e6,
     "colour of the bricks",
     {},
     false,
     true},
    {"brick_size",
     ParamType::vec3,
     Vec3d(8, 3, 4.5),
     0,
     1e15,
     "brick plus mortar along x, y, z (each > 0)",
     {},
     true,
     false},
    {"mortar", ParamType::number, 0.5, 0.0, 1e15, "thickness of the mortar", {}, false, false},
    texture_transform_param(),
    texture_warps_param(),
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<BrickTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("brick", "Brick: bricks and mortar in courses along y (POV-Ray's brick).",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
