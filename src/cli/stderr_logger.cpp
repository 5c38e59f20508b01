#include "stderr_logger.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <unistd.h>

namespace glint::cli {

StderrLogger::StderrLogger(bool quiet) : m_quiet(quiet), m_colour(::isatty(STDERR_FILENO) != 0) {}

void StderrLogger::write(const char* label, const char* colour, const std::string& message) {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
    if (m_colour)
        std::fprintf(stderr, "%s glint: %s%s\033[0m: %s\n", stamp, colour, label, message.c_str());
    else
        std::fprintf(stderr, "%s glint: %s: %s\n", stamp, label, message.c_str());
    std::fflush(stderr);
}

void StderrLogger::log(LogLevel level, const std::string& message) {
    if (level == LogLevel::warning) {
        write("warning", "\033[33m", message);
    } else if (!m_quiet && level == LogLevel::info) {
        write("info", "\033[36m", message);
    }
}

void StderrLogger::error(const std::string& message) {
    // Error lines are printed without a timestamp so that "file:line:col: error: ..." starts the
    // line, as compilers print it and editors parse it.
    std::lock_guard<std::mutex> lock(m_mutex);
    std::fprintf(stderr, "%s\n", message.c_str());
    std::fflush(stderr);
}

} // namespace glint::cli
