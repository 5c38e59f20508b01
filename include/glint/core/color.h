#pragma once
// Scene-linear colour, three bands (linear Rec.709 primaries unless the OCIO config says
// otherwise). A named type so that a spectral mode can change the band count in one place.
#include <algorithm>
#include <cmath>

namespace glint {

struct Color {
    static constexpr int k_bands = 3;
    float band[k_bands] = {0.0f, 0.0f, 0.0f};

    constexpr Color() = default;
    constexpr explicit Color(float v) : band{v, v, v} {}
    constexpr Color(float r, float g, float b) : band{r, g, b} {}

    float& operator[](int i) { return band[i]; }
    float operator[](int i) const { return band[i]; }

    Color& operator+=(const Color& o) {
        for (int i = 0; i < k_bands; ++i) band[i] += o.band[i];
        return *this;
    }
    Color& operator*=(float s) {
        for (float& b : band) b *= s;
        return *this;
    }
    friend Color operator+(Color a, const Color& b) { return a += b; }
    friend Color operator*(Color a, float s) { return a *= s; }
    friend Color operator*(float s, Color a) { return a *= s; }
    friend Color operator*(const Color& a, const Color& b) {
        Color r;
        for (int i = 0; i < k_bands; ++i) r.band[i] = a.band[i] * b.band[i];
        return r;
    }
    friend bool operator==(const Color& a, const Color& b) = default;

    float max_band() const { return std::max(band[0], std::max(band[1], band[2])); }
    // No light at all: every band exactly zero (a negative band is light taken away, e.g. a
    // POV-Ray negative light, and still counts).
    bool is_black() const { return band[0] == 0.0f && band[1] == 0.0f && band[2] == 0.0f; }
    bool is_finite() const {
        return std::isfinite(band[0]) && std::isfinite(band[1]) && std::isfinite(band[2]);
    }
};

} // namespace glint
