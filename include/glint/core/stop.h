#pragma once
// A stop that reaches every stage (issue 17): load, validation, texture conversion, the Embree
// build and the render poll one StopToken, which the CLI creates. The flag it reads is the CLI's
// (its signal handler and its --time-limit/--max-memory watchdog set it: a handler can only reach
// static state, so it lives in src/cli/); the token adds no state of its own beyond the memory
// limit, so stages stay free of globals. README "Farm", "Stops".
#include <atomic>
#include <cstddef>

namespace glint {

// Why a stop was requested, when it was a limit (the CLI's exit 5); 0 for a signal.
enum class StopLimit : int { none = 0, time = 1, memory = 2 };

class StopToken {
  public:
    StopToken() = default; // never stops
    // `cancel` is set by signals and the limits; `limit` receives the reason when a limit is the
    // cause. `memory_limit` (bytes, 0 = none) is checked before large allocations.
    StopToken(std::atomic<bool>& cancel, std::atomic<int>& limit, long long memory_limit)
        : m_cancel(&cancel), m_limit(&limit), m_memory_limit(memory_limit) {}

    // A relaxed load: cheap enough for every sample.
    bool stopped() const noexcept { return m_cancel && m_cancel->load(std::memory_order_relaxed); }
    // Throws Error(interrupted, k_stop_message) when stopped.
    void check() const;
    // Before allocating `bytes`: false when the resident set plus `bytes` would exceed the memory
    // limit, and then the stop is requested with StopLimit::memory (so every stage ends).
    bool allows(long long bytes) const noexcept;
    // check(), then throws Error(interrupted, k_stop_message) when allows(bytes) is false.
    void reserve(long long bytes) const;
    const std::atomic<bool>* flag() const noexcept { return m_cancel; }

  private:
    std::atomic<bool>* m_cancel = nullptr;
    std::atomic<int>* m_limit = nullptr;
    long long m_memory_limit = 0;
};

// The message of the Error(interrupted) a stage throws when it stops; the CLI replaces it by the
// signal's or the limit's own (only src/cli/ knows which outputs were written).
inline constexpr const char* k_stop_message = "stopped";

// Pages resident now (/proc/self/statm), in bytes; 0 when it cannot be read.
long long resident_memory_bytes() noexcept;

} // namespace glint
