#include "glint/image/cache_entries.h"

#include "glint/core/sha256.h"
#include "image/temporary_file.h"

#include <algorithm>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <time.h>
#include <unistd.h>
#include <vector>

namespace glint {

namespace fs = std::filesystem;

namespace {

long long nanoseconds(const timespec& t) {
    return t.tv_sec * 1000000000LL + t.tv_nsec;
}

fs::path meta_of(const fs::path& entry) {
    return entry.parent_path() / "meta" / entry.filename();
}

// The hex SHA-256 of a file's bytes; empty when it cannot be read to its end. Polls `stop`.
std::string hash_of_file(const fs::path& path, const StopToken* stop = nullptr) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    Sha256 hash;
    std::vector<char> buffer(1 << 20);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
        if (stop) stop->check();
        hash.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) return {};
    return hash.hex();
}

// Writes a small record atomically (image/temporary_file.h); false on any failure.
bool write_record(const fs::path& path, const std::string& text) {
    try {
        ::mkdir(path.parent_path().c_str(), 0700);
        TemporaryFile tmp(path.string());
        tmp.write_all(text.data(), text.size());
        tmp.commit();
        return true;
    } catch (...) {
        return false;
    }
}

std::string read_record(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return in ? text.str() : std::string();
}

std::string stat_fields(const struct stat& st) {
    return "size " + std::to_string(st.st_size) + "\ninode " + std::to_string(st.st_ino) +
           "\nctime " + std::to_string(nanoseconds(st.st_ctim)) + "\nmtime " +
           std::to_string(nanoseconds(st.st_mtim)) + "\n";
}

// When this process started, in ns since the epoch, less 20 ms: proc(5) gives the start in
// clock ticks after boot (/proc/self/stat field 22), and now minus CLOCK_BOOTTIME's time since
// boot is the boot on the real-time clock. 0 (everything counts as used since) when unknown.
long long process_start_ns() {
    std::ifstream self("/proc/self/stat");
    std::string stat_line;
    std::getline(self, stat_line);
    const std::size_t paren = stat_line.rfind(')'); // the command name may hold spaces
    if (paren == std::string::npos || paren + 2 > stat_line.size()) return 0;
    std::istringstream fields(stat_line.substr(paren + 2));
    std::string field;
    // Field 3 (state) is the first after the name; starttime is field 22.
    for (int i = 3; i <= 22 && fields >> field; ++i) {
    }
    const long ticks = ::sysconf(_SC_CLK_TCK);
    timespec real{}, boot{};
    if (field.empty() || field.find_first_not_of("0123456789") != std::string::npos || ticks <= 0 ||
        ::clock_gettime(CLOCK_REALTIME, &real) != 0 || ::clock_gettime(CLOCK_BOOTTIME, &boot) != 0)
        return 0;
    const long long start_after_boot = std::stoll(field) * (1000000000LL / ticks);
    return nanoseconds(real) - nanoseconds(boot) + start_after_boot - 20000000LL;
}

} // namespace

long long texture_cache_limit(const fs::path& folder, long long requested) {
    if (requested >= 0) return requested;
    struct statvfs vfs {};
    if (::statvfs(folder.c_str(), &vfs) != 0) return k_default_texture_cache_bytes;
    const long long total =
        static_cast<long long>(vfs.f_blocks) * static_cast<long long>(vfs.f_frsize);
    return std::min(k_default_texture_cache_bytes, total / 10);
}

std::string source_content_hash(const fs::path& cache_folder, const fs::path& source,
                                const StopToken* stop) {
    struct stat st {};
    if (::stat(source.c_str(), &st) != 0) return hash_of_file(source, stop);
    Sha256 key;
    key.update("glint source record 1|dev " + std::to_string(st.st_dev) + "\n" + stat_fields(st));
    const fs::path record = cache_folder / "sources" / key.hex();
    const std::string held = read_record(record);
    if (held.size() == 64 && held.find_first_not_of("0123456789abcdef") == std::string::npos) {
        ::utimensat(AT_FDCWD, record.c_str(), nullptr, 0);
        return held;
    }
    const std::string hash = hash_of_file(source, stop);
    // Recorded only when the file did not change while it was read.
    struct stat after {};
    if (!hash.empty() && ::stat(source.c_str(), &after) == 0 &&
        stat_fields(after) == stat_fields(st))
        write_record(record, hash);
    return hash;
}

bool entry_trusted(const fs::path& entry) {
    struct stat st {};
    if (::stat(entry.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
    const fs::path meta = meta_of(entry);
    const std::string record = read_record(meta);
    if (record.rfind("sha256 ", 0) != 0 || record.size() < 7 + 64 + 1) return false;
    const std::string hash = record.substr(7, 64);
    if (record.substr(7 + 64 + 1) != stat_fields(st)) {
        // Replaced or touched since it was recorded: trusted only if its bytes still match.
        if (hash_of_file(entry) != hash) return false;
        return write_record(meta, "sha256 " + hash + "\n" + stat_fields(st));
    }
    ::utimensat(AT_FDCWD, meta.c_str(), nullptr, 0); // last use: now
    return true;
}

bool record_entry(const fs::path& entry, const StopToken* stop) {
    struct stat st {};
    if (::stat(entry.c_str(), &st) != 0) return false;
    std::string hash;
    try {
        hash = hash_of_file(entry, stop);
    } catch (...) {
        std::error_code ec;
        fs::remove(entry, ec);
        throw;
    }
    if (hash.empty()) return false;
    return write_record(meta_of(entry), "sha256 " + hash + "\n" + stat_fields(st));
}

int evict_least_recently_used(const fs::path& folder, long long limit, const fs::path& keep) {
    struct Entry {
        fs::path path;
        long long bytes = 0;
        long long used_ns = 0;
    };
    std::vector<Entry> entries;
    long long total = 0;
    std::error_code ec;
    for (const auto& item : fs::directory_iterator(folder, ec)) {
        const std::string name = item.path().filename().string();
        if (name.empty() || name[0] == '.') continue; // a writer's temporary (temporary_file.h)
        struct stat st {};
        if (::lstat(item.path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
        Entry e{item.path(), static_cast<long long>(st.st_size), nanoseconds(st.st_mtim)};
        struct stat meta {};
        if (::stat(meta_of(item.path()).c_str(), &meta) == 0) {
            e.used_ns = nanoseconds(meta.st_mtim);
            e.bytes += static_cast<long long>(meta.st_size);
        }
        total += e.bytes;
        entries.push_back(std::move(e));
    }
    if (total <= limit) return 0;
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.used_ns < b.used_ns; });
    const long long started = process_start_ns();
    int removed = 0;
    for (const Entry& e : entries) {
        if (total <= limit) break;
        if (e.path == keep || e.used_ns >= started) continue;
        // Another process may remove it first; an open entry stays readable to whoever has it
        // open (unlink(2)).
        if (fs::remove(e.path, ec)) ++removed;
        fs::remove(meta_of(e.path), ec);
        total -= e.bytes;
    }
    return removed;
}

} // namespace glint
