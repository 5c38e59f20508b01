#pragma once
// The temporary file behind every atomic write (output.cpp, texture_cache.cpp): a sibling of
// the final file named ".STEM.tmp-<16 hex digits>.EXT", the digits random (getrandom, 64 bits)
// so that no two writers share one, also across hosts on shared storage and across PID
// namespaces, and reserved with O_CREAT | O_EXCL. Every write, fsync and close is checked; the
// file is renamed to its final name only when all of them succeeded, and removed otherwise.
#include <cstddef>
#include <string>

namespace glint {

class TemporaryFile {
  public:
    // Creates the temporary beside `final_path`, first removing stale temporaries of it
    // (remove_stale_temporaries); throws Error(output) when it cannot.
    explicit TemporaryFile(const std::string& final_path);
    ~TemporaryFile(); // removes the temporary unless commit() succeeded
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    const std::string& name() const { return m_name; }
    int fd() const { return m_fd; }

    // Appends `size` bytes; throws Error(output) naming the final path and the system's reason.
    void write_all(const void* data, std::size_t size);
    // fsync and close the temporary, rename it to the final name, fsync the folder. Throws
    // Error(output) when any step fails, leaving nothing under either name.
    void commit();

  private:
    std::string m_final;
    std::string m_name;
    int m_fd = -1;
    bool m_committed = false;
};

// A temporary of `final_path` is stale when its writer is gone, known by its lock: every writer
// holds an exclusive flock(2) on its temporary until it ends, and the kernel drops it when the
// process dies (SIGKILL, a lost node's processes; a random suffix names no PID to ask about).
// It must also be unmodified for this long: that covers the moment between a writer's O_EXCL
// create and its flock, and file systems without locks, where a writer that is still writing
// keeps the time fresh. README "Output files" documents it.
inline constexpr int k_stale_temporary_seconds = 60;

// Removes ".STEM.tmp*.EXT" siblings of `final_path` whose lock can be taken and that were last
// modified more than k_stale_temporary_seconds ago. Failures are ignored (another process may
// remove them first).
void remove_stale_temporaries(const std::string& final_path);

} // namespace glint
