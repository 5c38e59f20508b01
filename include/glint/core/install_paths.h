#pragma once
// Where glint's own files are: the plugins, the image I/O module and the OpenColorIO config are
// found relative to libglint_core.so itself, not to the executable, so that the CLI and the
// Python module (whose executable is python3) find the same files, in the build tree and in any
// installed prefix (the build tree mirrors the install layout: bin/, <libdir>/, share/glint/).
#include <string>

namespace glint {

// The folder that holds libglint_core.so (symbolic links and ".." resolved).
std::string core_library_dir();

// <core_library_dir>/glint: glint_oiio.so and plugins/.
std::string glint_library_dir();

// <core_library_dir>/glint/plugins: the plugins built or installed with this library.
std::string shipped_plugin_dir();

// The OCIO config installed with this library: <datadir>/glint/ocio/config.ocio, where datadir
// is where CMake's GNUInstallDirs puts it relative to the library folder.
std::string shipped_ocio_config();

// The OCIO config to use: `explicit_path` (--ocio, or the Python module's `ocio=`) when not
// empty, else $OCIO when set, else shipped_ocio_config() (ARCHITECTURE.md "Colour pipeline").
std::string ocio_config_path(const std::string& explicit_path);

} // namespace glint
