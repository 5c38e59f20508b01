// Texture `waves`: POV-Ray's waves pattern (reference manual §3.4.7.1.29), made for normals:
// waves like ripples, "rounder and broader", about the same `number_of_waves` centres
// (wave_centre() in glint/render/pattern.h), each with a spacing of its own.
//
// As a normal, measured against POV-Ray 3.7.0.10 (the manual gives no formula; fitted to renders
// of a lit plane, residual 4e-6; docs/povray-compat.md "Normals"): centre i has a frequency
// factor s_i (wave_frequency(i): 0.919116 for the first), and
//   N' = N + (amount/n) Σ_i (1/s_i)·sin(2π·(frequency·s_i·r_i + phase)) · (q − c_i)/r_i
// in pattern space, then normalised. As a pigment, measured as ripples' (residual 1.5e-5):
//   v = 0.5 + (0.2/10) Σ_{i<10} (1/s_i)·sin(2π·(frequency·s_i·r_i + phase)),
// over all ten centres whatever number_of_waves says, then frequency and phase once more as the
// shared pattern modifiers.
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

constexpr double k_two_pi = 6.283185307179586;

class WavesTexture final : public PatternTexture {
  public:
    explicit WavesTexture(const ParamValues& p)
        : PatternTexture(p), m_count(static_cast<int>(p.integer("number_of_waves"))),
          m_frequency(p.number("frequency")), m_phase(p.number("phase")) {}

    double value(const Vec3d& q) const override {
        double sum = 0.0;
        for (int i = 0; i < k_wave_centres; ++i) {
            const double s = wave_frequency(i);
            sum +=
                std::sin(k_two_pi * (m_frequency * s * (q - wave_centre(i)).length() + m_phase)) /
                s;
        }
        return 0.5 + 0.2 * sum / k_wave_centres;
    }

    Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const override {
        const Vec3d t = turbulent(q);
        Vec3d slope(0, 0, 0);
        for (int i = 0; i < m_count; ++i) {
            const Vec3d d = t - wave_centre(i);
            const double r = d.length();
            if (r == 0.0) continue; // at a centre the wave has no direction
            const double s = wave_frequency(i);
            slope += d * (std::sin(k_two_pi * (m_frequency * s * r + m_phase)) / (s * r));
        }
        return n + slope * (normal_params().amount / m_count);
    }

  private:
    int m_count;
    double m_frequency, m_phase;
};

const std::vector<ParamSpec> k_params = with_pattern_params(
    {{"number_of_waves",
      ParamType::integer,
      10LL,
      1,
      k_wave_centres,
      "how many centres the waves radiate from (POV-Ray's global_settings number_of_waves; "
      "the first 10 of POV-Ray's are known)",
      {},
      false,
      false}},
    "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<WavesTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin("waves",
                          "Waves: broad circular waves about POV-Ray's wave centres; mainly a "
                          "normal (its own perturbation, not the gradient).",
                          k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
