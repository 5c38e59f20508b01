#pragma once
// The one JSON helper the CLI's writers share: a quoted, escaped string.
#include <string>

namespace glint::cli {

inline std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

} // namespace glint::cli
