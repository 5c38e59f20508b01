#include "solid_geometry.h"

#include "intersect_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::accel {

namespace {

constexpr double k_float_epsilon = 1.0 / 8388608.0; // 2^-23, one float ulp at 1

void bounds_callback(const RTCBoundsFunctionArguments* args) {
    const auto* records = static_cast<const SolidRecord*>(args->geometryUserPtr);
    Vec3d lo, hi;
    solid_bounds(records[args->primID].shape, lo, hi);
    // Rounded to float the box must still contain the double-precision solid: pad by a few
    // ulps of its largest coordinate, as the sphere bounds do, then round outward.
    const double pad =
        4.0 * k_float_epsilon * std::max(max_abs_component(lo), max_abs_component(hi));
    float flo[3], fhi[3];
    for (int k = 0; k < 3; ++k) {
        flo[k] = std::nextafter(static_cast<float>(lo[k] - pad), -INFINITY);
        fhi[k] = std::nextafter(static_cast<float>(hi[k] + pad), INFINITY);
    }
    *args->bounds_o = RTCBounds{flo[0], flo[1], flo[2], 0.0f, fhi[0], fhi[1], fhi[2], 0.0f};
}

template <bool occlusion>
void hit_callback(const int* valid, void* user, RTCIntersectContext* context, unsigned geom_id,
                  unsigned prim_id, RTCRayN* rays, RTCHitN* hits, unsigned n) {
    const auto& record = static_cast<const SolidRecord*>(user)[prim_id];
    if (filtered_out(context, record.transmissive, record.visibility)) return;
    const bool from_surface = is_origin_primitive(context, geom_id, prim_id);
    for (unsigned i = 0; i < n; ++i) {
        if (!valid[i]) continue;
        Vec3d o, d;
        callback_ray(context, rays, n, i, o, d);
        float& tfar = RTCRayN_tfar(rays, n, i);
        double tnear = RTCRayN_tnear(rays, n, i);
        if (from_surface) tnear = solid_surface_tnear(tnear, o, d);
        // Embree's tnear is inclusive; (tnear, tfar] differs from it only at t = tnear exactly.
        const FirstCrossing hit = solid_first_crossing(
            record.shape, o, d, std::nextafter(tnear, -INFINITY),
            occlusion ? double(tfar) : search_limit(context, n, tfar), from_surface);
        if (!hit.found) continue;
        if constexpr (occlusion) {
            if (passes_through(context, record.transmissive)) continue;
            tfar = -std::numeric_limits<float>::infinity();
        } else {
            if (!take_nearer(context, n, hit.at.t, tfar)) continue;
            write_hit(hits, n, i, hit.at.normal, 0.0f, 0.0f, prim_id, geom_id, context);
        }
    }
}

void intersect_callback(const RTCIntersectFunctionNArguments* args) {
    hit_callback<false>(args->valid, args->geometryUserPtr, args->context, args->geomID,
                        args->primID, RTCRayHitN_RayN(args->rayhit, args->N),
                        RTCRayHitN_HitN(args->rayhit, args->N), args->N);
}

void occluded_callback(const RTCOccludedFunctionNArguments* args) {
    hit_callback<true>(args->valid, args->geometryUserPtr, args->context, args->geomID,
                       args->primID, args->ray, nullptr, args->N);
}

} // namespace

double solid_surface_tnear(double tnear, const Vec3d& o, const Vec3d& d) {
    return std::max(tnear, 8.0 * k_float_epsilon * max_abs_component(o) / d.length());
}

void attach_solids(RTCDevice device, RTCScene scene, const std::vector<SolidRecord>& solids,
                   unsigned geom_id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(solids.size()));
    rtcSetGeometryUserData(geometry, const_cast<SolidRecord*>(solids.data()));
    rtcSetGeometryBoundsFunction(geometry, bounds_callback, nullptr);
    rtcSetGeometryIntersectFunction(geometry, intersect_callback);
    rtcSetGeometryOccludedFunction(geometry, occluded_callback);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, geom_id);
    rtcReleaseGeometry(geometry);
}

} // namespace glint::accel
