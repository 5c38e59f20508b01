// EXR compression names as the command line spells them (glint/image/exr_compression.h).
#include "glint/image/exr_compression.h"

#include <array>
#include <charconv>
#include <utility>

namespace glint {

namespace {

// OpenEXR's own names for its methods (the `compression` attribute as exrheader and
// oiiotool print it).
constexpr std::array<std::pair<const char*, ExrMethod>, 5> k_methods{{
    {"none", ExrMethod::none},
    {"rle", ExrMethod::rle},
    {"zips", ExrMethod::zips},
    {"zip", ExrMethod::zip},
    {"piz", ExrMethod::piz},
}};

} // namespace

std::optional<ExrCompression> parse_exr_compression(const std::string& text) {
    const std::size_t colon = text.find(':');
    const std::string name = text.substr(0, colon);
    for (const auto& [n, method] : k_methods) {
        if (name != n) continue;
        ExrCompression c;
        c.method = method;
        if (colon == std::string::npos) return c;
        // Only the zlib methods have a level (zlib's deflateInit: 1..9).
        if (method != ExrMethod::zip && method != ExrMethod::zips) return std::nullopt;
        const char* first = text.data() + colon + 1;
        const char* last = text.data() + text.size();
        const auto r = std::from_chars(first, last, c.zip_level);
        if (r.ec != std::errc() || r.ptr != last || first == last || c.zip_level < 1 ||
            c.zip_level > 9)
            return std::nullopt;
        return c;
    }
    return std::nullopt;
}

const char* exr_compression_names() {
    return "none, rle, zips[:LEVEL], zip[:LEVEL], piz (LEVEL 1 to 9)";
}

} // namespace glint
