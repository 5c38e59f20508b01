#pragma once
// The scene-linear float image a render produces; outputs are derived from it.
#include "glint/core/color.h"

#include <vector>

namespace glint {

// Pixels [x0, x1) × [y0, y1), row 0 at the top. An empty region means the whole image.
struct Region {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    friend bool operator==(const Region&, const Region&) = default;
};

struct Film {
    int width = 0;
    int height = 0;
    std::vector<float> rgb; // row 0 at the top, 3 floats per pixel

    Film() = default;
    Film(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f) {}

    Color pixel(int x, int y) const {
        const float* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
        return {p[0], p[1], p[2]};
    }
    void set_pixel(int x, int y, const Color& c) {
        float* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
    }
};

} // namespace glint
