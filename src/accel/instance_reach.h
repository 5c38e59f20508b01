#pragma once
// Which instances a ray may enter without Embree asserting (issue 17 numerics): Embree moves a
// ray into an instance's space with the instance's float inverse and asserts that the origin
// there stays within ±1.844e18 (FLT_LARGE; numerics.md §0 item 6), aborting the process
// otherwise. A camera ray's reach is checked at validation (validate.cpp,
// check_instance_reach); a secondary or shadow ray can start anywhere, e.g. on a mirror 1e9
// away from an instance scaled by 1e-9. Such a ray does not enter that instance: it starts more
// than 1e18 of the instance's own units away, where one float ulp of its origin is 1.1e11 of
// them, so it could not resolve the instance anyway (docs/scene-format.md, "Transform
// operations").
//
// Instances that some valid ray (origin below 1.844e18 in render space) could push past the
// limit are sorted into 25 classes by the render-space distance R at which that can start;
// each class has its own bit of the Embree instance mask (bits 7–31; bits 0–5 are the ray
// classes of intersect_context.h). A ray carries the bits of the classes it can safely enter.
#include "glint/core/math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glint::accel {

class InstanceReach {
  public:
    static constexpr unsigned k_first_bit = 7;
    static constexpr int k_classes = 25;
    static constexpr unsigned k_all = ~0u << k_first_bit; // every class bit

    // The Embree mask for an instance with this render-to-object matrix (row vectors): all
    // bits when no ray can trip it, else its class bit. Notes the class's smallest R.
    unsigned add(const Mat4d& to_object) {
        // |o_obj|∞ ≤ ‖M⁻¹‖∞·|o|∞ + |t|∞ (row vectors: component j sums column j over rows),
        // so every ray with |o|∞ < R = (L − |t|∞)/‖M⁻¹‖∞ stays below L; L = 1e18 leaves a
        // margin for the float inverse and float arithmetic to reach 1.844e18.
        constexpr double limit = 1e18;
        double norm = 0.0, shift = 0.0;
        for (int j = 0; j < 3; ++j) {
            norm = std::max(norm, std::fabs(to_object[0][j]) + std::fabs(to_object[1][j]) +
                                      std::fabs(to_object[2][j]));
            shift = std::max(shift, std::fabs(to_object[3][j]));
        }
        const double reach = norm > 0.0 ? (limit - shift) / norm : limit;
        if (reach >= 1.9e18) return 0xFFFFFFFFu; // beyond every valid origin (1.844e18)
        // Class by the exponent of R: class k holds R below 2^(38 + k) (class 0 everything
        // below 2^38 = 2.7e11, class 24 up to 2^62).
        int k = 0;
        while (k < k_classes - 1 && reach >= std::ldexp(1.0, 38 + k)) ++k;
        m_reach[k] = std::min(m_reach[k], std::max(reach, 0.0));
        m_any = true;
        return 1u << (k_first_bit + k);
    }

    // The class bits a ray starting at `origin` (render space) may enter.
    unsigned bits(float x, float y, float z) const {
        if (!m_any) return k_all;
        const double o = std::max({std::fabs(x), std::fabs(y), std::fabs(z)});
        unsigned out = 0;
        for (int k = 0; k < k_classes; ++k)
            if (o < m_reach[k]) out |= 1u << (k_first_bit + k);
        return out;
    }

  private:
    std::array<double, k_classes> m_reach = filled();
    bool m_any = false;

    static std::array<double, k_classes> filled() {
        std::array<double, k_classes> a;
        a.fill(std::numeric_limits<double>::infinity());
        return a;
    }
};

} // namespace glint::accel
