#include "glint/accel/ray.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glint {

namespace {

// pbrt-v4 NextFloatUp/NextFloatDown (util/float.h): the neighbouring float by stepping the bit
// pattern, as std::nextafter does but without its library call (it ran for every secondary
// and shadow ray). Infinities stay; ±0 (and, under DAZ, a denormal, which compares equal to 0)
// steps to the smallest denormal of the direction of the step. Written with one comparison per
// case (issue 15): the same results as the earlier isinf/-0 form, NaN included (it steps the
// bits down, as before).
inline float next_float_up(float v) {
    if (v == std::numeric_limits<float>::infinity()) return v;
    if (v == 0.0f) return std::bit_cast<float>(std::uint32_t(1));
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v > 0.0f ? bits + 1 : bits - 1);
}

inline float next_float_down(float v) {
    if (v == -std::numeric_limits<float>::infinity()) return v;
    if (v == 0.0f) return std::bit_cast<float>(std::uint32_t(0x80000001u));
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v > 0.0f ? bits - 1 : bits + 1);
}

} // namespace

Vec3f offset_ray_origin(const Hit& hit, const Vec3f& direction) {
    const Vec3f& n = hit.geometric_normal;
    const float offset =
        n.dot(direction) >= 0.0f ? hit.position_error : -hit.position_error; // ±1 · error
    // Round each moved component one more ulp away from the surface so the rounding of the
    // addition cannot bring the origin back inside the error box (pbrt-v4 ray.h).
    Vec3f origin;
    for (int i = 0; i < 3; ++i) {
        const float step = n[i] * offset;
        const float moved = hit.position[i] + step;
        origin[i] = step > 0.0f   ? next_float_up(moved)
                    : step < 0.0f ? next_float_down(moved)
                                  : moved;
    }
    return origin;
}

Vec3f shading_normal_facing(const Hit& hit, const Vec3f& direction) {
    const float side = hit.geometric_normal.dot(direction) > 0.0f ? -1.0f : 1.0f;
    const Vec3f n = hit.shading_normal;
    return n.dot(hit.geometric_normal) * side < 0.0f ? -n : n;
}

Ray leaving_ray(const Hit& hit, const Vec3d& direction) {
    Ray r;
    r.direction = to_float(direction);
    r.origin = offset_ray_origin(hit, r.direction);
    r.has_precise = true;
    r.precise_origin = hit.precise_position;
    r.precise_direction = direction;
    r.origin_primitive = hit.primitive;
    return r;
}

bool is_valid_ray(const Ray& ray) {
    // Run for every query, without branches. On the bit patterns with the sign cleared, the
    // order of non-negative floats is the order of the integers, and NaN and ±Inf lie at and
    // above 0x7f800000, so |x| < limit is one integer comparison that includes the finiteness
    // test; a maximum over the three components needs one comparison in all. tnear <= tfar is
    // false when either is NaN. The direction's non-zero test stays a float comparison, so a
    // denormal direction under DAZ (render threads) counts as zero, as Embree sees it.
    constexpr std::uint32_t k_embree_limit = std::bit_cast<std::uint32_t>(1.844e18f);
    constexpr std::uint32_t k_inf = 0x7f800000u;
    const auto magnitude = [](float v) { return std::bit_cast<std::uint32_t>(v) & 0x7fffffffu; };
    const Vec3f& o = ray.origin;
    const Vec3f& d = ray.direction;
    const std::uint32_t o_max = std::max(magnitude(o.x), std::max(magnitude(o.y), magnitude(o.z)));
    const std::uint32_t d_max = std::max(magnitude(d.x), std::max(magnitude(d.y), magnitude(d.z)));
    const bool direction_ok = (d_max < k_inf) & ((d.x != 0.0f) | (d.y != 0.0f) | (d.z != 0.0f));
    return (o_max < k_embree_limit) & direction_ok & (ray.tnear >= 0.0f) & (ray.tnear <= ray.tfar);
}

} // namespace glint
