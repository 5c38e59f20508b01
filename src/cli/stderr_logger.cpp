#include "stderr_logger.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <unistd.h>

namespace glint::cli {

std::string escape_control_characters(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        char hex[8];
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c < 0x20 || c == 0x7f) {
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else if (c == 0xc2 && i + 1 < text.size() &&
                   static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
            // U+0080..U+009F in UTF-8: C1 controls (0x9b is a CSI to some terminals).
            std::snprintf(hex, sizeof hex, "\\u%04x", static_cast<unsigned char>(text[++i]));
            out += hex;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

StderrLogger::StderrLogger(bool quiet) : m_quiet(quiet), m_colour(::isatty(STDERR_FILENO) != 0) {}

void StderrLogger::write(const char* label, const char* colour, const std::string& text) {
    // Messages carry untrusted strings (scene names, file contents quoted by a parser): a
    // newline or an ANSI escape in them must not start a forged log line or recolour the
    // terminal, so every message is printed on one line with its control characters escaped.
    const std::string message = escape_control_characters(text);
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

void StderrLogger::error(const std::string& text) {
    // Error lines are printed without a timestamp so that "file:line:col: error: ..." starts the
    // line, as compilers print it and editors parse it. Escaped as write() escapes.
    const std::string message = escape_control_characters(text);
    std::lock_guard<std::mutex> lock(m_mutex);
    std::fprintf(stderr, "%s\n", message.c_str());
    std::fflush(stderr);
}

} // namespace glint::cli
