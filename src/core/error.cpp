#include "glint/core/error.h"

namespace glint {

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) {
        if (!text.empty()) text += '\n';
        text += d.format();
    }
    return text;
}
} // namespace

std::string SourceLoc::to_string() const {
    if (file.empty()) return {};
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::format() const {
    const std::string where = loc.to_string();
    return where.empty() ? "error: " + message : where + ": error: " + message;
}

Error::Error(ErrorKind kind, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), m_kind(kind), m_diagnostics(std::move(diagnostics)) {}

Error::Error(ErrorKind kind, SourceLoc loc, std::string message)
    : Error(kind, std::vector<Diagnostic>{Diagnostic{std::move(loc), std::move(message)}}) {}

Error::Error(ErrorKind kind, std::string message) : Error(kind, SourceLoc{}, std::move(message)) {}

void Diagnostics::error(const SourceLoc& loc, std::string message) {
    m_list.push_back(Diagnostic{loc, std::move(message)});
}

void Diagnostics::throw_if_any(ErrorKind kind) const {
    if (!m_list.empty()) throw Error(kind, m_list);
}

} // namespace glint
