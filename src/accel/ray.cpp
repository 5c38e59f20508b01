#include "glint/accel/ray.h"

#include <cmath>

namespace glint {

Vec3f offset_ray_origin(const Hit& hit, const Vec3f& direction) {
    const Vec3f& n = hit.geometric_normal;
    const float side = n.dot(direction) >= 0.0f ? 1.0f : -1.0f;
    const float offset = side * hit.position_error;
    Vec3f origin = hit.position + n * offset;
    // Round each moved component one more ulp away from the surface so the rounding of the
    // addition above cannot bring the origin back inside the error box (pbrt-v4 ray.h).
    for (int i = 0; i < 3; ++i) {
        if (n[i] * offset > 0.0f)
            origin[i] = std::nextafter(origin[i], std::numeric_limits<float>::infinity());
        else if (n[i] * offset < 0.0f)
            origin[i] = std::nextafter(origin[i], -std::numeric_limits<float>::infinity());
    }
    return origin;
}

Vec3f shading_normal_facing(const Hit& hit, const Vec3f& direction) {
    const float side = hit.geometric_normal.dot(direction) > 0.0f ? -1.0f : 1.0f;
    const Vec3f n = hit.shading_normal;
    return n.dot(hit.geometric_normal) * side < 0.0f ? -n : n;
}

bool is_valid_ray(const Ray& ray) {
    constexpr float k_embree_limit = 1.844e18f;
    if (!is_finite(ray.origin) || !is_finite(ray.direction)) return false;
    for (int i = 0; i < 3; ++i)
        if (std::fabs(ray.origin[i]) >= k_embree_limit) return false;
    if (ray.direction.x == 0.0f && ray.direction.y == 0.0f && ray.direction.z == 0.0f) return false;
    if (std::isnan(ray.tnear) || std::isnan(ray.tfar)) return false;
    return ray.tnear >= 0.0f && ray.tnear <= ray.tfar;
}

} // namespace glint
