// SHA-256 blocks with the x86 SHA extensions: about 5x the portable loop's throughput, which
// matters for the side-car of 1e7 spheres (320 MB) that --stats and the EXR metadata hash.
//
// The state is kept as two vectors, ABEF and CDGH, because SHA256RNDS2 takes it in that order;
// each SHA256RNDS2 does two rounds with the (W + K) pair in the low 64 bits of its message
// operand. The message schedule of FIPS 180-4 §6.2.2 step 1,
//   W[t] = σ1(W[t-2]) + W[t-7] + σ0(W[t-15]) + W[t-16],
// is computed four words at a time: SHA256MSG1 adds σ0(W[t-15]) to W[t-16], the W[t-7] words are
// the two previous vectors shifted by one word (PALIGNR), and SHA256MSG2 adds σ1(W[t-2])
// (Intel SDM vol. 2, SHA256MSG1/SHA256MSG2/SHA256RNDS2; Gulley et al., Intel white paper 2013).
#include "sha256_blocks.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace glint::sha256_detail {

#if defined(__x86_64__) || defined(__i386__)

// From CPUID itself (Intel SDM vol. 2, CPUID: leaf 1 ECX bit 9 SSSE3 and bit 19 SSE4.1, leaf 7
// EBX bit 29 SHA): clang 14 has no "sha" for __builtin_cpu_supports.
bool has_sha_extensions() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return false;
    const bool ssse3 = (c >> 9) & 1u, sse41 = (c >> 19) & 1u;
    if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return false;
    return ssse3 && sse41 && ((b >> 29) & 1u);
}

__attribute__((target("sha,sse4.1,ssse3"))) void
blocks_sha_extensions(std::uint32_t state[8], const unsigned char* data, std::size_t blocks) {
    // The message is big-endian 32-bit words (FIPS 180-4 §3.1): swap the bytes of each.
    const __m128i byte_swap = _mm_set_epi64x(0x0c0d0e0f08090a0bLL, 0x0405060700010203LL);
    // state = {A, B, C, D} {E, F, G, H} -> ABEF, CDGH (lanes high to low).
    __m128i tmp = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(state)),
                                    0xB1); // CDAB
    __m128i cdgh = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(state + 4)),
                                     0x1B);       // EFGH
    __m128i abef = _mm_alignr_epi8(tmp, cdgh, 8); // ABEF
    cdgh = _mm_blend_epi16(cdgh, tmp, 0xF0);      // CDGH
    for (; blocks > 0; --blocks, data += 64) {
        const __m128i abef_in = abef, cdgh_in = cdgh;
        __m128i w[4]; // W[4i .. 4i+3] of the last four groups, w[i % 4]
        for (int i = 0; i < 16; ++i) {
            __m128i& wi = w[i % 4];
            if (i < 4) {
                wi = _mm_shuffle_epi8(
                    _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + 16 * i)), byte_swap);
            } else {
                // w[i % 4] holds group i - 4; groups i - 3, i - 2, i - 1 are the others.
                const __m128i& w3 = w[(i + 1) % 4];
                const __m128i& w2 = w[(i + 2) % 4];
                const __m128i& w1 = w[(i + 3) % 4];
                const __m128i t =
                    _mm_add_epi32(_mm_sha256msg1_epu32(wi, w3), _mm_alignr_epi8(w1, w2, 4));
                wi = _mm_sha256msg2_epu32(t, w1);
            }
            __m128i msg = _mm_add_epi32(
                wi, _mm_load_si128(reinterpret_cast<const __m128i*>(k_round + 4 * i)));
            cdgh = _mm_sha256rnds2_epu32(cdgh, abef, msg); // rounds 4i, 4i + 1
            msg = _mm_shuffle_epi32(msg, 0x0E);
            abef = _mm_sha256rnds2_epu32(abef, cdgh, msg); // rounds 4i + 2, 4i + 3
        }
        abef = _mm_add_epi32(abef, abef_in);
        cdgh = _mm_add_epi32(cdgh, cdgh_in);
    }
    // ABEF, CDGH -> {A, B, C, D} {E, F, G, H}.
    tmp = _mm_shuffle_epi32(abef, 0x1B);     // FEBA
    cdgh = _mm_shuffle_epi32(cdgh, 0xB1);    // DCHG
    abef = _mm_blend_epi16(tmp, cdgh, 0xF0); // DCBA
    cdgh = _mm_alignr_epi8(cdgh, tmp, 8);    // HGFE
    _mm_storeu_si128(reinterpret_cast<__m128i*>(state), abef);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(state + 4), cdgh);
}

#else

bool has_sha_extensions() {
    return false;
}

void blocks_sha_extensions(std::uint32_t state[8], const unsigned char* data, std::size_t blocks) {
    blocks_portable(state, data, blocks);
}

#endif

BlocksFunction sha256_blocks() {
    return has_sha_extensions() ? blocks_sha_extensions : blocks_portable;
}

} // namespace glint::sha256_detail
