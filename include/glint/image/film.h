#pragma once
// The scene-linear float image a render produces; outputs are derived from it.
#include "glint/core/color.h"

#include <string>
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

// An image carried along with the colour: one AOV (docs/aovs.md), as the EXR channels it is
// written as ("Z"; "N.X", "N.Y", "N.Z"; ...).
struct FilmLayer {
    std::vector<std::string> channels;
    std::vector<float> data; // row 0 at the top, channels.size() floats per pixel

    float* at(int width, int x, int y) {
        return &data[(static_cast<std::size_t>(y) * width + x) * channels.size()];
    }
    const float* at(int width, int x, int y) const {
        return &data[(static_cast<std::size_t>(y) * width + x) * channels.size()];
    }
};

struct Film {
    int width = 0;
    int height = 0;
    std::vector<float> rgb; // row 0 at the top, 3 floats per pixel
    // Coverage (docs/aovs.md "A"), one float per pixel; empty for images that have none
    // (difference maps, files read without an A channel).
    std::vector<float> alpha;
    std::vector<FilmLayer> layers; // AOVs, in the order they are written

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
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    // A film of this size with the same channels (alpha, layers), all 0.
    Film like() const {
        Film f(width, height);
        f.rgb.resize(rgb.size(), 0.0f);
        f.alpha.assign(alpha.size(), 0.0f);
        for (const FilmLayer& l : layers)
            f.layers.push_back(FilmLayer{l.channels, std::vector<float>(l.data.size(), 0.0f)});
        return f;
    }
    // Copies pixel (x, y) of every channel from `from`, a film of the same size and channels.
    void copy_pixel(const Film& from, int x, int y) {
        set_pixel(x, y, from.pixel(x, y));
        if (!alpha.empty() && alpha.size() == from.alpha.size())
            alpha[index(x, y)] = from.alpha[index(x, y)];
        for (std::size_t i = 0; i < layers.size() && i < from.layers.size(); ++i) {
            const std::size_t n = layers[i].channels.size();
            if (from.layers[i].channels.size() != n) continue;
            const float* src = from.layers[i].at(width, x, y);
            float* dst = layers[i].at(width, x, y);
            for (std::size_t c = 0; c < n; ++c) dst[c] = src[c];
        }
    }
};

} // namespace glint
