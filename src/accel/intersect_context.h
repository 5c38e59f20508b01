#pragma once
// The Embree intersect context extended with the primitive a ray leaves from, which the user
// geometry callbacks use to reject self-hits exactly (Embree's documented way to pass per-ray
// data to callbacks: embed RTCIntersectContext as the first member).
#include "glint/accel/ray.h"

#include <embree3/rtcore.h>

#include <algorithm>

namespace glint::accel {

struct IntersectContext {
    RTCIntersectContext base; // must stay first
    unsigned skip_geom;
    unsigned skip_prim;
    unsigned skip_inst;
    unsigned skip_part; // the CSG leaf of the origin primitive (PrimitiveRef::part)
    SurfaceFilter surfaces;
    std::uint8_t sight; // visibility_bit of the ray's class: objects without it are not hit
    // Occlusion probes (occluded_by_opaque): transmitting surfaces do not occlude; meeting one
    // is noted.
    bool pass_transmissive;
    bool met_transmissive;
    // The query's double-precision ray, for rays that start at no surface (camera rays): the
    // callbacks then decide hits along it rather than along its float rounding, so which of two
    // surfaces an edge-aimed ray meets does not depend on the rounding of its direction
    // (numerics.md §1 on double-precision intersection; docs/extremes.md, "Rays aimed exactly
    // at an edge").
    const Ray* exact;
    // The last analytic hit a callback accepted for a single ray: its double distance, and the
    // float one it gave Embree.
    double best_t;
    float best_tf;
};

// In an occlusion probe, a hit on a transmitting surface is noted and ignored.
inline bool passes_through(RTCIntersectContext* context, bool transmissive) {
    auto* ctx = reinterpret_cast<IntersectContext*>(context);
    if (!transmissive || !ctx->pass_transmissive) return false;
    ctx->met_transmissive = true;
    return true;
}

// Geometry masks of Embree triangle meshes (user geometry filters in its callbacks instead):
// two bits per ray class, one for opaque and one for transmitting surfaces, so one mask test
// applies both the surface filter and the object's visibility.
inline constexpr unsigned class_mask(RayClass c, bool transmissive) {
    return 1u << (2u * static_cast<unsigned>(c) + (transmissive ? 1u : 0u));
}

inline unsigned ray_mask(SurfaceFilter f, RayClass c) {
    return f == SurfaceFilter::opaque         ? class_mask(c, false)
           : f == SurfaceFilter::transmissive ? class_mask(c, true)
                                              : class_mask(c, false) | class_mask(c, true);
}

inline unsigned mesh_mask(bool transmissive, std::uint8_t visibility) {
    unsigned mask = 0;
    for (RayClass c : {RayClass::camera, RayClass::reflection, RayClass::shadow})
        if (visibility & visibility_bit(c)) mask |= class_mask(c, transmissive);
    return mask;
}

// True when the ray's filter hides a surface of this kind, or the object hides from the ray's
// class.
inline bool filtered_out(const RTCIntersectContext* context, bool transmissive,
                         std::uint8_t visibility) {
    const auto* ctx = reinterpret_cast<const IntersectContext*>(context);
    if (!(visibility & ctx->sight)) return true;
    const SurfaceFilter f = ctx->surfaces;
    return f != SurfaceFilter::all && (f == SurfaceFilter::transmissive) != transmissive;
}

inline bool is_origin_primitive(const RTCIntersectContext* context, unsigned geom, unsigned prim) {
    const auto* ctx = reinterpret_cast<const IntersectContext*>(context);
    return ctx->skip_geom == geom && ctx->skip_prim == prim && ctx->skip_inst == context->instID[0];
}

// Ray i of a packet of n, in double: the user geometry callbacks intersect in double.
inline Vec3d ray_origin(RTCRayN* rays, unsigned n, unsigned i) {
    return Vec3d(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i));
}
inline Vec3d ray_direction(RTCRayN* rays, unsigned n, unsigned i) {
    return Vec3d(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i));
}

// Ray i as the callbacks intersect it: the exact ray when the query carries one and Embree hands
// it over untransformed (a single ray, not inside an instance), else Embree's float ray in double.
inline void callback_ray(const RTCIntersectContext* context, RTCRayN* rays, unsigned n, unsigned i,
                         Vec3d& o, Vec3d& d) {
    const Ray* exact = reinterpret_cast<const IntersectContext*>(context)->exact;
    if (exact && n == 1 && context->instID[0] == RTC_INVALID_GEOMETRY_ID) {
        o = exact->precise_origin;
        d = exact->precise_direction;
        return;
    }
    o = ray_origin(rays, n, i);
    d = ray_direction(rays, n, i);
}

// How far a closest-hit callback looks, in double: up to the double distance of the analytic hit
// that set tfar when one did (its float may have rounded below it, which would hide a surface
// in front of it at the same float distance), else up to tfar.
inline double search_limit(const RTCIntersectContext* context, unsigned n, float tfar) {
    const auto* ctx = reinterpret_cast<const IntersectContext*>(context);
    if (n == 1 && ctx->best_tf == tfar) return std::max(ctx->best_t, double(tfar));
    return tfar;
}

// Whether a closest-hit callback takes a hit at double distance t, and if so lowers tfar to it.
// Hits reach Embree as float distances, so two surfaces closer than a float ulp of t (7.6e-6 at
// t = 100) tie there; a tie with the analytic hit accepted last is settled by the double
// distances, so the nearer surface is kept whatever order Embree visits them in (issue 17;
// docs/extremes.md, "Nearly coincident surfaces"). Packets (n > 1) keep the float rule.
inline bool take_nearer(RTCIntersectContext* context, unsigned n, double t, float& tfar) {
    const float tf = static_cast<float>(t);
    if (!(tf <= tfar)) return false;
    auto* ctx = reinterpret_cast<IntersectContext*>(context);
    if (n == 1) {
        if (tf == tfar && ctx->best_tf == tfar && !(t < ctx->best_t)) return false;
        ctx->best_t = t;
        ctx->best_tf = tf;
    }
    tfar = tf;
    return true;
}

// Records a user-geometry hit for ray i: its geometric normal, the (u, v) the geometry passes
// on to the hit record, and which primitive under which instance.
inline void write_hit(RTCHitN* hits, unsigned n, unsigned i, const Vec3d& normal, float u, float v,
                      unsigned prim_id, unsigned geom_id, const RTCIntersectContext* context) {
    RTCHitN_Ng_x(hits, n, i) = static_cast<float>(normal.x);
    RTCHitN_Ng_y(hits, n, i) = static_cast<float>(normal.y);
    RTCHitN_Ng_z(hits, n, i) = static_cast<float>(normal.z);
    RTCHitN_u(hits, n, i) = u;
    RTCHitN_v(hits, n, i) = v;
    RTCHitN_primID(hits, n, i) = prim_id;
    RTCHitN_geomID(hits, n, i) = geom_id;
    RTCHitN_instID(hits, n, i, 0) = context->instID[0];
}

} // namespace glint::accel
