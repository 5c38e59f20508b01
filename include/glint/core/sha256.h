#pragma once
// SHA-256 (FIPS 180-4), for content keys that must not collide by accident or by design: the
// texture cache names an entry by the hash of its source's bytes and conversion parameters.
#include <cstddef>
#include <cstdint>
#include <string>

namespace glint {

class Sha256 {
  public:
    Sha256();
    void update(const void* data, std::size_t size);
    void update(const std::string& s) { update(s.data(), s.size()); }
    // The digest as 64 lowercase hex digits; the object is spent afterwards.
    std::string hex();

  private:
    std::uint32_t m_h[8];
    unsigned char m_buffer[64];
    // The compression function over whole blocks: portable, or the CPU's SHA instructions
    // (src/core/sha256_blocks.h); the digest is the same.
    void (*m_blocks)(std::uint32_t state[8], const unsigned char* data, std::size_t blocks);
    std::size_t m_used = 0;
    std::uint64_t m_bytes = 0;
};

} // namespace glint
