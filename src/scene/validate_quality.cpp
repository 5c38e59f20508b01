// The `quality` section (docs/scene-format.md) and what it changes in the rest of the scene.
#include "validate_quality.h"

#include "object_reader.h"

#include <utility>
#include <vector>

namespace glint {

namespace {

// One of `choices`, by name; reports the choices otherwise.
template <typename E>
E read_choice(ObjectReader& r, const std::string& key, E fallback,
              const std::vector<std::pair<const char*, E>>& choices) {
    if (!r.has(key)) return fallback;
    const std::string text = r.string(key, "");
    std::string names;
    for (const auto& [name, value] : choices) {
        if (text == name) return value;
        names += std::string(names.empty() ? "" : ", ") + name;
    }
    r.error(key, "unknown value \"" + text + "\" (expected one of: " + names + ")");
    return fallback;
}

} // namespace

QualityDesc read_quality(const ir::Node& node, Diagnostics& diagnostics) {
    ObjectReader r(node, "quality", diagnostics);
    QualityDesc q;
    if (!r.is_map()) return q;
    q.preset = r.string("preset", ""); // checked when it was applied, before validation
    q.pattern =
        read_choice(r, "pattern", q.pattern,
                    {{"stratified", SamplePattern::stratified}, {"random", SamplePattern::random}});
    q.adaptive_threshold = r.number("adaptive_threshold", 0.0, 0.0, 1e18);
    q.adaptive_depth = r.integer("adaptive_depth", 2, 1, 6);
    q.filter = read_choice(r, "filter", q.filter,
                           {{"box", PixelFilter::box},
                            {"tent", PixelFilter::tent},
                            {"gaussian", PixelFilter::gaussian}});
    const double default_radius = q.filter == PixelFilter::box    ? 0.5
                                  : q.filter == PixelFilter::tent ? 1.0
                                                                  : 1.5;
    q.filter_radius = r.number("filter_radius", default_radius, 0.01, 8.0);
    q.fresnel = read_choice(r, "fresnel", q.fresnel,
                            {{"material", FresnelChoice::material},
                             {"exact", FresnelChoice::exact},
                             {"schlick", FresnelChoice::schlick}});
    q.float_analytic = read_choice(r, "precision", false, {{"double", false}, {"float", true}});
    q.build = read_choice(
        r, "build", q.build,
        {{"low", BvhQuality::low}, {"medium", BvhQuality::medium}, {"high", BvhQuality::high}});
    q.robust = r.boolean("robust", true);
    r.finish();
    return q;
}

// quality.fresnel: exact or schlick replaces the dielectric Fresnel of every hall material
// (conductor and constant Fresnel are not approximations of anything and stay).
void apply_fresnel_choice(SceneDesc& scene) {
    if (scene.quality.fresnel == FresnelChoice::material) return;
    const std::string model =
        scene.quality.fresnel == FresnelChoice::exact ? "dielectric" : "schlick";
    for (PluginDesc& m : scene.materials) {
        if (m.type != "hall") continue;
        const std::string& f = m.params.string("fresnel");
        if (f == "dielectric" || f == "schlick") m.params.set("fresnel", model);
    }
}

} // namespace glint
