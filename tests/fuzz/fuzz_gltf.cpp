// Fuzz target: the glTF importer through a standalone .glb scene (tinygltf parses, glint maps
// and validates; issue 17 deliverable 8). Seeds: the .glb/.gltf files of tests/data/gltf.
#include "fuzz_input.h"

#include "glint/core/install_paths.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const glint::PluginRegistry registry(glint::default_plugin_dirs());
    // .glb: the importer chooses binary or JSON by the first bytes, so both forms are reached.
    const std::string path = glint::fuzz::write_input(data, size, ".glb");
    const glint::fuzz::Deadline deadline(5.0);
    glint::fuzz::expect_only_glint_errors([&] {
        (void)glint::load_scene(path, {}, registry, 0.0, nullptr, nullptr, "", {},
                                deadline.token());
    });
    return 0;
}
