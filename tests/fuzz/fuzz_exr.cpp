// Fuzz target: reading EXR files as checkpoints, tiles and diff inputs are read (OpenEXR through
// glint's reader: header, channels, data window; issue 17 deliverable 8). Seeds: EXRs written by
// a render (tools/dev fuzz makes them).
#include "fuzz_input.h"

#include "glint/image/exr_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = glint::fuzz::write_input(data, size, ".exr");
    glint::fuzz::expect_only_glint_errors([&] {
        (void)glint::read_exr_attributes(path);
        (void)glint::read_exr_file(path);
    });
    return 0;
}
