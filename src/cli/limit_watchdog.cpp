#include "limit_watchdog.h"

#include "glint/core/stop.h"

namespace glint::cli {

LimitWatchdog::LimitWatchdog(const Options& o, SignalState& signals,
                             std::chrono::steady_clock::time_point start)
    : m_time_text(o.time_limit), m_memory_text(o.max_memory),
      m_time_limit(o.time_limit.empty() ? 0.0 : parse_duration(o.time_limit)),
      m_memory_limit(o.max_memory.empty() ? 0 : parse_bytes(o.max_memory)), m_signals(signals) {
    if (m_time_limit <= 0.0 && m_memory_limit <= 0) return;
    m_thread = std::thread([this, start] {
        while (m_watching.load()) {
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const StopLimit kind = m_time_limit > 0.0 && elapsed > m_time_limit ? StopLimit::time
                                   : m_memory_limit > 0 && peak_memory_bytes() > m_memory_limit
                                       ? StopLimit::memory
                                       : StopLimit::none;
            if (kind != StopLimit::none) {
                m_signals.limit = static_cast<int>(kind);
                m_signals.cancel = true;
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    });
}

LimitWatchdog::~LimitWatchdog() {
    m_watching = false;
    if (m_thread.joinable()) m_thread.join();
}

Error LimitWatchdog::limit_error(const std::string& written) const {
    if (m_signals.limit.load() == static_cast<int>(StopLimit::time))
        return Error(ErrorKind::resource, "time limit of " + m_time_text + " reached; " + written);
    // The watchdog stops a process whose peak passed the limit; a stage stops earlier when what
    // it is about to allocate would pass it (StopToken::reserve, Embree's monitor).
    const long long peak = peak_memory_bytes();
    const std::string why = peak > m_memory_limit
                                ? " exceeded (peak " + std::to_string(peak >> 20) + " MiB)"
                                : " would be exceeded by the next allocation (peak " +
                                      std::to_string(peak >> 20) + " MiB so far)";
    return Error(ErrorKind::resource, "memory limit of " + m_memory_text + why + "; " + written);
}

} // namespace glint::cli
