#pragma once
// The folder where glint keeps derived texture files: the image texture's linear MIP-mapped
// copies and the glTF importer's extracted embedded images (README, "Texture cache").
// $XDG_CACHE_HOME/glint/textures, else $HOME/.cache/glint/textures, created 0700. It is used only
// when it is a real folder owned by the effective user that neither its group nor other users
// can write: another user who could write it could plant an entry that a render then shows.
// Otherwise, and when it cannot be written, textures are converted for this render only, into a
// private temporary folder (0700, random name) on a memory file system where there is one.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace glint {

struct TextureCache {
    std::filesystem::path folder; // empty: there is no cache this process may use
    std::string problem;          // then why, as the text of the one warning
};

// Finds, creates (0700) and verifies the cache folder: `folder` when it is given (glint
// maketx -o converts into a temporary one), else the user's.
TextureCache texture_cache(const std::filesystem::path& folder = {});

// A fresh private folder (mkdtemp, 0700) under $XDG_RUNTIME_DIR, else /dev/shm, else the system
// temporary folder, for the textures of a render without a usable cache; its files are removed
// by whoever made them. Throws Error(output) when none can be made.
std::filesystem::path private_texture_folder();

// Writes `final_path` atomically: `write` is given a fresh temporary name beside it (random
// suffix, reserved with O_EXCL: image/temporary_file.h) and returns false on failure; the file is
// then renamed into place. Throws Error(output) when any step fails, leaving no file behind.
void write_cache_entry(const std::filesystem::path& final_path,
                       const std::function<bool(const std::string& temporary)>& write,
                       const std::string& what);

// Writes `bytes` into the cache as "<prefix><SHA-256 of the bytes><extension>" unless that file
// already exists with exactly those bytes (verified by their hash, so a planted or damaged file
// is replaced), and returns its path. Without a usable cache, or when it cannot be written, the
// file goes into a private_texture_folder() instead.
std::filesystem::path cache_file_by_content(const std::vector<unsigned char>& bytes,
                                            const std::string& prefix,
                                            const std::string& extension);

} // namespace glint
