#pragma once
// The one exception type of library code. It carries every diagnostic of a failed stage (a scene
// file reports all its errors at once) and a category that src/cli/ maps to an exit code.
#include <stdexcept>
#include <string>
#include <vector>

namespace glint {

// 1-based line and column, as editors show them; line 0 means "no position".
struct SourceLoc {
    std::string file;
    int line = 0;
    int column = 0;

    std::string to_string() const;
};

enum class ErrorKind {
    render,       // exit 1: the render itself failed
    scene,        // exit 2: usage or scene error
    missing_file, // exit 3: an input file does not exist or cannot be read
    output,       // exit 4: an output cannot be written
    resource,     // exit 5: a time or memory limit was reached
    interrupted,  // stopped by a signal or a checkpoint request (the CLI picks 75 or 128+n)
};

struct Diagnostic {
    SourceLoc loc;
    std::string message; // without the "file:line:col: error: " prefix

    // "file:line:col: error: message" (the prefix is omitted when there is no location).
    std::string format() const;
};

class Error : public std::runtime_error {
  public:
    Error(ErrorKind kind, std::vector<Diagnostic> diagnostics);
    Error(ErrorKind kind, SourceLoc loc, std::string message);
    Error(ErrorKind kind, std::string message);

    ErrorKind kind() const { return m_kind; }
    const std::vector<Diagnostic>& diagnostics() const { return m_diagnostics; }

  private:
    ErrorKind m_kind;
    std::vector<Diagnostic> m_diagnostics;
};

// Collects diagnostics while a stage keeps going, so that a file reports all of its errors.
class Diagnostics {
  public:
    void error(const SourceLoc& loc, std::string message);
    bool empty() const { return m_list.empty(); }
    const std::vector<Diagnostic>& list() const { return m_list; }
    // Throws Error(kind, all collected diagnostics) if there are any.
    void throw_if_any(ErrorKind kind = ErrorKind::scene) const;

  private:
    std::vector<Diagnostic> m_list;
};

} // namespace glint
