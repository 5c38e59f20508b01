#include "pov_commands.h"

#include "command_support.h"
#include "exit_codes.h"
#include "farm_files.h"
#include "input_guard.h"
#include "limit_watchdog.h"

#include "glint/core/install_paths.h"
#include "glint/image/colour_config.h"
#include "glint/image/output.h"
#include "glint/image/working_space.h"
#include "glint/io/pov_export.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/instantiate.h"
#include "glint/plugin/registry.h"
#include "glint/scene/image_overrides.h"
#include "glint/scene/ir_yaml.h"
#include "glint/scene/loader.h"
#include "glint/scene/scene_desc.h"

#include <chrono>
#include <string>
#include <vector>

namespace glint::cli {

namespace {
constexpr const char* k_no_output = "no output written";
} // namespace

// export-pov and import-pov write one file at their end: a signal or a limit during their load
// stops them with its message and code (128 + n, or 5), as it stops a render's load.
int run_export_pov(const Options& o, StderrLogger& log, SignalState& signals) {
    const LimitWatchdog limits(o, signals, std::chrono::steady_clock::now());
    PluginRegistry registry(default_plugin_dirs());
    const StopToken stop(signals.cancel, signals.limit, limits.memory_limit());
    // One frame: --frame N (keyed values and an SDL scene's clock at N), else frame 0.
    if (!o.frames.empty())
        throw Error(ErrorKind::scene, "glint export-pov writes one frame (use --frame N, not "
                                      "--frames)");
    const int frame = o.frame.value_or(0);
    SceneDesc scene = with_stop_reason(signals, limits, k_no_output, [&] {
        return load_scene(o.scene, o.overrides, registry, frame, nullptr, &log, o.preset, o.pov,
                          &stop);
    });
    refuse_outputs_naming_inputs(scene.input_files, o.outputs, "", {}, false);
    // POV-Ray has no colour management: it gets the rendering-space values glint renders with.
    SceneColours colours(find_ocio_config(o));
    convert_scene_colours(scene, registry, colours);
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

// The .pov scene as YAML: read, overridden and validated exactly as `glint render` would, so
// the file written is a scene glint accepts (docs/povray-import.md "import-pov").
int run_import_pov(const Options& o, StderrLogger& log, SignalState& signals) {
    if (!is_pov_file(o.scene))
        throw Error(ErrorKind::scene, "import-pov: \"" + o.scene + "\" is not a .pov file");
    if (o.outputs.size() != 1)
        throw Error(ErrorKind::scene, "usage: glint import-pov SCENE.pov -o SCENE.yaml");
    std::vector<std::string> inputs;
    const LimitWatchdog limits(o, signals, std::chrono::steady_clock::now());
    const StopToken stop(signals.cancel, signals.limit, limits.memory_limit());
    PovOptions pov = o.pov;
    pov.stop = &stop;
    ir::NodePtr document = with_stop_reason(signals, limits, k_no_output, [&] {
        return load_pov_file(o.scene, pov, &log, nullptr, &inputs);
    });
    refuse_outputs_naming_inputs(inputs, o.outputs, "", {}, false);
    for (const std::string& assignment : o.overrides) apply_override(*document, assignment);
    PluginRegistry registry(default_plugin_dirs());
    with_stop_reason(signals, limits, k_no_output, [&] {
        (void)validate_scene(*document, registry, ValidateOptions{&log, false, &stop});
        return 0;
    });
    write_text_atomically(o.outputs[0], "# Imported by glint " GLINT_VERSION_STRING " from " +
                                            o.scene + " (glint import-pov)\n" +
                                            ir_to_yaml(*document));
    log.info("wrote " + o.outputs[0]);
    return k_exit_ok;
}

} // namespace glint::cli
