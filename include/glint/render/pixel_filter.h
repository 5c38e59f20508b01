#pragma once
// Pixel reconstruction filters by filter importance sampling (Ernst et al., "Filter Importance
// Sampling", IEEE RT 2006; pbrt-v4 §8.8.3): sample positions are drawn with the filter's
// density and averaged with equal weights, so a pixel depends only on its own samples and any
// tiling gives the same bits. Separable: x and y are drawn independently.
#include "glint/scene/scene_desc.h"

#include <vector>

namespace glint {

class PixelFilterSampler {
  public:
    PixelFilterSampler(PixelFilter filter, double radius);
    // Maps a uniform u in [0, 1) to an offset from the pixel centre in (−radius, radius).
    double offset(double u) const;

  private:
    PixelFilter m_filter;
    double m_radius;
    std::vector<double> m_inverse_cdf; // gaussian: the inverse CDF at k/(n−1), interpolated
};

} // namespace glint
