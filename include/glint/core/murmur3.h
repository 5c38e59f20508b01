#pragma once
// MurmurHash3_x86_32 (Austin Appleby, SMHasher, public domain): the 32-bit hash cryptomatte
// names its ids by (glint/image/cryptomatte.h).
#include <cstdint>
#include <string_view>

namespace glint {

std::uint32_t murmur3_x86_32(std::string_view key, std::uint32_t seed);

} // namespace glint
