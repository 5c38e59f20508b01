#pragma once
// SHA-256's compression function (FIPS 180-4 §6.2.2) over whole 64-byte blocks, in two
// implementations with the same results: portable C++ and the x86 SHA extensions. Sha256 picks
// one per object (sha256_blocks()); the tests run both.
#include <cstddef>
#include <cstdint>

namespace glint::sha256_detail {

using BlocksFunction = void (*)(std::uint32_t state[8], const unsigned char* data,
                                std::size_t blocks);

// FIPS 180-4 §4.2.2: the first 32 bits of the fractional parts of the cube roots of the first
// 64 primes (16-byte aligned for the vector loads).
alignas(16) extern const std::uint32_t k_round[64];

void blocks_portable(std::uint32_t state[8], const unsigned char* data, std::size_t blocks);

// Intel SHA extensions (SHA256RNDS2, SHA256MSG1, SHA256MSG2; Gulley et al., "Intel SHA
// Extensions", Intel white paper 2013). Only where has_sha_extensions() says the CPU has them.
void blocks_sha_extensions(std::uint32_t state[8], const unsigned char* data, std::size_t blocks);
bool has_sha_extensions();

// The fastest of the two this CPU runs.
BlocksFunction sha256_blocks();

} // namespace glint::sha256_detail
