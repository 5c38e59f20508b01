#pragma once
// --time-limit and --max-memory (README "Farm": limits) for every command that loads, reads or
// converts: render and check, export-pov, import-pov and maketx. A thread looks at the clock and
// the process's peak memory every 20 ms and turns a limit into a stop (the StopToken's flag, so
// every stage ends as it does for a signal); the command then says which limit, exit 5.
#include "command_support.h"
#include "farm.h"
#include "options.h"

#include "glint/core/error.h"

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace glint::cli {

class LimitWatchdog {
  public:
    // Counts from `start` (the command's start). Starts no thread when neither limit is given.
    LimitWatchdog(const Options& o, SignalState& signals,
                  std::chrono::steady_clock::time_point start);
    ~LimitWatchdog();
    LimitWatchdog(const LimitWatchdog&) = delete;
    LimitWatchdog& operator=(const LimitWatchdog&) = delete;

    long long memory_limit() const { return m_memory_limit; }
    // The error of a stop that a limit caused: `time limit of 2 reached; WRITTEN`, or the memory
    // limit exceeded (peak so far) or refused in advance (StopToken::reserve), then WRITTEN.
    Error limit_error(const std::string& written) const;

  private:
    std::string m_time_text, m_memory_text;
    double m_time_limit = 0.0;
    long long m_memory_limit = 0;
    SignalState& m_signals;
    std::atomic<bool> m_watching{true};
    std::thread m_thread;
};

// A stage's stop (it throws k_stop_message) as the CLI reports it: the limit's error when a
// limit stopped it, else `interrupted by signal N; WRITTEN`. Any other error passes unchanged.
template <class Stage>
auto with_stop_reason(const SignalState& signals, const LimitWatchdog& limits,
                      const std::string& written, Stage&& stage) {
    try {
        return stage();
    } catch (const Error& e) {
        if (!is_stop(e)) throw;
        if (signals.limit.load() != 0) throw limits.limit_error(written);
        throw Error(ErrorKind::interrupted, "interrupted by signal " +
                                                std::to_string(signals.signal.load()) + "; " +
                                                written);
    }
}

} // namespace glint::cli
