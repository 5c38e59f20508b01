#include "user_geometry.h"

#include "glint/geometry/analytic.h"
#include "glint/geometry/analytic_kernels.h"
#include "intersect_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::accel {

namespace {

constexpr float k_float_epsilon = 1.0f / 8388608.0f; // 2^-23
// Plane bounds: "infinite" within the coordinate limit the validator enforces (1e15), which is
// far inside Embree's 1.844e18 limit on bounds.
constexpr float k_plane_extent = 4e15f;

struct SphereShape {
    using Record = SphereRecord;
    static double intersect(const Record& s, const Vec3d& o, const Vec3d& d, double tnear,
                            double tfar, bool from_surface) {
        return analytic::sphere(o, d, s.center, s.radius, tnear, tfar, from_surface,
                                s.graze_tolerance);
    }
    static float intersect_float(const Record& s, const Vec3f& o, const Vec3f& d, float tnear,
                                 float tfar, bool from_surface) {
        return intersect_sphere_float(o, d, to_float(s.center), static_cast<float>(s.radius), tnear,
                                      tfar, from_surface);
    }
    static Vec3d normal_at(const Record& s, const Vec3d& o, const Vec3d& d, double t) {
        return (o + d * t - s.center) / s.radius;
    }
    static RTCBounds bounds(const Record& s) {
        // Pad by a few float ulps of the largest coordinate: the box is rounded to float and
        // the double-precision test must never be culled by it.
        const double size = max_abs_component(s.center) + s.radius;
        const double pad = 4.0 * k_float_epsilon * size;
        const double r = s.radius + pad;
        return RTCBounds{static_cast<float>(s.center.x - r), static_cast<float>(s.center.y - r),
                         static_cast<float>(s.center.z - r), 0.0f,
                         static_cast<float>(s.center.x + r), static_cast<float>(s.center.y + r),
                         static_cast<float>(s.center.z + r), 0.0f};
    }
};

struct PlaneShape {
    using Record = PlaneRecord;
    static double intersect(const Record& p, const Vec3d& o, const Vec3d& d, double tnear,
                            double tfar, bool from_surface) {
        return analytic::plane(o, d, p.point, p.normal, tnear, tfar, from_surface);
    }
    static float intersect_float(const Record& p, const Vec3f& o, const Vec3f& d, float tnear,
                                 float tfar, bool from_surface) {
        return intersect_plane_float(o, d, to_float(p.point), to_float(p.normal), tnear, tfar,
                                     from_surface);
    }
    static Vec3d normal_at(const Record& p, const Vec3d&, const Vec3d&, double) { return p.normal; }
    static RTCBounds bounds(const Record& p) {
        float lo[3], hi[3];
        for (int i = 0; i < 3; ++i) {
            // An axis-aligned plane is flat along its normal axis; pad by float rounding.
            const bool flat = p.normal[(i + 1) % 3] == 0.0 && p.normal[(i + 2) % 3] == 0.0;
            const double pad = 4.0 * k_float_epsilon * std::fabs(p.point[i]) + 1e-30;
            lo[i] = flat ? static_cast<float>(p.point[i] - pad) : -k_plane_extent;
            hi[i] = flat ? static_cast<float>(p.point[i] + pad) : k_plane_extent;
        }
        return RTCBounds{lo[0], lo[1], lo[2], 0.0f, hi[0], hi[1], hi[2], 0.0f};
    }
};

template <class Shape> void bounds_callback(const RTCBoundsFunctionArguments* args) {
    const auto* records = static_cast<const typename Shape::Record*>(args->geometryUserPtr);
    *args->bounds_o = Shape::bounds(records[args->primID]);
}

// Ray i of the n in `rays` against one primitive. Inlined twice: for a single ray (n = 1, a
// constant, so the packet's strided addressing folds away: most queries are single rays, and the
// generic form cost about 70 instructions more per call, issue 15) and for packets.
template <class Shape, bool occlusion, bool single>
[[gnu::always_inline]] inline void
hit_one(const typename Shape::Record& record, RTCIntersectContext* context, unsigned geom_id,
        unsigned prim_id, RTCRayN* rays, RTCHitN* hits, unsigned n, unsigned i, bool from_surface) {
    Vec3d o, d;
    if constexpr (single) {
        o = ray_origin(rays, n, i);
        d = ray_direction(rays, n, i);
    } else {
        callback_ray(context, rays, n, i, o, d);
    }
    float& tfar = RTCRayN_tfar(rays, n, i);
    double tnear = RTCRayN_tnear(rays, n, i);
    if (from_surface) {
        // The origin is the float-rounded hit point, uncertain by a few ulps of its largest
        // coordinate. A chord shorter than that cannot be told from a ray leaving the
        // surface tangentially, so it is not a hit (numerics.md §7 case 8 at 1e4).
        tnear = std::max(tnear, 8.0 * k_float_epsilon * max_abs_component(o) / d.length());
    }
    double t;
    if constexpr (single)
        t = Shape::intersect_float(record, to_float(o), to_float(d), static_cast<float>(tnear),
                                   tfar, from_surface);
    else
        t = Shape::intersect(record, o, d, tnear,
                             occlusion ? double(tfar) : search_limit(context, n, tfar),
                             from_surface);
    if (!std::isfinite(t)) return;
    if constexpr (occlusion) {
        if (passes_through(context, record.transmissive)) return;
        tfar = -std::numeric_limits<float>::infinity();
    } else {
        if (!take_nearer(context, n, t, tfar)) return;
        const Vec3d ng = Shape::normal_at(record, o, d, t);
        write_hit(hits, n, i, ng, 0.0f, 0.0f, prim_id, geom_id, context);
    }
}

template <class Shape, bool occlusion, bool single>
void hit_callback(const int* valid, void* user, RTCIntersectContext* context, unsigned geom_id,
                  unsigned prim_id, RTCRayN* rays, RTCHitN* hits, unsigned n) {
    const auto* records = static_cast<const typename Shape::Record*>(user);
    const auto& record = records[prim_id];
    if (filtered_out(context, record.transmissive, record.visibility)) return;
    const bool from_surface = is_origin_primitive(context, geom_id, prim_id);
    if (n == 1) {
        if (valid[0])
            hit_one<Shape, occlusion, single>(record, context, geom_id, prim_id, rays, hits, 1u, 0u,
                                              from_surface);
        return;
    }
    for (unsigned i = 0; i < n; ++i)
        if (valid[i])
            hit_one<Shape, occlusion, single>(record, context, geom_id, prim_id, rays, hits, n, i,
                                              from_surface);
}

template <class Shape, bool single>
void intersect_callback(const RTCIntersectFunctionNArguments* args) {
    hit_callback<Shape, false, single>(
        args->valid, args->geometryUserPtr, args->context, args->geomID, args->primID,
        RTCRayHitN_RayN(args->rayhit, args->N), RTCRayHitN_HitN(args->rayhit, args->N), args->N);
}

template <class Shape, bool single>
void occluded_callback(const RTCOccludedFunctionNArguments* args) {
    hit_callback<Shape, true, single>(args->valid, args->geometryUserPtr, args->context,
                                      args->geomID, args->primID, args->ray, nullptr, args->N);
}

template <class Shape>
void attach(RTCDevice device, RTCScene scene, const std::vector<typename Shape::Record>& records,
            unsigned geom_id, bool single) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(records.size()));
    rtcSetGeometryUserData(geometry, const_cast<typename Shape::Record*>(records.data()));
    rtcSetGeometryBoundsFunction(geometry, bounds_callback<Shape>, nullptr);
    rtcSetGeometryIntersectFunction(geometry, single ? intersect_callback<Shape, true>
                                                     : intersect_callback<Shape, false>);
    rtcSetGeometryOccludedFunction(geometry, single ? occluded_callback<Shape, true>
                                                    : occluded_callback<Shape, false>);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, geom_id);
    rtcReleaseGeometry(geometry);
}

} // namespace

void attach_spheres(RTCDevice device, RTCScene scene, const std::vector<SphereRecord>& spheres,
                    unsigned geom_id, bool single_precision) {
    attach<SphereShape>(device, scene, spheres, geom_id, single_precision);
}

void attach_planes(RTCDevice device, RTCScene scene, const std::vector<PlaneRecord>& planes,
                   unsigned geom_id, bool single_precision) {
    attach<PlaneShape>(device, scene, planes, geom_id, single_precision);
}

} // namespace glint::accel
