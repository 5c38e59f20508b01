#include "image/temporary_file.h"

#include "glint/core/error.h"

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/random.h>
#include <unistd.h>

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string failure(const std::string& path, const std::string& what, int error) {
    return "output \"" + path + "\": " + what + " (" + std::strerror(error) + ")";
}

std::uint64_t random_64() {
    std::uint64_t value = 0;
    auto* bytes = reinterpret_cast<unsigned char*>(&value);
    std::size_t got = 0;
    while (got < sizeof value) {
        const ssize_t n = ::getrandom(bytes + got, sizeof value - got, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(ErrorKind::output, failure("getrandom", "no random bytes", errno));
        got += static_cast<std::size_t>(n);
    }
    return value;
}

// ".STEM.tmp" and ".EXT": what every temporary of `final_path` starts and ends with.
std::pair<std::string, std::string> temporary_affixes(const fs::path& final_path) {
    return {"." + final_path.stem().string() + ".tmp", final_path.extension().string()};
}

} // namespace

TemporaryFile::TemporaryFile(const std::string& final_path) : m_final(final_path) {
    // A temporary left by a writer that died (SIGKILL, a lost node) goes when its file is
    // written again; a fresh one may belong to a live writer and stays.
    remove_stale_temporaries(final_path);
    const fs::path p(final_path);
    const auto [prefix, suffix] = temporary_affixes(p);
    for (int attempt = 0; attempt < 8 && m_fd < 0; ++attempt) {
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(random_64()));
        m_name = (p.parent_path() / (prefix + "-" + hex + suffix)).string();
        m_fd = ::open(m_name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (m_fd < 0 && errno != EEXIST)
            throw Error(ErrorKind::output,
                        failure(m_final, "cannot create a temporary file", errno));
    }
    if (m_fd < 0)
        throw Error(ErrorKind::output, failure(m_final, "cannot create a temporary file", EEXIST));
    // Held until the descriptor closes, which the kernel does when this process dies however it
    // dies (SIGKILL included): a lock that can be taken means the writer is gone. File systems
    // without locks (some NFS mounts) fail here; the age rule of remove_stale_temporaries then
    // still protects a live writer that is writing.
    (void)::flock(m_fd, LOCK_EX | LOCK_NB);
}

TemporaryFile::~TemporaryFile() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_committed) ::unlink(m_name.c_str());
}

void TemporaryFile::write_all(const void* data, std::size_t size) {
    const auto* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(m_fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(ErrorKind::output, failure(m_final, "cannot write", errno));
        p += n;
        size -= static_cast<std::size_t>(n);
    }
}

void TemporaryFile::commit() {
    if (::fsync(m_fd) != 0)
        throw Error(ErrorKind::output, failure(m_final, "cannot flush to disk", errno));
    const int fd = m_fd;
    m_fd = -1;
    // close() reports the errors of file systems that write back only then (NFS); the
    // descriptor is gone either way (close(2): never retry).
    if (::close(fd) != 0) throw Error(ErrorKind::output, failure(m_final, "cannot close", errno));
    if (std::rename(m_name.c_str(), m_final.c_str()) != 0)
        throw Error(ErrorKind::output, failure(m_final, "cannot rename into place", errno));
    m_committed = true;
    // The rename is durable once the folder is flushed. Some file systems cannot fsync a
    // folder (EINVAL); that is no failure of this write.
    const fs::path parent = fs::path(m_final).parent_path();
    const std::string folder = parent.empty() ? "." : parent.string();
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int error = dir < 0 ? errno : 0;
    if (dir >= 0 && ::fsync(dir) != 0 && errno != EINVAL) error = errno;
    if (dir >= 0) ::close(dir);
    if (error != 0) {
        ::unlink(m_final.c_str());
        throw Error(ErrorKind::output, failure(m_final, "cannot flush its folder", error));
    }
}

void remove_stale_temporaries(const std::string& final_path) {
    const fs::path p(final_path);
    const auto [prefix, suffix] = temporary_affixes(p);
    const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    const auto cutoff =
        fs::file_time_type::clock::now() - std::chrono::seconds(k_stale_temporary_seconds);
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
            !name.ends_with(suffix))
            continue;
        std::error_code ignored;
        if (!it->is_regular_file(ignored)) continue;
        const auto modified = it->last_write_time(ignored);
        if (ignored || modified >= cutoff) continue;
        // Its writer holds an exclusive lock for as long as it lives (TemporaryFile): a lock
        // that cannot be taken belongs to a live writer, whatever the file's age.
        const int fd = ::open(it->path().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0) continue;
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0) fs::remove(it->path(), ignored);
        ::close(fd);
    }
}

} // namespace glint
