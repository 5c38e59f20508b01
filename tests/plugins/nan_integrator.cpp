// Integrator `nan_integrator`, for tests only: returns a non-finite sample (NaN or +Inf, per
// `value`) for every camera ray whose render-space origin has x >= `threshold`, and 0.5 grey
// otherwise. With an orthographic camera this marks a known block of pixel columns, so the
// renderer's non-finite accounting (count, first pixel) and the CLI's --fail-on-nan can be
// checked exactly. Built into build/test-plugins, loaded through GLINT_PLUGIN_PATH.
#include "glint/plugin/plugin_abi.h"

#include <limits>

namespace {

using namespace glint;

class NanIntegrator final : public Integrator {
  public:
    NanIntegrator(double threshold, float bad) : m_threshold(threshold), m_bad(bad) {}

    Color radiance(const Ray& ray, const ShadingScene&, RayCounters&) const override {
        const double x = ray.has_precise ? ray.precise_origin.x : double(ray.origin.x);
        return x >= m_threshold ? Color(m_bad) : Color(0.5f);
    }

  private:
    double m_threshold;
    float m_bad;
};

const std::vector<ParamSpec> k_params = {
    {"threshold",
     ParamType::number,
     0.0,
     -1e15,
     1e15,
     "camera rays starting at x >= threshold return `value`",
     {},
     false},
    {"value",
     ParamType::string,
     std::string("nan"),
     0,
     0,
     "the non-finite value returned: nan or inf",
     {"nan", "inf"},
     false},
};

std::unique_ptr<Integrator> make(const ParamValues& p, const CreateContext&) {
    const float bad = p.string("value") == "inf" ? std::numeric_limits<float>::infinity()
                                                 : std::numeric_limits<float>::quiet_NaN();
    return std::make_unique<NanIntegrator>(p.number("threshold"), bad);
}

PluginDescriptor descriptor() {
    return integrator_plugin(
        "nan_integrator", "Test only: NaN or Inf samples right of x = threshold.", k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
