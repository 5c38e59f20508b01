#pragma once
// Logs to stderr with a UTC timestamp; colour only when stderr is a terminal.
#include "glint/core/log.h"

#include <mutex>

namespace glint::cli {

class StderrLogger final : public Logger {
  public:
    explicit StderrLogger(bool quiet);
    void log(LogLevel level, const std::string& message) override;
    void error(const std::string& message); // the one final failure line(s)

  private:
    void write(const char* label, const char* colour, const std::string& message);
    bool m_quiet;
    bool m_colour;
    std::mutex m_mutex;
};

} // namespace glint::cli
