#include "glint/core/murmur3.h"

namespace glint {

namespace {

constexpr std::uint32_t rotl(std::uint32_t x, int r) {
    return (x << r) | (x >> (32 - r));
}

// The finalisation mix: forces every input bit to affect every output bit (Appleby,
// MurmurHash3.cpp "fmix32").
constexpr std::uint32_t fmix32(std::uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

constexpr std::uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;

constexpr std::uint32_t scramble(std::uint32_t k) {
    return rotl(k * c1, 15) * c2;
}

} // namespace

std::uint32_t murmur3_x86_32(std::string_view key, std::uint32_t seed) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(key.data());
    const std::size_t n = key.size(), blocks = n / 4;
    std::uint32_t h = seed;
    // Body: 4-byte blocks read little-endian, whatever the host's byte order, so the hash of a
    // name is the same on every machine (as cryptomatte needs).
    for (std::size_t i = 0; i < blocks; ++i) {
        const unsigned char* b = bytes + 4 * i;
        const std::uint32_t k = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 |
                                std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
        h ^= scramble(k);
        h = rotl(h, 13) * 5 + 0xe6546b64u;
    }
    // Tail: the last 1-3 bytes.
    const unsigned char* tail = bytes + 4 * blocks;
    std::uint32_t k = 0;
    switch (n & 3) {
    case 3:
        k ^= std::uint32_t(tail[2]) << 16;
        [[fallthrough]];
    case 2:
        k ^= std::uint32_t(tail[1]) << 8;
        [[fallthrough]];
    case 1:
        k ^= tail[0];
        h ^= scramble(k);
        break;
    default:
        break;
    }
    return fmix32(h ^ static_cast<std::uint32_t>(n));
}

} // namespace glint
