#pragma once
// What the texture cache knows about its entries (README, "Texture cache"): a record per entry
// of the SHA-256 of its bytes (the trust check), its last use (for LRU eviction under a size
// limit), and a record per source file version of the SHA-256 of its bytes (so a render does not
// reread every source to find its entry). Records live in sub-folders of the cache folder:
//   meta/<entry name>     "sha256 <hex>\nsize <n>\ninode <n>\nctime <ns>\nmtime <ns>\n"; its own
//                         modification time is the entry's last use (independent of atime,
//                         which noatime/relatime mounts do not keep)
//   sources/<key>         the hex SHA-256 of a source file's bytes, the key a hash of the
//                         source's device, inode, size, mtime and ctime
// Every function tolerates files that another process removes or replaces at the same time:
// a vanished file is a miss, never an error.
#include "glint/core/stop.h"

#include <filesystem>
#include <string>

namespace glint {

// The default size limit: 10 GiB, at most a tenth of the cache's file system. 10 GiB holds
// about 280 converted 2K textures (36 MB each as float RGB with MIP levels) or 70 4K ones, a
// production scene's whole set, so a farm node converts each once; a tenth keeps a small home or
// container file system from filling with derived files.
inline constexpr long long k_default_texture_cache_bytes = 10LL << 30;

// `requested` bytes (>= 0, from --texture-cache-size), or the default for `folder` when < 0.
long long texture_cache_limit(const std::filesystem::path& folder, long long requested);

// The hex SHA-256 of `source`'s bytes, taken from its record when the file's device, inode,
// size, mtime and ctime are those recorded (the kernel sets ctime on every change of content or
// metadata, and no system call sets it back), else computed and recorded. An unwritable record
// is only recomputed next time. Reading a large source takes seconds (200 MB: about 2 s), so
// `stop` is polled per MiB: Error(interrupted) when it is set.
std::string source_content_hash(const std::filesystem::path& cache_folder,
                                const std::filesystem::path& source,
                                const StopToken* stop = nullptr);

// True when `entry` (a file in the cache folder) has a record and its bytes hash to the recorded
// SHA-256: checked by rehashing unless the entry's inode, size, ctime and mtime are still those
// recorded (an entry is never modified in place: a change makes a new ctime). A trusted entry's
// last use is set to now.
bool entry_trusted(const std::filesystem::path& entry);

// Records `entry` (just written): the SHA-256 of its bytes and its stat fields; last use now.
// Returns false when the record cannot be written (the entry is then not trusted next time).
// `stop` is polled while the entry is hashed; a stop removes the entry and throws
// Error(interrupted), so a stopped conversion leaves nothing.
bool record_entry(const std::filesystem::path& entry, const StopToken* stop = nullptr);

// Removes least-recently-used entries (and their records) until the folder's entries total at
// most `limit` bytes, except `keep` and every entry used since this process started (so neither
// this render's textures nor those of a render that started after it are removed under it).
// Returns the number of entries removed.
int evict_least_recently_used(const std::filesystem::path& folder, long long limit,
                              const std::filesystem::path& keep);

} // namespace glint
