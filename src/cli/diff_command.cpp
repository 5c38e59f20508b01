#include "diff_command.h"

#include "glint/image/compare.h"
#include "glint/image/output.h"
#include "glint/scene/loader.h"
#include "scene/object_reader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace glint::cli {

namespace {

constexpr int k_diff_over = 1;
constexpr int k_diff_cannot_compare = 2;

DiffTolerance read_tolerances(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw Error(ErrorKind::missing_file, "tolerance file \"" + path + "\": does not exist");
    std::stringstream text;
    text << in.rdbuf();
    Diagnostics diagnostics;
    const ir::NodePtr doc = parse_yaml_text(text.str(), path);
    ObjectReader r(*doc, "tolerances", diagnostics);
    DiffTolerance t;
    if (r.is_map()) {
        t.threshold = r.number("threshold", t.threshold, 0.0, 1e30);
        t.max_fraction = r.number("max_fraction", t.max_fraction, 0.0, 1.0);
        t.max_rmse = r.number("max_rmse", t.max_rmse, 0.0, 1e30);
        r.finish();
    }
    diagnostics.throw_if_any();
    return t;
}

// JSON has no infinity or NaN (RFC 8259 §6): a value that is not finite is null. That is the
// PSNR of identical images (infinite: no error at all), as README "glint diff" documents.
std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

} // namespace

int run_diff(const Options& o, const std::string& ocio_config, StderrLogger& log) {
    try {
        DiffTolerance t;
        if (!o.tolerances.empty()) t = read_tolerances(o.tolerances);
        if (o.threshold) t.threshold = *o.threshold;
        if (o.max_fraction) t.max_fraction = *o.max_fraction;
        if (o.max_rmse) t.max_rmse = *o.max_rmse;

        const auto [a, b] = read_images_to_compare(o.scene, o.second, ocio_config);
        const DiffMetrics m = compare_images(a, b, t);
        if (!o.heatmap.empty()) {
            OutputSettings settings;
            settings.data = true;
            settings.color.ocio_config = ocio_config;
            write_image(difference_heatmap(a, b, t.threshold), o.heatmap, settings);
        }
        if (o.json) {
            std::printf(
                "{\"width\": %d, \"height\": %d, \"max_abs\": [%s, %s, %s], "
                "\"mean_abs\": [%s, %s, %s], \"rmse\": %s, \"psnr\": %s, "
                "\"fraction_over\": %s, \"threshold\": %s, \"max_fraction\": %s, "
                "\"max_rmse\": %s, \"worst\": [%d, %d], \"peak\": [%s, %s], \"pass\": %s}\n",
                m.width, m.height, json_number(m.max_abs[0]).c_str(),
                json_number(m.max_abs[1]).c_str(), json_number(m.max_abs[2]).c_str(),
                json_number(m.mean_abs[0]).c_str(), json_number(m.mean_abs[1]).c_str(),
                json_number(m.mean_abs[2]).c_str(), json_number(m.rmse).c_str(),
                json_number(m.psnr).c_str(), json_number(m.fraction_over).c_str(),
                json_number(t.threshold).c_str(), json_number(t.max_fraction).c_str(),
                json_number(t.max_rmse).c_str(), m.worst_x, m.worst_y,
                json_number(m.peak_a).c_str(), json_number(m.peak_b).c_str(),
                m.pass ? "true" : "false");
        } else {
            std::printf("%dx%d\n", m.width, m.height);
            std::printf("max abs   %.6g %.6g %.6g\n", m.max_abs[0], m.max_abs[1], m.max_abs[2]);
            std::printf("mean abs  %.6g %.6g %.6g\n", m.mean_abs[0], m.mean_abs[1], m.mean_abs[2]);
            std::printf("rmse      %.6g (max %.6g)\n", m.rmse, t.max_rmse);
            std::printf("psnr      %.2f dB\n", m.psnr);
            std::printf("over %.3g %.4f %% of pixels (max %.4f %%)\n", t.threshold,
                        100.0 * m.fraction_over, 100.0 * t.max_fraction);
            std::printf("worst     pixel %d,%d\n", m.worst_x, m.worst_y);
            std::printf("%s\n", m.pass ? "pass" : "FAIL");
        }
        return m.pass ? 0 : k_diff_over;
    } catch (const Error& e) {
        for (const Diagnostic& d : e.diagnostics()) log.error(d.format());
        return k_diff_cannot_compare;
    }
}

} // namespace glint::cli
