// SHA-256 against the test vectors of FIPS 180-4's examples (NIST CSRC "Example Algorithms":
// SHA256.pdf): "abc", the 448-bit two-block message, and the empty message.
#include "glint/core/sha256.h"

#include <gtest/gtest.h>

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
