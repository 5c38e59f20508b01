#include "glint/core/stop.h"

#include "glint/core/error.h"

#include <unistd.h>

#include <cstdio>

namespace glint {

void StopToken::check() const {
    if (stopped()) throw Error(ErrorKind::interrupted, k_stop_message);
}

bool StopToken::allows(long long bytes) const noexcept {
    if (m_memory_limit <= 0 || bytes <= 0) return true;
    if (resident_memory_bytes() + bytes <= m_memory_limit) return true;
    // Refused: the reason first, so that whoever sees the flag also sees why.
    if (m_limit) m_limit->store(static_cast<int>(StopLimit::memory));
    if (m_cancel) m_cancel->store(true);
    return false;
}

void StopToken::reserve(long long bytes) const {
    check();
    if (!allows(bytes)) throw Error(ErrorKind::interrupted, k_stop_message);
}

long long resident_memory_bytes() noexcept {
    // statm: size resident shared text lib data dt, in pages (proc(5)). Read with stdio: no
    // allocation, as this runs inside Embree's memory monitor.
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    long long size = 0, resident = 0;
    const int n = std::fscanf(f, "%lld %lld", &size, &resident);
    std::fclose(f);
    if (n != 2) return 0;
    return resident * static_cast<long long>(::sysconf(_SC_PAGESIZE));
}

} // namespace glint
