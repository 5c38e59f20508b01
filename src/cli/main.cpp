// glint's command line: the only place that prints to the terminal and chooses exit codes.
#include "diff_command.h"
#include "exit_codes.h"
#include "options.h"
#include "plugin_docs.h"
#include "stderr_logger.h"

#include "glint/image/compare.h"
#include "glint/image/output.h"
#include "glint/io/pov_export.h"
#include "glint/plugin/registry.h"
#include "glint/render/renderer.h"
#include "glint/scene/scene_desc.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace glint::cli {

namespace {

std::string executable_path() {
    std::error_code ec;
    return std::filesystem::read_symlink("/proc/self/exe", ec).string();
}

// The OCIO config: --ocio, else $OCIO, else the one shipped next to the binary.
std::string find_ocio_config(const Options& o) {
    if (!o.ocio.empty()) return o.ocio;
    if (const char* env = std::getenv("OCIO"); env && *env) return env;
    const std::filesystem::path exe = executable_path();
    return (exe.parent_path().parent_path() / "share/glint/ocio/config.ocio").string();
}

std::string default_output(const std::string& scene) {
    return std::filesystem::path(scene).stem().string() + ".exr";
}

std::string format_count(std::uint64_t n) {
    std::ostringstream s;
    s << n;
    return s.str();
}

int run_plugins(const Options& o) {
    PluginRegistry registry(default_plugin_dirs(executable_path()));
    register_builtins(registry);
    const std::string text = o.markdown ? plugin_markdown(registry)
                             : o.schema ? plugin_json_schema(registry, k_default_integrator)
                                        : plugin_listing(registry, o.scene);
    std::fputs(text.c_str(), stdout);
    return k_exit_ok;
}

int run_convert(const Options& o, StderrLogger& log) {
    OutputSettings settings;
    settings.half_float = o.half;
    settings.color = ColorSettings{find_ocio_config(o), o.display, o.view};
    const Film film = read_linear_image(o.scene, settings.color.ocio_config);
    for (const std::string& out : o.outputs) {
        write_image(film, out, settings);
        log.info("wrote " + out);
    }
    return k_exit_ok;
}

int run_export_pov(const Options& o, StderrLogger& log) {
    PluginRegistry registry(default_plugin_dirs(executable_path()));
    register_builtins(registry);
    const SceneDesc scene = load_scene(o.scene, o.overrides, registry);
    const PovExport pov = export_pov(scene);
    for (const std::string& w : pov.warnings) log.warn(w);
    if (o.strict && !pov.warnings.empty())
        throw Error(ErrorKind::scene,
                    "export-pov --strict: " + std::to_string(pov.warnings.size()) +
                        " terms cannot be expressed in POV-Ray (see the warnings)");
    write_text_atomically(o.outputs[0], pov.sdl);
    log.info("wrote " + o.outputs[0]);
    return k_exit_ok;
}

int run_render(const Options& o, StderrLogger& log) {
    PluginRegistry registry(default_plugin_dirs(executable_path()));
    register_builtins(registry);
    SceneDesc scene = load_scene(o.scene, o.overrides, registry);
    const std::vector<std::string> loaded = registry.loaded_files();
    std::string plugins;
    for (const std::string& file : loaded)
        plugins += (plugins.empty() ? "" : ", ") + std::filesystem::path(file).stem().string();
    log.info("plugins loaded: " + (plugins.empty() ? std::string("none") : plugins));
    if (o.command == Command::check) {
        log.info(o.scene + ": ok (" + std::to_string(scene.shapes.size()) + " shapes, " +
                 std::to_string(scene.lights.size()) + " lights)");
        return k_exit_ok;
    }
    if (o.width) scene.image.width = *o.width;
    if (o.height) scene.image.height = *o.height;
    if (o.spp) scene.image.samples_per_pixel = *o.spp;
    constexpr long long k_max_pixels = 1LL << 28; // the scene format's limit (validate.cpp)
    if (static_cast<long long>(scene.image.width) * scene.image.height > k_max_pixels)
        throw Error(ErrorKind::scene,
                    "options --width/--height: " + std::to_string(scene.image.width) + "x" +
                        std::to_string(scene.image.height) +
                        " is too large (expected at most 2^28 pixels)");

    if (o.pixel) {
        const auto [px, py] = *o.pixel;
        if (px >= scene.image.width || py >= scene.image.height)
            throw Error(ErrorKind::scene, "option --pixel: " + std::to_string(px) + "," +
                                              std::to_string(py) + " is outside the " +
                                              std::to_string(scene.image.width) + "x" +
                                              std::to_string(scene.image.height) + " image");
        auto render_scene =
            build_render_scene(scene, registry, AccelOptions{}, find_ocio_config(o));
        RenderStats stats;
        const Color c = render_pixel(*render_scene, px, py, o.seed.value_or(0), stats);
        std::printf("pixel %d,%d: %.9g %.9g %.9g (%llu camera, %llu shadow, %llu secondary rays)\n",
                    px, py, static_cast<double>(c[0]), static_cast<double>(c[1]),
                    static_cast<double>(c[2]), static_cast<unsigned long long>(stats.rays.camera),
                    static_cast<unsigned long long>(stats.rays.shadow),
                    static_cast<unsigned long long>(stats.rays.secondary));
        return k_exit_ok;
    }

    std::vector<std::string> outputs = o.outputs;
    if (outputs.empty()) outputs.push_back(default_output(o.scene));
    OutputSettings settings;
    settings.half_float = o.half;
    settings.color = ColorSettings{find_ocio_config(o), o.display, o.view};
    bool needs_ocio = false;
    for (const std::string& out : outputs) needs_ocio |= output_kind(out) == OutputKind::display;
    if (needs_ocio && !std::filesystem::exists(settings.color.ocio_config))
        throw Error(ErrorKind::missing_file,
                    "OCIO config \"" + settings.color.ocio_config + "\": does not exist");

    auto render_scene =
        build_render_scene(scene, registry, AccelOptions{}, settings.color.ocio_config);
    for (const std::string& warning : render_scene->warnings) log.warn(warning);
    RenderOptions ro;
    ro.threads = o.threads.value_or(0);
    ro.seed = o.seed.value_or(0);
    log.info("rendering " + o.scene + " at " + std::to_string(scene.image.width) + "x" +
             std::to_string(scene.image.height) + ", " +
             std::to_string(scene.image.samples_per_pixel) + " spp");
    RenderResult result = render(*render_scene, ro);
    const RenderStats& st = result.stats;
    const std::uint64_t rays = st.rays.camera + st.rays.shadow + st.rays.secondary;
    std::ostringstream summary;
    summary.precision(3);
    summary << "rendered in " << st.seconds << " s: " << format_count(st.rays.camera) << " camera, "
            << format_count(st.rays.shadow) << " shadow, " << format_count(st.rays.secondary)
            << " secondary rays ("
            << (st.seconds > 0 ? static_cast<double>(rays) / st.seconds / 1e6 : 0.0) << " Mrays/s)";
    log.info(summary.str());
    if (st.rays.invalid > 0)
        log.warn(format_count(st.rays.invalid) + " rays with non-finite or degenerate values were "
                                                 "rejected before Embree");
    if (st.nonfinite_samples > 0)
        log.warn(format_count(st.nonfinite_samples) +
                 " non-finite samples were left out, first at "
                 "pixel " +
                 std::to_string(st.first_nonfinite_x) + "," + std::to_string(st.first_nonfinite_y));

    settings.metadata = {{"scene", o.scene},
                         {"plugins", plugins},
                         {"spp", std::to_string(scene.image.samples_per_pixel)},
                         {"seed", std::to_string(ro.seed)},
                         {"integrator", scene.integrator.type}};
    for (const std::string& out : outputs) {
        write_image(result.film, out, settings);
        log.info("wrote " + out);
    }
    return k_exit_ok;
}

} // namespace

int main(int argc, char** argv) {
    bool quiet = false;
    for (int i = 1; i < argc; ++i)
        quiet = quiet || std::string(argv[i]) == "-q" || std::string(argv[i]) == "--quiet";
    StderrLogger log(quiet);
    try {
        const Options o = parse_options(argc, argv);
        switch (o.command) {
        case Command::help:
            std::fputs(help_text(), stdout);
            return k_exit_ok;
        case Command::version:
            std::printf("glint %s\n", GLINT_VERSION_STRING);
            return k_exit_ok;
        case Command::plugins:
            return run_plugins(o);
        case Command::diff:
            return run_diff(o, find_ocio_config(o), log);
        case Command::export_pov:
            return run_export_pov(o, log);
        case Command::convert:
            return run_convert(o, log);
        case Command::render:
        case Command::check:
            return run_render(o, log);
        }
    } catch (const Error& e) {
        for (const Diagnostic& d : e.diagnostics()) log.error(d.format());
        const std::size_t n = e.diagnostics().size();
        if (n > 1) log.error(std::to_string(n) + " errors");
        return exit_code_for(e.kind());
    } catch (const std::exception& e) {
        log.error(std::string("error: internal: ") + e.what());
        return k_exit_render_failure;
    }
    return k_exit_ok;
}

} // namespace glint::cli

int main(int argc, char** argv) {
    return glint::cli::main(argc, argv);
}
