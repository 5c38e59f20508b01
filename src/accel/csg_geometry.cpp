#include "csg_geometry.h"

#include "intersect_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::accel {

namespace {

constexpr double k_float_epsilon = 1.0 / 16777216.0; // 2^-24
// Unbounded CSG (an inverse, a plane's half-space): as far as planes reach (user_geometry.cpp).
constexpr double k_extent = 4e15;

void bounds_callback(const RTCBoundsFunctionArguments* args) {
    const auto* records = static_cast<const CsgRecord*>(args->geometryUserPtr);
    Vec3d lo, hi;
    records[args->primID].tree.bounds(lo, hi);
    float out[6];
    for (int i = 0; i < 3; ++i) {
        double a = std::clamp(lo[i], -k_extent, k_extent);
        double b = std::clamp(hi[i], -k_extent, k_extent);
        if (a > b) a = b = 0.0; // an empty intersection: nothing to hit, a point box
        // Pad by a few float ulps so the double-precision test is never culled by the rounding
        // of the box to float (as the spheres' bounds).
        const double pad = 4.0 * k_float_epsilon * std::max(std::fabs(a), std::fabs(b)) + 1e-30;
        out[i] = static_cast<float>(a - pad);
        out[3 + i] = static_cast<float>(b + pad);
    }
    *args->bounds_o = RTCBounds{out[0], out[1], out[2], 0.0f, out[3], out[4], out[5], 0.0f};
}

template <bool occlusion>
void hit_callback(const int* valid, void* user, RTCIntersectContext* context, unsigned geom_id,
                  unsigned prim_id, RTCRayN* rays, RTCHitN* hits, unsigned n) {
    const auto* records = static_cast<const CsgRecord*>(user);
    const CsgRecord& record = records[prim_id];
    if (filtered_out(context, record.transmissive, record.visibility)) return;
    const bool from_surface = is_origin_primitive(context, geom_id, prim_id);
    const std::uint32_t origin_leaf =
        from_surface ? reinterpret_cast<const IntersectContext*>(context)->skip_part : k_no_leaf;
    for (unsigned i = 0; i < n; ++i) {
        if (!valid[i]) continue;
        Vec3d o, d;
        callback_ray(context, rays, n, i, o, d);
        float& tfar = RTCRayN_tfar(rays, n, i);
        const double limit = occlusion ? double(tfar) : search_limit(context, n, tfar);
        const auto hit = record.tree.intersect(o, d, RTCRayN_tnear(rays, n, i), limit, origin_leaf,
                                               from_surface ? csg_origin_error(o) : 0.0);
        if (!hit) continue;
        if constexpr (occlusion) {
            if (passes_through(context, record.transmissive)) continue;
            tfar = -std::numeric_limits<float>::infinity();
        } else {
            if (!take_nearer(context, n, hit->t, tfar)) continue;
            // u carries the leaf, exact in a float below 2^24 (a tree holds far fewer).
            write_hit(hits, n, i, hit->normal, static_cast<float>(hit->leaf), 0.0f, prim_id,
                      geom_id, context);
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

double csg_origin_error(const Vec3d& origin) {
    return 256.0 * k_float_epsilon * max_abs_component(origin);
}

void attach_csgs(RTCDevice device, RTCScene scene, const std::vector<CsgRecord>& csgs,
                 unsigned geom_id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(csgs.size()));
    rtcSetGeometryUserData(geometry, const_cast<CsgRecord*>(csgs.data()));
    rtcSetGeometryBoundsFunction(geometry, bounds_callback, nullptr);
    rtcSetGeometryIntersectFunction(geometry, intersect_callback);
    rtcSetGeometryOccludedFunction(geometry, occluded_callback);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, geom_id);
    rtcReleaseGeometry(geometry);
}

} // namespace glint::accel
