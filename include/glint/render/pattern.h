#pragma once
// What POV-Ray's pattern pigments share (reference manual §3.4.6.1.2 "Color Map", §3.4.7.5
// "Pattern Modifiers"): the pattern space (the texture's own transform), classic turbulence, the
// wave form with frequency and phase, and the colour map. A pattern texture plugin derives from
// PatternTexture, implements value(p) in pattern space, and declares pattern_params() next to its
// own parameters; everything else is done here, the same way for every pattern.
//
// Evaluation at a world point P (POV-Ray's order, §3.4.7.5.5.8 "Turbulence versus Turbulence
// Warp": turbulence first, then the transforms):
//   q = inverse(transform)·P              the pattern space
//   q = q + turbulence(q)                 when turbulence is non-zero (Perlin 1985, §"Turbulence")
//   v = value(q)                          the pattern, in [0, 1]
//   v = fmod(v·frequency + phase, 1)      when frequency ≠ 1 or phase ≠ 0 (§3.4.7.5.2), in [0, 1)
//   v = wave(v)                           ramp, triangle, sine, scallop, cubic, poly (§3.4.7.5.3)
//   colour = color_map(v)                 linear between the entries around v (§3.4.6.1.2)
#include "glint/plugin/params.h"
#include "glint/render/texture.h"

#include <string>
#include <vector>

namespace glint {

// --- noise (src/render/pattern.cpp says how close to POV-Ray's it is) ---

// Perlin's improved gradient noise (Perlin, "Improving Noise", SIGGRAPH 2002: the 2002
// permutation, the 12 edge gradients and the quintic fade 6t^5 - 15t^4 + 10t^3), mapped from its
// range [-1, 1] to [0, 1] as 0.5 + 0.5·n and clamped, the range POV-Ray documents for its noise
// ("bozo ... a thermometer that ranges from 0.0 to 1.0", §3.4.7.1.3). Periodic with period 256
// along each axis; 0.5 at every lattice point.
double noise01(const Vec3d& p);
// Three decorrelated noises (the lattice shifted by fixed offsets), each in [-1, 1]: Perlin's
// vector noise DNoise (Perlin 1985, §"Turbulence"), the direction turbulence pushes a point.
Vec3d dnoise(const Vec3d& p);

struct Turbulence {
    Vec3d amount{0, 0, 0};
    int octaves = 6;
    double omega = 0.5, lambda = 2.0;
    bool active() const { return amount != Vec3d(0, 0, 0); }
};
// The turbulence displacement of p (manual §3.4.7.5.5.3–6, Perlin 1985's random walk):
// amount ⊙ Σ_{i<octaves} omega^i · dnoise(lambda^i · p).
Vec3d turbulence_offset(const Vec3d& p, const Turbulence& t);
// Perlin's scalar turbulence Σ_{i<octaves} omega^i · |2·noise01(lambda^i · p) - 1| (1985), the
// 1/f fractal of granite-like patterns.
double turbulence_sum(const Vec3d& p, int octaves, double omega, double lambda);

// --- wave form ---

enum class Wave { ramp, triangle, sine, scallop, cubic, poly };

struct WaveForm {
    Wave type = Wave::ramp;
    double exponent = 1.0; // poly_wave
    double frequency = 1.0, phase = 0.0;
    double apply(double v) const;
};

// --- colour map ---

// Evaluates POV-Ray's color_map rule: below the first entry its colour, at or above the last the
// last colour, between two entries the linear blend; where two entries share a value the later
// one holds from that value on. Entries may be textures (pigment_map).
Color eval_color_map(const ColorMap& map, double v, const TextureContext& context);
bool color_map_uses_uv(const ColorMap& map);

// The parameters every pattern texture declares after its own: transform, color_map (with the
// given default), wave (with the given default), exponent, frequency, phase, turbulence,
// octaves, omega, lambda.
std::vector<ParamSpec> pattern_params(const std::string& default_wave, ColorMap default_map);

// The default colour map of glint's pattern textures: black at 0 to white at 1 (POV-Ray's
// patterns have their own built-in maps, which the SDL reader does not reproduce).
inline ColorMap black_to_white() {
    ColorMap m(2);
    m[0].color = Color(0.0f);
    m[1].value = 1.0;
    m[1].color = Color(1.0f);
    return m;
}

// A pattern plugin's parameter list: its own parameters followed by pattern_params().
inline std::vector<ParamSpec> with_pattern_params(std::vector<ParamSpec> own,
                                                  const std::string& default_wave) {
    std::vector<ParamSpec> all = std::move(own);
    for (ParamSpec& s : pattern_params(default_wave, black_to_white())) all.push_back(std::move(s));
    return all;
}

// A pattern texture: the shared modifiers, read from the parameters of pattern_params().
class PatternTexture : public Texture {
  public:
    explicit PatternTexture(const ParamValues& p);
    Color eval(const TextureContext& context) const override;
    bool uses_uv() const override { return m_uses_uv; }
    // The pattern's value at a point of pattern space, in [0, 1].
    virtual double value(const Vec3d& p) const = 0;
    // The pattern value after transform and turbulence, before the wave form (tests use it).
    double raw_value(const Vec3d& world) const;

  private:
    Mat4d m_inverse;
    bool m_identity = true;
    Turbulence m_turbulence;
    WaveForm m_wave;
    ColorMap m_map;
    bool m_uses_uv = false;
};

// The pattern space point of a world point under a texture's `transform` parameter (its
// inverse, precomputed), for textures that are not colour-mapped patterns (checker, hexagon,
// brick).
class PatternSpace {
  public:
    explicit PatternSpace(const Mat4d& transform)
        : m_inverse(transform.inverse()), m_identity(transform == Mat4d()) {}
    Vec3d operator()(const Vec3d& world) const {
        return m_identity ? world : transform_point(m_inverse, world);
    }

  private:
    Mat4d m_inverse;
    bool m_identity;
};

// The `transform` parameter spec shared by every texture.
ParamSpec texture_transform_param();

} // namespace glint
