#pragma once
// Pixel sample positions: stateless and seeded per (pixel, sample), never per thread or tile, so
// an image is bit-identical for any thread count and any tile order.
#include <cstdint>

namespace glint {

struct SamplePoint {
    double x, y; // offset inside the pixel, in [0, 1)
};

// One sample: the pixel centre. More: correlated multi-jittered sampling (Kensler, "Correlated
// Multi-Jittered Sampling", Pixar Technical Memo 13-01, 2013): stratified in 2-D and in each
// 1-D projection, for any sample count.
SamplePoint pixel_sample(std::uint32_t pixel_index, std::uint32_t sample, std::uint32_t count,
                         std::uint32_t seed);

// Independent uniform positions, hashed from (pixel, sample, seed): the `random` pattern, the
// baseline that shows what stratification buys.
SamplePoint random_pixel_sample(std::uint32_t pixel_index, std::uint32_t sample,
                                std::uint32_t seed);

// Kensler's hash-based permutation of [0, length) selected by `pattern` (the memo's permute()).
std::uint32_t permute_index(std::uint32_t index, std::uint32_t length, std::uint32_t pattern);

} // namespace glint
