// glint's command line: the only place that prints to the terminal and chooses exit codes.
#include "command_support.h"
#include "diff_command.h"
#include "exit_codes.h"
#include "farm.h"
#include "farm_files.h"
#include "leak_check.h"
#include "limit_watchdog.h"
#include "maketx_command.h"
#include "options.h"
#include "plugin_docs.h"
#include "pov_commands.h"
#include "presets_text.h"
#include "render_command.h"
#include "stderr_logger.h"

#include "glint/core/install_paths.h"
#include "glint/core/stop.h"
#include "glint/image/compare.h"
#include "glint/image/output.h"
#include "glint/plugin/registry.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <new>
#include <optional>
#include <string>

namespace glint::cli {
namespace {

int run_plugins(const Options& o) {
    PluginRegistry registry(default_plugin_dirs());
    const std::string text = o.markdown ? plugin_markdown(registry)
                             : o.schema ? plugin_json_schema(registry, k_default_integrator)
                                        : plugin_listing(registry, o.scene);
    std::fputs(text.c_str(), stdout);
    return k_exit_ok;
}

int run_convert(const Options& o, StderrLogger& log) {
    OutputSettings settings;
    settings.half_float = o.half;
    settings.compression = o.compression;
    settings.alpha = o.alpha;
    settings.color = ColorSettings{find_ocio_config(o), o.display, o.view, o.exposure, o.look};
    const Film film = read_linear_image(o.scene, settings.color.ocio_config);
    for (const std::string& out : o.outputs) {
        write_image(film, out, settings);
        log.info("wrote " + out);
    }
    return k_exit_ok;
}

// --progress openjd among the arguments, read before the options are parsed (they may be
// the error being reported).
bool asks_for_openjd(int argc, char** argv) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == "--progress" && std::string(argv[i + 1]) == "openjd")
            return true;
    return false;
}

} // namespace

int main(int argc, char** argv) {
    bool quiet = false;
    for (int i = 1; i < argc; ++i)
        quiet = quiet || std::string(argv[i]) == "-q" || std::string(argv[i]) == "--quiet";
    StderrLogger log(quiet);
    SignalState signals;
    install_signal_handlers(signals);
    std::optional<ProgressReporter> progress; // set by run_render once --progress is known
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
        case Command::presets:
            std::fputs(presets_text().c_str(), stdout);
            return k_exit_ok;
        case Command::diff:
            return run_diff(o, find_ocio_config(o), log);
        case Command::export_pov:
            return run_export_pov(o, log, signals);
        case Command::import_pov:
            return run_import_pov(o, log, signals);
        case Command::convert:
            return run_convert(o, log);
        case Command::merge:
            return run_merge(o.inputs, o.outputs[0], find_ocio_config(o), log);
        case Command::maketx: {
            // A signal or a limit during a conversion gets its own message, as a render's does
            // (the stage only says "stopped"); the texture being converted leaves nothing.
            const LimitWatchdog limits(o, signals, std::chrono::steady_clock::now());
            const StopToken stop(signals.cancel, signals.limit, limits.memory_limit());
            return with_stop_reason(
                signals, limits,
                o.outputs.size() == 1 ? "no output written"
                                      : "the texture being converted is not in the cache",
                [&] {
                    return run_maketx(
                        MaketxRequest{
                            o.inputs, o.colorspace, o.outputs.size() == 1 ? o.outputs[0] : "",
                            find_ocio_config(o),
                            o.texture_cache_size.empty()
                                ? -1
                                : parse_bytes(o.texture_cache_size, "--texture-cache-size", true)},
                        stop, log);
                });
        }
        case Command::render:
        case Command::check:
            return run_render(o, log, signals, progress);
        }
    } catch (const Error& e) {
        for (const Diagnostic& d : e.diagnostics()) log.error(d.format());
        const std::size_t n = e.diagnostics().size();
        if (n > 1) log.error(std::to_string(n) + " errors");
        // OpenJD's failure message: also when the error came before --progress was parsed.
        if (!progress && asks_for_openjd(argc, argv))
            progress.emplace(ProgressFormat::openjd, std::vector<int>{});
        if (progress && n > 0)
            progress->fail(e.diagnostics().front().format() +
                           (n > 1 ? " (and " + std::to_string(n - 1) + " more errors)" : ""));
        // A signal that stopped the render: 128 + n, except SIGUSR1's resumable checkpoint.
        const int sig = signals.signal.load();
        if (e.kind() == ErrorKind::interrupted && sig != 0 && sig != SIGUSR1) return 128 + sig;
        return exit_code_for(e.kind());
    } catch (const std::bad_alloc&) {
        // Memory ran out below any limit glint was given (ulimit -v, a cgroup, the machine): a
        // resource limit like --max-memory's, so a farm can retry the job with more, not a bug.
        const std::string what = "error: out of memory: an allocation failed (peak " +
                                 std::to_string(peak_memory_bytes() >> 20) + " MiB)";
        log.error(what);
        if (progress) progress->fail(what);
        return k_exit_resource;
    } catch (const std::exception& e) {
        log.error(std::string("error: internal: ") + e.what());
        if (progress) progress->fail(std::string("error: internal: ") + e.what());
        return k_exit_render_failure;
    }
    return k_exit_ok;
}

} // namespace glint::cli

int main(int argc, char** argv) {
    const int code = glint::cli::main(argc, argv);
    glint::cli::check_leaks_before_exit(); // every object of the run is gone; see leak_check.h
    return code;
}
