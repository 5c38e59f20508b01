// Fuzz target: the POV-Ray SDL reader and its mapping (load → validate; issue 17 deliverable 8).
// Seeds: tests/data/pov and scenes/qa/*.pov (tools/dev fuzz).
#include "fuzz_input.h"

#include "glint/core/install_paths.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const glint::PluginRegistry registry(glint::default_plugin_dirs());
    const std::string path = glint::fuzz::write_input(data, size, ".pov");
    glint::PovOptions options;
    options.width = 8;
    options.height = 6;
    const glint::fuzz::Deadline deadline(5.0);
    glint::fuzz::expect_only_glint_errors([&] {
        (void)glint::load_scene(path, {}, registry, 0.0, nullptr, nullptr, "", options,
                                deadline.token());
    });
    return 0;
}
