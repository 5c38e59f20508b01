#pragma once
// The image texture's pixel limit (README "Limits") and its message, shared by the image texture
// plugin, which refuses a file from its header before decoding it, and `glint check`, which
// reads the same header (image/texture_check.h) so that it refuses what render would.
#include <string>

namespace glint {

// 8192 x 8192. The conversion holds the image as float RGBA, its RGB copy and the MIP chain at
// once (about 40 bytes a pixel); beyond 2^26 pixels OpenImageIO's 32-bit byte counts of a float
// RGBA image also overflow (a 16k x 16k PNG crashed inside its decoder).
inline constexpr long long k_max_texture_pixels = 1LL << 26;

// "" when a texture of this header's size is allowed, else the reason (after `image texture
// "FILE": `).
inline std::string texture_size_problem(int width, int height, int depth) {
    const long long pixels =
        static_cast<long long>(width) * height * static_cast<long long>(depth > 1 ? depth : 1);
    if (pixels <= k_max_texture_pixels) return "";
    return std::to_string(width) + "x" + std::to_string(height) +
           " pixels is too large (expected at most 67108864 pixels, e.g. 8192x8192)";
}

} // namespace glint
