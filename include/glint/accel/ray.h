#pragma once
// Rays and hit records in render space (world space minus the render origin, see
// render_space.h). Directions need not be unit length.
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/core/visibility.h"

#include <cstdint>
#include <limits>

namespace glint {

constexpr std::uint32_t k_invalid_id = std::numeric_limits<std::uint32_t>::max();

// Identifies one primitive: which geometry, which primitive in it, under which instance, and
// for a CSG primitive which of its solids (its leaf index; 0 for every other primitive).
struct PrimitiveRef {
    std::uint32_t geom = k_invalid_id;
    std::uint32_t prim = k_invalid_id;
    std::uint32_t inst = k_invalid_id;
    std::uint32_t part = 0;
    bool valid() const { return geom != k_invalid_id; }
    friend bool operator==(const PrimitiveRef&, const PrimitiveRef&) = default;
};

// Which surfaces a query sees. Shadow rays in scenes with glass ask first whether anything
// opaque blocks the light (one any-hit query), and only if not walk the transmitting surfaces
// in between, so the common case costs one occlusion test, as in an all-opaque scene.
enum class SurfaceFilter : std::uint8_t { all, opaque, transmissive };

// How a ray changes from one pixel to the next (Igehy, "Tracing Ray Differentials", SIGGRAPH
// 1999, §3): the derivatives of its origin and of its unit direction with respect to the image
// x and y (pixels, scaled per sample count: docs/speed-accuracy.md "Filtered textures").
struct RayDifferential {
    Vec3d dodx, dody; // of the origin
    Vec3d dddx, dddy; // of the unit direction
};

struct Ray {
    Vec3f origin;
    Vec3f direction;
    float tnear = 0.0f;
    float tfar = std::numeric_limits<float>::infinity();
    // The primitive the ray leaves from; analytic shapes use it to reject their own surface
    // exactly instead of relying on an epsilon (numerics.md §0 item 3).
    PrimitiveRef origin_primitive;
    SurfaceFilter surfaces = SurfaceFilter::all;
    RayClass ray_class = RayClass::camera;
    // The same ray in double precision, when its maker has it (camera rays, mirror and refracted
    // rays): Embree traces the float ray, and a hit on an analytic shape is then recomputed from
    // this one, so hit points follow the exact ray as POV-Ray's do (pattern edges far away or
    // seen through refraction land on the same side).
    bool has_precise = false;
    Vec3d precise_origin, precise_direction;
    // The ray's differentials, when the scene has a texture that filters (camera, mirror and
    // refracted rays; never shadow rays). Owned by the ray's maker, alive while it is traced.
    const RayDifferential* differential = nullptr;
};

struct Hit {
    float t = std::numeric_limits<float>::infinity();
    Vec3f position;         // on the surface, computed from the primitive, not from o + t·d
    Vec3f geometric_normal; // unit length, outward as the shape defines it
    // Unit normal for shading: the mesh's per-vertex normals interpolated by the barycentrics
    // (Phong shading), else the geometric normal. It may point to either side of the surface;
    // shade with shading_normal_facing(). Offsets and inside/outside use the geometric normal.
    Vec3f shading_normal;
    float position_error = 0; // absolute bound on |position - exact surface point| per axis
    std::uint32_t material = 0;
    // Surface parameterisation: spheres (longitude, colatitude)/(2π, π) in object space, planes
    // and polygons their in-plane coordinates, meshes their per-vertex uvs interpolated by the
    // barycentrics, or the triangle's barycentrics when they have none.
    float u = 0.0f, v = 0.0f;
    // The surface's ∂p/∂u and ∂p/∂v in render space, when its material filters textures
    // (planes, spheres, meshes; zero for other shapes, whose textures are then point-sampled).
    Vec3f dpdu = Vec3f(0.0f), dpdv = Vec3f(0.0f);
    // Meshes with per-vertex colours: them interpolated by the barycentrics; else white.
    Color vertex_color{1.0f};
    // `position` before rounding to float: textures evaluate patterns here, so a pattern edge
    // falls where the double-precision surface says (as in POV-Ray), not a float ulp away.
    Vec3d precise_position;
    PrimitiveRef primitive;
    // Which object was hit: one analytic shape, or a whole mesh (all its triangles), under one
    // instance.
    std::uint64_t object = 0;
    // The geometric normal points out of the solid (spheres; planes, whose inside is the −n
    // half-space). Triangle winding carries no such meaning, so for meshes media are entered
    // and left by parity per object, as POV-Ray's interior list does.
    bool oriented = true;
    bool valid() const { return primitive.valid(); }
};

// Returns the origin for a ray leaving `hit` in `direction`: the hit point pushed along the
// geometric normal, to the side the ray goes, by its error bound (pbrt-v4 OffsetRayOrigin).
Vec3f offset_ray_origin(const Hit& hit, const Vec3f& direction);

// A secondary ray leaving `hit` along `direction`: for Embree, the float ray from the origin
// offset by the hit's error bound; for analytic re-intersection, the exact double form.
Ray leaving_ray(const Hit& hit, const Vec3d& direction);

// The shading normal turned to the side of the surface `direction` arrives from: the side the
// geometric normal faces the incoming ray on (pbrt-v4 §3.8.3 FaceForward, applied to the shading
// normal so lighting never comes from inside the surface).
Vec3f shading_normal_facing(const Hit& hit, const Vec3f& direction);

// A ray is valid for Embree when every field is finite, the direction is non-zero, the origin is
// below Embree's 1.844e18 limit and 0 <= tnear <= tfar (numerics.md §0 item 6: Debian's Embree
// aborts the process otherwise).
bool is_valid_ray(const Ray& ray);

} // namespace glint
