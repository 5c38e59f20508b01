#include "glint/image/texture_cache.h"

#include "glint/core/error.h"
#include "image/temporary_file.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace glint {

namespace fs = std::filesystem;

fs::path texture_cache_folder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return fs::path(xdg) / "glint" / "textures";
    if (const char* home = std::getenv("HOME"); home && *home)
        return fs::path(home) / ".cache" / "glint" / "textures";
    return fs::temp_directory_path() / ("glint-textures-" + std::to_string(::getuid()));
}

fs::path cache_file_by_content(const std::vector<unsigned char>& bytes, const std::string& prefix,
                               const std::string& extension) {
    // FNV-1a, 64 bit (Fowler, Noll, Vo): stable across compilers and runs, unlike std::hash.
    std::uint64_t hash = 14695981039346656037ull;
    for (unsigned char b : bytes) {
        hash ^= b;
        hash *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    const fs::path folder = texture_cache_folder();
    const fs::path file = folder / (prefix + hex + extension);
    std::error_code ec;
    if (fs::exists(file, ec) && fs::file_size(file, ec) == bytes.size()) return file;
    fs::create_directories(folder, ec);
    // A unique temporary (two renders on shared storage may fill the cache at once), every
    // write checked, renamed into place only when complete.
    TemporaryFile tmp(file.string());
    tmp.write_all(bytes.data(), bytes.size());
    tmp.commit();
    return file;
}

} // namespace glint
