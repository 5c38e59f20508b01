#pragma once
// Fog: POV-Ray's `fog` (reference manual §3.4.3.3), a colour blended into every ray by the
// distance it travels outside objects. Constant fog keeps exp(−d/D) of the light from depth d;
// ground fog has density 1 up to `offset` along `up` and 1/(1 + ((h − offset)/altitude)²) above,
// integrated over the heights the ray crosses. (The manual writes the density as
// "1/(1 + (y − Fog_Offset)/Fog_Alt)^2" and says it is 25 % at offset + altitude; POV-Ray 3.7
// renders 50 % there: measured optical depths of rays at heights 0.5, 1 and 2 above the offset,
// level and rising, fit 1/(1 + u²) to 0.1 %, and the 25 % reading is off by a factor of 2.) The fog
// colour's transmit is the least fraction kept and its filter tints what is kept:
//     kept' = max(kept, transmit)
//     colour = kept'·C·(1 − filter + filter·F) + (1 − kept')·F
// (the manual describes both roles in words; the formula is measured: POV-Ray 3.7 renders of
// an emitting plane at depth 5 in fog of distance 4 with filter 0/0.5 and transmit 0/0.3 match
// it to its half-float output, as does the background, which lies at infinite depth).
#include "glint/core/color.h"
#include "glint/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

struct Fog {
    double distance = 1.0; // D > 0
    Color color{0.0f};     // F
    float filter = 0.0f, transmit = 0.0f;
    bool ground = false;
    double offset = 0.0, altitude = 1.0; // ground fog; altitude > 0
    Vec3d up{0.0, 1.0, 0.0};             // ground fog: unit

    // The fraction of light kept over `length` along the unit `direction` from the world point
    // `origin` (length may be +∞: a ray that leaves the scene).
    double kept(const Vec3d& origin, const Vec3d& direction, double length) const {
        if (!ground) return std::isinf(length) ? 0.0 : std::exp(-length / distance);
        const double h0 = origin.dot(up), rise = direction.dot(up);
        double depth; // ∫ density ds along the ray
        if (std::fabs(rise) < 1e-12) {
            depth = density(h0) * length; // level: the density stays (+∞ for a miss)
        } else {
            const double h1 = std::isinf(length) ? std::copysign(length, rise) : h0 + rise * length;
            depth = (height_integral(h1) - height_integral(h0)) / rise;
        }
        return std::isinf(depth) ? 0.0 : std::exp(-depth / distance);
    }

    // Light `c` from `kept` of the way, seen through the fog.
    Color apply(const Color& c, double kept) const {
        const float k = std::max(static_cast<float>(kept), transmit);
        return c * (Color(1.0f - filter) + color * filter) * k + color * (1.0f - k);
    }

  private:
    double density(double h) const {
        if (h <= offset) return 1.0;
        const double u = (h - offset) / altitude;
        return 1.0 / (1.0 + u * u);
    }
    // G(h) = ∫ density dh: h up to the offset, then offset + altitude·atan((h − o)/a), which
    // tends to offset + altitude·π/2 (an upward ray leaves the fog with a finite depth).
    double height_integral(double h) const {
        if (h <= offset) return h; // −∞ for a ray going down for ever
        return offset + altitude * std::atan((h - offset) / altitude); // atan(∞) = π/2
    }
};

} // namespace glint
