#include "glint/render/sampler.h"

#include <cmath>

namespace glint {

std::uint32_t permute_index(std::uint32_t i, std::uint32_t l, std::uint32_t p) {
    // Cycle-walking a bijection of [0, 2^k) until the value falls in [0, l) (Kensler §3). Every
    // step is invertible on the low k bits (odd multipliers, xor-shifts of masked bits).
    std::uint32_t w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= p;
        i *= 0xe170893du;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3fu;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1u | p >> 27;
        i *= 0x6935fa69u;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & w) >> 2;
        i *= 0xc860a3dfu;
        i &= w;
        i ^= i >> 5;
    } while (i >= l);
    return (i + p) % l;
}

namespace {

// Kensler's randfloat(): a hash of (i, p) to [0, 1).
double hash_unit(std::uint32_t i, std::uint32_t p) {
    i ^= p;
    i ^= i >> 17;
    i ^= i >> 10;
    i *= 0xb36534e5u;
    i ^= i >> 12;
    i ^= i >> 21;
    i *= 0x93fc4795u;
    i ^= 0xdf6e307fu;
    i ^= i >> 17;
    i *= 1u | p >> 18;
    return static_cast<double>(i) * (1.0 / 4294967296.0);
}

} // namespace

SamplePoint pixel_sample(std::uint32_t pixel_index, std::uint32_t sample, std::uint32_t count,
                         std::uint32_t seed) {
    if (count <= 1) return {0.5, 0.5};
    // Pattern per pixel: a hash of the pixel index and the scene seed.
    const std::uint32_t p =
        static_cast<std::uint32_t>(hash_unit(pixel_index, seed ^ 0x9e3779b9u) * 4294967296.0);
    const auto m = static_cast<std::uint32_t>(std::sqrt(static_cast<double>(count)));
    const std::uint32_t n = (count + m - 1) / m;
    const std::uint32_t s = permute_index(sample, count, p * 0x51633e2du);
    const std::uint32_t sx = permute_index(s % m, m, p * 0x68bc21ebu);
    const std::uint32_t sy = permute_index(s / m, n, p * 0x02e5be93u);
    const double jx = hash_unit(s, p * 0x967a889bu);
    const double jy = hash_unit(s, p * 0x368cc8b7u);
    return {(s % m + (sy + jx) / n) / m, (s / m + (sx + jy) / m) / n};
}

SamplePoint random_pixel_sample(std::uint32_t pixel_index, std::uint32_t sample,
                                std::uint32_t seed) {
    const std::uint32_t p =
        static_cast<std::uint32_t>(hash_unit(pixel_index, seed ^ 0x85ebca6bu) * 4294967296.0);
    return {hash_unit(sample, p * 0x2c1b3c6du), hash_unit(sample, p * 0x297a2d39u)};
}

} // namespace glint
