#pragma once
// The compression an EXR output is written with: OpenEXR's lossless methods (OpenEXR,
// "Technical Introduction", section "Data Compression"); zip and zips deflate with zlib at a
// level from 1 (fastest) to 9 (smallest). The lossy ones (pxr24, b44, dwaa, ...) are left out:
// they would change cryptomatte ids and object ids, which are bit patterns (docs/aovs.md). glint's
// default is zip at level 1: at 1280x720 the higher levels cost more time than they save space
// (docs/performance.md). POV-Ray 3.7 writes zip at OpenEXR's default level, 4, and `tools/bench`
// writes that when it compares the two.
#include <optional>
#include <string>

namespace glint {

enum class ExrMethod { none, rle, zips, zip, piz };

struct ExrCompression {
    ExrMethod method = ExrMethod::zip;
    int zip_level = 1; // zlib level, used by zip and zips only
};

// "zip", "zip:4", "piz", "none", ...: a method name, and for zip/zips an optional ":LEVEL" in
// 1..9 (default 1). Empty when the text is none of these.
std::optional<ExrCompression> parse_exr_compression(const std::string& text);

// The names parse_exr_compression accepts, for messages and --help.
const char* exr_compression_names();

} // namespace glint
