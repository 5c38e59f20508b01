#pragma once
// The folder where glint keeps derived texture files: the image texture's linear MIP-mapped
// copies and the glTF importer's extracted embedded images. $XDG_CACHE_HOME/glint/textures,
// else ~/.cache/glint/textures, else a per-user folder under the system temporary folder.
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

std::filesystem::path texture_cache_folder();

// Writes `bytes` into the cache folder as "<prefix><64-bit FNV-1a of the bytes><extension>" unless
// that file already exists (same content, same name), and returns its path. Written under a
// temporary name and renamed, so concurrent renders never see half a file. Throws
// Error(output) when the folder or file cannot be written.
std::filesystem::path cache_file_by_content(const std::vector<unsigned char>& bytes,
                                            const std::string& prefix,
                                            const std::string& extension);

} // namespace glint
