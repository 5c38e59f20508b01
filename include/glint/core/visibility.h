#pragma once
// Which rays see an object: the shared vocabulary of the scene description (a shape's
// `visibility`) and of the queries (a ray's class).
#include <cstdint>

namespace glint {

// What a ray is for, as objects may hide from each kind (POV-Ray's no_image, no_reflection and
// no_shadow, reference manual §3.4.5.5.6–8). A ray keeps its parent's class when it passes
// through a surface and becomes a reflection ray when it is reflected: measured with POV-Ray
// 3.7, a no_reflection object stays hidden behind a transparent box seen in a mirror, and a
// no_image one stays visible there (docs/scene-format.md "visibility").
enum class RayClass : std::uint8_t { camera, reflection, shadow };

// An object's visibility: the classes of rays that see it (bit 1 << RayClass).
inline constexpr std::uint8_t k_seen_by_camera = 1u, k_seen_in_reflections = 2u,
                              k_casts_shadows = 4u, k_seen_by_all = 7u;
inline constexpr std::uint8_t visibility_bit(RayClass c) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(c));
}

} // namespace glint
