#pragma once
// The boundary between glint_core and glint_oiio.so, the module that holds every use of
// OpenImageIO outside the image texture plugin. OpenImageIO as Debian builds it pulls in about
// 260 shared libraries (DICOM, HEIF, video codecs, ...) whose relocation and static
// initialisation cost about 0.3 s per process (measured with callgrind: 955 M instructions for
// `glint --version`). Loading it with dlopen only when an image other than EXR is written or
// read keeps that cost out of every render that writes EXR. Both sides are built from this tree
// with the same compiler, so C++ types may cross the boundary.
#include <map>
#include <string>
#include <vector>

namespace glint::oiio_module {

inline constexpr int k_abi_version = 3;

struct ImagePixels {
    int width = 0, height = 0, channels = 0;
    bool floating_point = false;  // the file stores float or half samples
    bool declared_linear = false; // the file says its integer samples are linear (gAMA 1.0)
    std::vector<float> pixels;    // width × height × channels, row 0 at the top
};

// What an image file's header says, read without decoding a pixel.
struct ImageHeader {
    int width = 0, height = 0, depth = 1;
};

struct Functions {
    int abi_version;
    // Encodes `rgb` (width × height × 3 display-referred floats) into `bytes`, in the format
    // that the extension of `format_path` names, quantised to 16 bits when `sixteen` else 8
    // (clamped to [0, 1], rounded to nearest). Nothing is written to disk: the caller writes the
    // bytes and checks each write. Returns "" on success, else the reason.
    std::string (*encode_display)(const std::string& format_path, int width, int height,
                                  const float* rgb, bool sixteen, int jpeg_quality,
                                  const std::map<std::string, std::string>& attributes,
                                  std::vector<unsigned char>& bytes);
    // Reads the first subimage as floats. Returns "" on success, else the reason.
    std::string (*read)(const std::string& path, ImagePixels& out);
    // Reads only the header of the first subimage, as the image texture plugin does before it
    // decodes (OpenImageIO's ImageBuf::init_spec, so the reason is the plugin's word for word:
    // `glint check` reports what `render` would). Returns "" on success, else the reason.
    std::string (*read_header)(const std::string& path, ImageHeader& out);
};

} // namespace glint::oiio_module

extern "C" const glint::oiio_module::Functions* glint_oiio_module();

namespace glint {
// Loads glint_oiio.so (from glint's library folder) on first use; throws Error(output) naming
// the file when it cannot be loaded.
const oiio_module::Functions& oiio_functions();
} // namespace glint
