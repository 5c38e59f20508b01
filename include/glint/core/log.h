#pragma once
// Library code reports progress and warnings through a Logger it is handed; only src/cli/ decides
// how (and whether) they are printed.
#include <string>

namespace glint {

enum class LogLevel { debug, info, warning };

class Logger {
  public:
    virtual ~Logger() = default;
    virtual void log(LogLevel level, const std::string& message) = 0;

    void info(const std::string& message) { log(LogLevel::info, message); }
    void warn(const std::string& message) { log(LogLevel::warning, message); }
};

// Discards everything; for tests and library users that do not want logs.
class NullLogger final : public Logger {
  public:
    void log(LogLevel, const std::string&) override {}
};

} // namespace glint
