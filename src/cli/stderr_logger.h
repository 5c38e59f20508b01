#pragma once
// Logs to stderr with a UTC timestamp; colour only when stderr is a terminal.
#include "glint/core/log.h"

#include <mutex>

namespace glint::cli {

// `text` with C0 and C1 control characters and DEL written as \n, \r, \t, \xNN or \u00NN, so a
// message is one line and cannot carry terminal escapes; other bytes (UTF-8) are kept.
std::string escape_control_characters(const std::string& text);

class StderrLogger final : public Logger {
  public:
    explicit StderrLogger(bool quiet);
    void log(LogLevel level, const std::string& message) override;
    void error(const std::string& text); // the one final failure line(s)

  private:
    void write(const char* label, const char* colour, const std::string& text);
    bool m_quiet;
    bool m_colour;
    std::mutex m_mutex;
};

} // namespace glint::cli
