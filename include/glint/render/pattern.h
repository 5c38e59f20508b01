#pragma once
// What POV-Ray's pattern pigments share (reference manual §3.4.6.1.2 "Color Map", §3.4.7.5
// "Pattern Modifiers"): the pattern space (the texture's own transform), classic turbulence, the
// wave form with frequency and phase, and the colour map. A pattern texture plugin derives from
// PatternTexture, implements value(p) in pattern space, and declares pattern_params() next to its
// own parameters; everything else is done here, the same way for every pattern.
//
// Evaluation at a world point P (POV-Ray's order, §3.4.7.5.5.8 "Turbulence versus Turbulence
// Warp": turbulence first, then the warps and transforms in the order written):
//   q = inverse(transform)·P              the pattern space
//   q = warp_point(warps, q)              the warps, last first (glint/render/warp.h)
//   q = q + turbulence(q)                 when turbulence is non-zero (Perlin 1985, §"Turbulence")
//   v = value(q)                          the pattern, in [0, 1]
//   v = fmod(v·frequency + phase, 1)      when frequency ≠ 1 or phase ≠ 0 (§3.4.7.5.2), in [0, 1)
//   v = wave(v)                           ramp, triangle, sine, scallop, cubic, poly (§3.4.7.5.3)
//   colour = color_map(v)                 linear between the entries around v (§3.4.6.1.2)
#include "glint/plugin/params.h"
#include "glint/render/texture.h"
#include "glint/render/warp.h"

#include <memory>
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

// The centres of the ripples and waves patterns, i in [0, k_wave_centres), in pattern space:
// POV-Ray's, measured by fitting renders of `ripples` on a lit plane with number_of_waves 1 to
// 10 (each count adds one centre to the ones before; docs/povray-compat.md "Normals"). The
// manual says "10 random locations inside the unit cube" (§3.4.7.1.23); they are not inside it.
constexpr int k_wave_centres = 10;
Vec3d wave_centre(int i);
// The frequency factor of each waves centre (measured the same way from `waves`).
double wave_frequency(int i);

// --- wave form ---

enum class Wave { ramp, triangle, sine, scallop, cubic, poly };

struct WaveForm {
    Wave type = Wave::ramp;
    double exponent = 1.0; // poly_wave
    double frequency = 1.0, phase = 0.0;
    // v is the pattern's raw value (PatternTexture::value): frequency and phase act on it as it
    // is, then it wraps into [0, 1) (a value already in [0, 1] is kept when both are neutral).
    double apply(double v) const;
};

// --- colour map ---

// Evaluates POV-Ray's color_map rule: below the first entry its colour, at or above the last the
// last colour, between two entries the linear blend; where two entries share a value the later
// one holds from that value on. Entries may be textures (pigment_map).
Color eval_color_map(const ColorMap& map, double v, const TextureContext& context);
// The same rule as which entries v blends and how: entry `first` with weight 1 − t and `second`
// with weight t (first == second and t = 0 where one entry holds). The map is not empty.
struct MapBlend {
    std::size_t first = 0, second = 0;
    double t = 0.0;
};
MapBlend color_map_blend(const ColorMap& map, double v);
bool color_map_uses_uv(const ColorMap& map);

// The parameters every pattern texture declares after its own: transform, warps, color_map (with
// the given default), wave (with the given default), exponent, frequency, phase, turbulence,
// octaves, omega, lambda, and for its use as a normal amount and accuracy.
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

// What a pattern does as a material's `normal` (POV-Ray's normal { }, reference manual
// §3.4.6.2), read from the parameters of pattern_params(): `amount` (POV-Ray's Amount after the
// pattern name, or bump_size) and `accuracy` (§3.4.6.2.2.1).
struct NormalParams {
    double amount = 0.5;
    double accuracy = 0.02;
};

// The slope scale of a pattern used as a normal: with POV-Ray 3.7.0.10, `normal { gradient x A }`
// on the plane y = 0 tilts the normal to (−k, 1, 0)/|·| with k = A·2/15 (measured: A = 10 lights
// a plane from straight above at exactly 0.6000 = 1/√(1 + (4/3)²); A = 1, 2 at 0.9912, 0.9662;
// docs/povray-compat.md "Normals"). The manual gives no constant.
constexpr double k_normal_slope = 2.0 / 15.0;

// A pattern texture: the shared modifiers, read from the parameters of pattern_params().
class PatternTexture : public Texture {
  public:
    explicit PatternTexture(const ParamValues& p);
    Color eval(const TextureContext& context) const override;
    bool uses_uv() const override { return m_uses_uv; }
    // As a normal: the world normal taken into pattern space (normals transform by the inverse
    // transpose, pbrt-v4 §3.10.3), perturbed there by perturb_pattern(), taken back and
    // normalised. Measured: a uniform scale or a rotation of the pattern leaves the tilt as it
    // is, scale <2, 1, 1> on gradient x halves it, as this order gives.
    Vec3d perturb(const TextureContext& context, const Vec3d& n) const override;
    bool perturbs() const override { return true; }
    // The value its colour map is looked up with, which a texture_map looks its entries up
    // with (POV-Ray: a texture_map takes a pattern's modifiers as a colour map does).
    bool selects() const override { return true; }
    double select_value(const TextureContext& context) const override {
        return m_wave.apply(raw_value(context.position));
    }
    // The pattern's raw value at a point of pattern space, the value POV-Ray's frequency and
    // phase multiply and shift. Most patterns lie in [0, 1]; gradient, marble, wood, radial,
    // spiral1 and spiral2 do not wrap theirs first (measured: frequency 1.5 and −0.7 act on the
    // unwrapped value, docs/povray-compat.md "Frequency"), and the wave form wraps it.
    virtual double value(const Vec3d& p) const = 0;
    // The pattern value after transform, warps and turbulence, before the wave form (tests use
    // it).
    double raw_value(const Vec3d& world) const;
    // The perturbed normal in pattern space at pattern point q (before turbulence), from the
    // unit pattern-space normal n. Default, POV-Ray's rule for patterns not made for normals
    // (§3.4.6.2.2.1): n − k_normal_slope·amount·∇v, where v is the value after the wave form
    // and ∇v its gradient from four samples at distance `accuracy` around q (a regular
    // tetrahedron, exact for a linear v). Not normalised. The five specialised normal patterns
    // (bumps, dents, wrinkles, ripples, waves) override it.
    virtual Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const;

  protected:
    // q after classic turbulence (the point the pattern is evaluated at).
    Vec3d turbulent(const Vec3d& q) const {
        return m_turbulence.active() ? q + turbulence_offset(q, m_turbulence) : q;
    }
    const NormalParams& normal_params() const { return m_normal; }
    const WaveForm& wave_form() const { return m_wave; }

  private:
    Mat4d m_transform;
    Mat4d m_inverse;
    bool m_identity = true;
    WarpList m_warps; // empty for a normal (validation refuses warps there)
    Turbulence m_turbulence;
    WaveForm m_wave;
    ColorMap m_map;
    NormalParams m_normal;
    bool m_uses_uv = false;
};

// The pattern space point of a world point under a texture's `transform` parameter (its
// inverse, precomputed) and its `warps`, for textures that are not colour-mapped patterns
// (checker, hexagon, brick, image).
class PatternSpace {
  public:
    explicit PatternSpace(const Mat4d& transform, WarpList warps = {})
        : m_inverse(transform.inverse()), m_identity(transform == Mat4d()),
          m_warps(warps.empty() ? nullptr : std::make_shared<const WarpList>(std::move(warps))) {}
    Vec3d operator()(const Vec3d& world) const {
        if (m_warps) [[unlikely]]
            return warped(world);
        return plain(world);
    }
    // For hot paths that test once and then call the plain transform (the checker).
    bool has_warps() const { return m_warps != nullptr; }
    Vec3d plain(const Vec3d& world) const {
        return m_identity ? world : transform_point(m_inverse, world);
    }

  private:
    // Out of line, and the list behind one pointer, so that the plain path stays what it was
    // before warps (measured with callgrind on scenes/qa/checker.yaml).
    Vec3d warped(const Vec3d& world) const;
    Mat4d m_inverse;
    bool m_identity;
    std::shared_ptr<const WarpList> m_warps; // null: none
};

// The `transform` parameter spec shared by every texture.
ParamSpec texture_transform_param();
// The `warps` parameter spec of the textures that take POV-Ray's warps.
ParamSpec texture_warps_param();

} // namespace glint
