// Fuzz target: the YAML scene loader and validation (load → validate; issue 17 deliverable 8).
// Seeds: scenes/*.yaml and tests/scenes/bad (tools/dev fuzz).
#include "fuzz_input.h"

#include "glint/core/install_paths.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const glint::PluginRegistry registry(glint::default_plugin_dirs());
    const std::string path = glint::fuzz::write_input(data, size, ".yaml");
    const glint::fuzz::Deadline deadline(5.0);
    glint::fuzz::expect_only_glint_errors([&] {
        (void)glint::load_scene(path, {}, registry, 0.0, nullptr, nullptr, "", {},
                                deadline.token());
    });
    return 0;
}
