// SHA-256 against the test vectors of FIPS 180-4's examples (NIST CSRC "Example Algorithms":
// SHA256.pdf): "abc", the 448-bit two-block message, and the empty message.
#include "glint/core/sha256.h"

#include "core/sha256_blocks.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

using glint::Sha256;

namespace {
std::string digest(const std::string& text) {
    Sha256 h;
    h.update(text);
    return h.hex();
}
} // namespace

TEST(Sha256, FipsExamples) {
    EXPECT_EQ(digest("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(digest(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    // Fed in pieces that straddle the 64-byte blocks: the same digest.
    const std::string million(1000000, 'a');
    Sha256 pieces;
    for (std::size_t at = 0; at < million.size(); at += 999)
        pieces.update(million.data() + at, std::min<std::size_t>(999, million.size() - at));
    EXPECT_EQ(pieces.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// The two compression functions (portable, SHA extensions) agree on every length from 0 to
// 300 bytes and on a 1 MiB buffer, fed whole and in pieces of 1 to 130 bytes (so that buffered
// and direct blocks mix). Bytes from a fixed linear congruential sequence (Knuth's MMIX
// constants).
TEST(Sha256, ShaExtensionsEqualPortable) {
    using namespace glint::sha256_detail;
    if (!has_sha_extensions()) GTEST_SKIP() << "this CPU has no SHA extensions";
    std::vector<unsigned char> bytes(1 << 20);
    std::uint64_t x = 1;
    for (unsigned char& b : bytes) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        b = static_cast<unsigned char>(x >> 56);
    }
    auto run = [](BlocksFunction f, const unsigned char* p, std::size_t blocks) {
        std::uint32_t state[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        f(state, p, blocks);
        return std::vector<std::uint32_t>(state, state + 8);
    };
    for (std::size_t blocks : {1u, 2u, 3u, 17u, 16384u})
        EXPECT_EQ(run(blocks_portable, bytes.data(), blocks),
                  run(blocks_sha_extensions, bytes.data(), blocks))
            << blocks << " blocks";
    // Through Sha256 (which uses the SHA extensions here) against the portable blocks padded by
    // hand (FIPS 180-4 §5.1.1).
    auto portable_digest = [&](std::size_t size) {
        std::vector<unsigned char> m(bytes.begin(), bytes.begin() + size);
        m.push_back(0x80);
        while (m.size() % 64 != 56) m.push_back(0);
        for (int i = 7; i >= 0; --i) m.push_back(static_cast<unsigned char>((size * 8) >> (8 * i)));
        std::uint32_t state[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                  0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
        blocks_portable(state, m.data(), m.size() / 64);
        char hex[65];
        for (int i = 0; i < 8; ++i) std::snprintf(hex + 8 * i, 9, "%08x", state[i]);
        return std::string(hex, 64);
    };
    for (std::size_t size = 0; size <= 300; ++size) {
        Sha256 h;
        h.update(bytes.data(), size);
        EXPECT_EQ(h.hex(), portable_digest(size)) << size << " bytes";
    }
    Sha256 pieces;
    std::size_t at = 0;
    for (std::size_t piece = 1; at < bytes.size(); piece = piece % 130 + 1) {
        const std::size_t n = std::min(piece, bytes.size() - at);
        pieces.update(bytes.data() + at, n);
        at += n;
    }
    EXPECT_EQ(pieces.hex(), portable_digest(bytes.size()));
}
