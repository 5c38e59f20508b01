// Loads glint_oiio.so on first use (see src/image/oiio/oiio_module.h for why it is separate).
#include "glint/core/error.h"
#include "glint/core/install_paths.h"
#include "image/oiio/oiio_module.h"

#include <dlfcn.h>
#include <filesystem>
#include <mutex>

namespace glint {

namespace {

// The module sits in glint/ beside libglint_core.so, in the build tree and when installed.
std::string module_path() {
    return (std::filesystem::path(glint_library_dir()) / "glint_oiio.so").string();
}

const oiio_module::Functions* load(std::string& error) {
    const std::string path = module_path();
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        error = "cannot load the image I/O module \"" + path + "\" (" + ::dlerror() + ")";
        return nullptr;
    }
    using Entry = const oiio_module::Functions* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "glint_oiio_module"));
    const oiio_module::Functions* f = entry ? entry() : nullptr;
    if (!f || f->abi_version != oiio_module::k_abi_version) {
        error = "image I/O module \"" + path + "\" is from another glint build";
        return nullptr;
    }
    return f; // never unloaded: OpenImageIO keeps global state (its plugin and TIFF tables)
}

} // namespace

const oiio_module::Functions& oiio_functions() {
    // The dynamic linker holds one copy of a loaded module per process whatever we do; this
    // only remembers the answer so every later image costs nothing.
    static std::once_flag once;
    static const oiio_module::Functions* functions = nullptr;
    static std::string error;
    std::call_once(once, [] { functions = load(error); });
    if (!functions) throw Error(ErrorKind::output, error);
    return *functions;
}

} // namespace glint
