#pragma once
// The scene-linear float image a render produces; outputs are derived from it.
#include "glint/core/color.h"

#include <vector>

namespace glint {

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
