#include "glint/core/install_paths.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

// The path from the library folder to glint's data folder, from the CMake install layout
// (CMakeLists.txt sets it for this file alone); the build tree is laid out the same way.
#ifndef GLINT_DATA_FROM_LIBDIR
#define GLINT_DATA_FROM_LIBDIR "../share/glint"
#endif

namespace glint {

namespace fs = std::filesystem;

std::string core_library_dir() {
    Dl_info info{};
    if (::dladdr(reinterpret_cast<void*>(&core_library_dir), &info) == 0 || !info.dli_fname)
        return ".";
    const fs::path library(info.dli_fname);
    std::error_code ec;
    const fs::path real = fs::canonical(library, ec);
    return (ec ? library.lexically_normal() : real).parent_path().string();
}

std::string glint_library_dir() {
    return (fs::path(core_library_dir()) / "glint").string();
}

std::string shipped_plugin_dir() {
    return (fs::path(glint_library_dir()) / "plugins").string();
}

std::string shipped_ocio_config() {
    return (fs::path(core_library_dir()) / GLINT_DATA_FROM_LIBDIR / "ocio" / "config.ocio")
        .lexically_normal()
        .string();
}

std::string ocio_config_path(const std::string& explicit_path) {
    if (!explicit_path.empty()) return explicit_path;
    if (const char* env = std::getenv("OCIO"); env && *env) return env;
    return shipped_ocio_config();
}

} // namespace glint
