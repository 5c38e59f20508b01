// Texture `ripples`: POV-Ray's ripples pattern (reference manual §3.4.7.1.23), made for normals:
// circular ripples about `number_of_waves` centres (POV-Ray's, measured: wave_centre() in
// glint/render/pattern.h), 1 unit apart, `frequency` changing the spacing and `phase` moving
// them outwards.
//
// As a normal, measured against POV-Ray 3.7.0.10 (the manual gives no formula; fitted to renders
// of a lit plane, residual 4e-6, i.e. the 16-bit quantisation; docs/povray-compat.md "Normals"):
//   N' = N + (amount/n) Σ_i sin(2π·(frequency·r_i + phase)) · (q − c_i)/r_i,  r_i = |q − c_i|
// in pattern space, then normalised. As a pigment, measured the same way (#debug of a pigment
// function at 40 points under three settings; residual 1.5e-5 at frequency 2, phase 0.3, from
// the centres' six digits; docs/povray-compat.md "Ripples and waves as pigments"):
//   v = 0.5 + (0.5/10) Σ_{i<10} sin(2π·(frequency·r_i + phase)),
// over all ten centres whatever number_of_waves says (5 gives the same values), and then
// frequency and phase once more as the shared pattern modifiers (one keyword, both uses). The
// five specialised normals take no wave form (§3.4.6.2).
#include "glint/plugin/plugin_abi.h"
#include "glint/render/pattern.h"

#include <cmath>

namespace {

using namespace glint;

constexpr double k_two_pi = 6.283185307179586;

class RipplesTexture final : public PatternTexture {
  public:
    explicit RipplesTexture(const ParamValues& p)
        : PatternTexture(p), m_count(static_cast<int>(p.integer("number_of_waves"))),
          m_frequency(p.number("frequency")), m_phase(p.number("phase")) {}

    double value(const Vec3d& q) const override {
        double sum = 0.0;
        for (int i = 0; i < k_wave_centres; ++i)
            sum += std::sin(k_two_pi * (m_frequency * (q - wave_centre(i)).length() + m_phase));
        return 0.5 + 0.5 * sum / k_wave_centres;
    }

    Vec3d perturb_pattern(const Vec3d& q, const Vec3d& n) const override {
        const Vec3d t = turbulent(q);
        Vec3d slope(0, 0, 0);
        for (int i = 0; i < m_count; ++i) {
            const Vec3d d = t - wave_centre(i);
            const double r = d.length();
            if (r == 0.0) continue; // at a centre the ripple has no direction
            slope += d * (std::sin(k_two_pi * (m_frequency * r + m_phase)) / r);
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
      "how many centres the ripples radiate from (POV-Ray's global_settings number_of_waves; "
      "the first 10 of POV-Ray's are known)",
      {},
      false,
      false}},
    "ramp");

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<RipplesTexture>(p);
}

PluginDescriptor descriptor() {
    return texture_plugin(
        "ripples",
        "Ripples: circular waves about POV-Ray's wave centres; as a normal its own "
        "perturbation (not the gradient).",
        k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
