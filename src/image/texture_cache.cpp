#include "glint/image/texture_cache.h"

#include "glint/core/error.h"
#include "glint/core/sha256.h"
#include "image/temporary_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <unistd.h>

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string mode_text(mode_t mode) {
    char text[8];
    std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
    return text;
}

// mkdir -p, every folder it creates 0700 (the umask can only narrow that).
bool make_private_folders(const fs::path& folder) {
    fs::path partial;
    for (const fs::path& part : folder) {
        partial /= part;
        if (::mkdir(partial.c_str(), 0700) != 0 && errno != EEXIST) return false;
    }
    return true;
}

// $XDG_CACHE_HOME/glint/textures, else $HOME/.cache/glint/textures; empty when neither is set.
fs::path user_cache_folder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return fs::path(xdg) / "glint" / "textures";
    if (const char* home = std::getenv("HOME"); home && *home)
        return fs::path(home) / ".cache" / "glint" / "textures";
    return {};
}

} // namespace

TextureCache texture_cache(const fs::path& given) {
    TextureCache cache;
    const fs::path folder = given.empty() ? user_cache_folder() : given;
    if (folder.empty()) {
        cache.problem = "no texture cache (neither XDG_CACHE_HOME nor HOME is set)";
        return cache;
    }
    const std::string named = "texture cache \"" + folder.string() + "\": ";
    if (!make_private_folders(folder)) {
        cache.problem = named + "cannot be created (" + std::strerror(errno) + ")";
        return cache;
    }
    // The folder itself, not what a symbolic link in its place points to.
    struct stat st {};
    if (::lstat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        cache.problem = named + "not a folder";
        return cache;
    }
    if (st.st_uid != ::geteuid())
        cache.problem = named + "owned by user " + std::to_string(st.st_uid) + ", not by you";
    else if (st.st_mode & S_IWOTH)
        cache.problem = named + "writable by every user (mode " + mode_text(st.st_mode) + ")";
    else if (st.st_mode & S_IWGRP)
        cache.problem = named + "writable by its group (mode " + mode_text(st.st_mode) + ")";
    else if (::access(folder.c_str(), W_OK | X_OK) != 0)
        cache.problem = named + "cannot be written (" + std::strerror(errno) + ")";
    if (cache.problem.empty()) cache.folder = folder;
    return cache;
}

fs::path private_texture_folder() {
    std::vector<fs::path> roots;
    if (const char* runtime = std::getenv("XDG_RUNTIME_DIR"); runtime && *runtime)
        roots.emplace_back(runtime);
    roots.emplace_back("/dev/shm");
    std::error_code ec;
    roots.push_back(fs::temp_directory_path(ec));
    for (const fs::path& root : roots) {
        std::string name = (root / "glint-textures-XXXXXX").string();
        if (::mkdtemp(name.data())) return name; // mode 0700 (mkdtemp(3))
    }
    throw Error(ErrorKind::output, "texture conversion: cannot create a private temporary folder");
}

void write_cache_entry(const fs::path& final_path,
                       const std::function<bool(const std::string& temporary)>& write,
                       const std::string& what) {
    TemporaryFile tmp(final_path.string());
    if (!write(tmp.name())) throw Error(ErrorKind::output, what + ": cannot write " + tmp.name());
    tmp.commit();
}

fs::path cache_file_by_content(const std::vector<unsigned char>& bytes, const std::string& prefix,
                               const std::string& extension) {
    Sha256 hash;
    hash.update(bytes.data(), bytes.size());
    const std::string name = prefix + hash.hex() + extension;
    const auto write_into = [&](const fs::path& folder) {
        const fs::path file = folder / name;
        write_cache_entry(
            file,
            [&](const std::string& temporary) {
                std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
                out.write(reinterpret_cast<const char*>(bytes.data()),
                          static_cast<std::streamsize>(bytes.size()));
                return static_cast<bool>(out.flush());
            },
            "texture cache");
        return file;
    };
    const TextureCache cache = texture_cache();
    if (!cache.folder.empty()) {
        const fs::path file = cache.folder / name;
        std::ifstream in(file, std::ios::binary);
        if (in) {
            // Trusted by its content, not its name: the bytes must hash to the name.
            const std::string held((std::istreambuf_iterator<char>(in)), {});
            Sha256 check;
            check.update(held);
            if (held.size() == bytes.size() && prefix + check.hex() + extension == name) {
                // Its last use (glint/image/cache_entries.h): eviction spares what a render
                // that started before now still has to convert.
                ::utimensat(AT_FDCWD, file.c_str(), nullptr, 0);
                return file;
            }
        }
        try {
            return write_into(cache.folder);
        } catch (const Error&) {
            // An unwritable cache (read-only, full): this render goes on without it.
        }
    }
    return write_into(private_texture_folder());
}

} // namespace glint
