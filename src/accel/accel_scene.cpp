#include "glint/accel/accel_scene.h"

#include "csg_geometry.h"
#include "glint/core/error.h"
#include "glint/geometry/analytic.h"
#include "glint/geometry/analytic_kernels.h"
#include "glint/geometry/solid_surface.h"
#include "instance_reach.h"
#include "intersect_context.h"
#include "mesh_line_query.h"
#include "solid_geometry.h"
#include "triangle_error.h"
#include "user_geometry.h"

#include <embree3/rtcore.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

namespace glint {

namespace {

// Fixed geometry IDs inside every Embree scene, so a hit's geomID says what it hit.
constexpr unsigned k_sphere_geom = 0;
constexpr unsigned k_plane_geom = 1;
constexpr unsigned k_solid_geom = 2; // box, cylinder, cone, disc, torus
constexpr unsigned k_csg_geom = 3;
constexpr unsigned k_first_mesh_geom = 4;

constexpr double k_float_epsilon = 1.0 / 16777216.0; // 2^-24, float unit roundoff

void record_device_error(void* user, RTCError code, const char* message) {
    auto* last = static_cast<std::string*>(user);
    *last = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
            (message ? message : "(no message)");
}

// Embree's build progress callback (rtcSetSceneProgressMonitorFunction, Embree 3 API reference):
// returning false cancels the commit with RTC_ERROR_CANCELLED. A stop is seen within one progress
// step of the BVH builder.
bool build_progress(void* user, double /*fraction*/) {
    return !static_cast<const StopToken*>(user)->stopped();
}

// Embree's device memory monitor (rtcSetDeviceMemoryMonitorFunction): called with the size before
// an allocation (post = false) and negative after a free; returning false refuses the allocation
// (RTC_ERROR_OUT_OF_MEMORY), so --max-memory holds inside the build, not only after it.
bool memory_monitor(void* user, ssize_t bytes, bool post) {
    if (post || bytes <= 0) return true;
    const auto* stop = static_cast<const StopToken*>(user);
    return !stop->stopped() && stop->allows(static_cast<long long>(bytes));
}

// Occlusion filter of transmitting meshes: in a probe, their hits are noted and rejected
// (valid = 0 makes Embree go on traversing).
void pass_transmissive_filter(const RTCFilterFunctionNArguments* args) {
    for (unsigned i = 0; i < args->N; ++i)
        if (args->valid[i] != 0 && accel::passes_through(args->context, true)) args->valid[i] = 0;
}

RTCBuildQuality to_embree(BuildQuality q) {
    switch (q) {
    case BuildQuality::low:
        return RTC_BUILD_QUALITY_LOW;
    case BuildQuality::medium:
        return RTC_BUILD_QUALITY_MEDIUM;
    case BuildQuality::high:
        return RTC_BUILD_QUALITY_HIGH;
    }
    return RTC_BUILD_QUALITY_MEDIUM;
}

} // namespace

struct AccelScene::Impl {
    RTCDevice device = nullptr;
    RTCScene top_scene = nullptr;
    std::vector<RTCScene> prototype_scenes;
    GeometrySet top;
    std::vector<GeometrySet> prototypes;
    std::vector<InstanceRecord> instances;
    std::vector<Mat4d> render_to_object; // inverse of each instance's transform
    unsigned first_instance_geom = 0;
    bool float_analytic = false;
    accel::InstanceReach reach; // which instances a ray from far away may enter
    std::string last_error;
    const StopToken* stop = nullptr;

    ~Impl() {
        for (RTCScene s : prototype_scenes) rtcReleaseScene(s);
        if (top_scene) rtcReleaseScene(top_scene);
        if (device) rtcReleaseDevice(device);
    }

    void check(const char* what) {
        // A cancelled commit or a refused allocation is the stop, not an Embree failure.
        if (stop && stop->stopped()) throw Error(ErrorKind::interrupted, k_stop_message);
        const RTCError code = rtcGetDeviceError(device);
        if (code != RTC_ERROR_NONE || !last_error.empty()) {
            throw Error(
                ErrorKind::render,
                std::string(what) + ": " +
                    (last_error.empty() ? "Embree error " + std::to_string(code) : last_error));
        }
    }

    RTCScene build_scene(const GeometrySet& set, const AccelOptions& options) {
        RTCScene scene = rtcNewScene(device);
        if (stop)
            rtcSetSceneProgressMonitorFunction(scene, build_progress, const_cast<StopToken*>(stop));
        rtcSetSceneBuildQuality(scene, to_embree(options.quality));
        rtcSetSceneFlags(scene, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
        if (!set.spheres.empty())
            accel::attach_spheres(device, scene, set.spheres, k_sphere_geom,
                                  options.float_analytic);
        if (!set.planes.empty())
            accel::attach_planes(device, scene, set.planes, k_plane_geom, options.float_analytic);
        if (!set.solids.empty()) accel::attach_solids(device, scene, set.solids, k_solid_geom);
        if (!set.csgs.empty()) accel::attach_csgs(device, scene, set.csgs, k_csg_geom);
        for (std::size_t i = 0; i < set.meshes.size(); ++i) {
            const MeshRecord& mesh = set.meshes[i];
            RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
            auto* vertices = static_cast<float*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), mesh.vertices.size()));
            auto* indices = static_cast<unsigned*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        3 * sizeof(unsigned), mesh.indices.size() / 3));
            check("allocating a mesh");
            for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
                // A stop is looked at every 2^20 vertices of a large mesh's copy.
                if ((v & 0xfffff) == 0xfffff && stop && stop->stopped()) {
                    rtcReleaseGeometry(g);
                    rtcReleaseScene(scene);
                    throw Error(ErrorKind::interrupted, k_stop_message);
                }
                for (int k = 0; k < 3; ++k) vertices[3 * v + k] = mesh.vertices[v][k];
            }
            for (std::size_t k = 0; k < mesh.indices.size(); ++k) indices[k] = mesh.indices[k];
            rtcSetGeometryMask(g, accel::mesh_mask(mesh.transmissive, mesh.visibility));
            if (mesh.transmissive)
                rtcSetGeometryOccludedFilterFunction(g, pass_transmissive_filter);
            rtcCommitGeometry(g);
            rtcAttachGeometryByID(scene, g, k_first_mesh_geom + static_cast<unsigned>(i));
            rtcReleaseGeometry(g);
        }
        return scene;
    }

    Hit make_hit(const Ray& ray, const RTCRayHit& rh) const;
    // Any-hit query; a probe passes through transmitting surfaces and notes them.
    SceneQueries::Occlusion occlusion(const Ray& ray, RayCounters& counters, bool probe) const;
};

AccelScene::AccelScene(const AccelOptions& options, GeometrySet top,
                       std::vector<GeometrySet> prototypes, std::vector<InstanceRecord> instances)
    : m_impl(std::make_unique<Impl>()) {
    Impl& s = *m_impl;
    s.top = std::move(top);
    s.prototypes = std::move(prototypes);
    s.instances = std::move(instances);
    s.float_analytic = options.float_analytic;
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw Error(ErrorKind::render, "cannot create an Embree device");
    rtcSetDeviceErrorFunction(s.device, record_device_error, &s.last_error);
    s.stop = options.stop;
    if (s.stop)
        rtcSetDeviceMemoryMonitorFunction(s.device, memory_monitor, const_cast<StopToken*>(s.stop));

    // Mesh leaves of CSG trees get their own Embree scenes before any ray (mesh_line_query.h).
    accel::attach_mesh_line_queries(s.device, s.top.csgs, s.stop);
    for (GeometrySet& proto : s.prototypes)
        accel::attach_mesh_line_queries(s.device, proto.csgs, s.stop);
    s.check("building a mesh inside a csg");
    for (const GeometrySet& proto : s.prototypes) {
        RTCScene scene = s.build_scene(proto, options);
        rtcCommitScene(scene);
        s.prototype_scenes.push_back(scene);
        if (s.stop && s.stop->stopped()) throw Error(ErrorKind::interrupted, k_stop_message);
    }
    s.top_scene = s.build_scene(s.top, options);
    s.first_instance_geom = k_first_mesh_geom + static_cast<unsigned>(s.top.meshes.size());
    for (std::size_t i = 0; i < s.instances.size(); ++i) {
        const InstanceRecord& inst = s.instances[i];
        s.render_to_object.push_back(inst.object_to_render.inverse());
        RTCGeometry g = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(g, s.prototype_scenes.at(inst.prototype));
        rtcSetGeometryTimeStepCount(g, 1);
        // Imath's row-vector matrix, read row by row, is the column-major form of the
        // column-vector matrix Embree expects.
        float xfm[16];
        for (int k = 0; k < 16; ++k)
            xfm[k] = static_cast<float>(inst.object_to_render.getValue()[k]);
        rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, xfm);
        rtcSetGeometryMask(g, s.reach.add(s.render_to_object.back()));
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(s.top_scene, g, s.first_instance_geom + static_cast<unsigned>(i));
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(s.top_scene);
    s.check("building the acceleration structure");
}

AccelScene::~AccelScene() = default;

namespace {

// A plane's first in-plane axis: the world axis least aligned with n, made orthogonal to it
// (its uv are the coordinates along this and n × this).
Vec3d t1_of(const Vec3d& n) {
    const Vec3d axis = std::fabs(n.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    return (axis - n * n.dot(axis)).normalized();
}

// The Embree form of a ray. Fields Embree does not read before it writes them (the hit's
// normal, uv and primID; the ray's id) are left unset: zeroing the 80-byte record cost as much
// as filling it, on every query (issue 15).
void to_embree(const Ray& ray, const accel::InstanceReach& reach, RTCRay& r) {
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x;
    r.dir_y = ray.direction.y;
    r.dir_z = ray.direction.z;
    r.tnear = ray.tnear;
    r.tfar = ray.tfar;
    r.mask = accel::ray_mask(ray.surfaces, ray.ray_class) |
             reach.bits(ray.origin.x, ray.origin.y, ray.origin.z);
    r.id = 0;
    r.flags = 0;
    r.time = 0.0f;
}

RTCRayHit to_embree(const Ray& ray, const accel::InstanceReach& reach) {
    RTCRayHit rh;
    to_embree(ray, reach, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

void init_context(accel::IntersectContext& ctx, const Ray& ray) {
    rtcInitIntersectContext(&ctx.base);
    ctx.skip_geom = ray.origin_primitive.geom;
    ctx.skip_prim = ray.origin_primitive.prim;
    ctx.skip_inst = ray.origin_primitive.inst;
    ctx.skip_part = ray.origin_primitive.part;
    ctx.surfaces = ray.surfaces;
    ctx.sight = visibility_bit(ray.ray_class);
    ctx.pass_transmissive = false;
    ctx.met_transmissive = false;
    // Only rays from no surface: a secondary ray's exact origin lies on the surface it leaves,
    // where its float origin is offset off it (ray.cpp), and the callbacks' self-hit rules are
    // made for the offset origin.
    ctx.exact = ray.has_precise && !ray.origin_primitive.valid() ? &ray : nullptr;
    ctx.best_t = std::numeric_limits<double>::infinity();
    ctx.best_tf = std::numeric_limits<float>::quiet_NaN(); // equal to no tfar
}

} // namespace

Hit AccelScene::Impl::make_hit(const Ray& ray, const RTCRayHit& rh) const {
    Hit hit;
    hit.t = rh.ray.tfar;
    hit.primitive = PrimitiveRef{rh.hit.geomID, rh.hit.primID, rh.hit.instID[0]};

    const GeometrySet* set = &top;
    const Mat4d* to_render = nullptr;
    const Mat4d* to_object = nullptr;
    if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
        const unsigned index = rh.hit.instID[0] - first_instance_geom;
        set = &prototypes[instances[index].prototype];
        to_render = &instances[index].object_to_render;
        to_object = &render_to_object[index];
    }
    Vec3d o = ray.has_precise ? ray.precise_origin : to_double(ray.origin);
    Vec3d d = ray.has_precise ? ray.precise_direction : to_double(ray.direction);
    if (to_object) {
        o = transform_point(*to_object, o);
        d = transform_vector(*to_object, d);
    }
    double t = rh.ray.tfar;
    // Solids: the crossing Embree reported, found again in double along (o, d) — the one nearest
    // its float t, the surface the ray leaves excluded — for its double t and normal.
    std::optional<SolidCrossing> solid_hit;
    const bool exact_callback = ray.has_precise && !ray.origin_primitive.valid() && !to_object;
    if (rh.hit.geomID == k_solid_geom && exact_callback) {
        // The callback decided along this same exact ray (callback_ray): its first crossing past
        // tnear is the one reported, also when a chord is shorter than the float t's rounding.
        const FirstCrossing first =
            solid_first_crossing(set->solids[rh.hit.primID].shape, o, d,
                                 std::nextafter(double(ray.tnear), -INFINITY), INFINITY, false);
        if (first.found) solid_hit = first.at;
    } else if (rh.hit.geomID == k_solid_geom) {
        const bool self = ray.origin_primitive == hit.primitive;
        const CrossingList all = solid_crossings(set->solids[rh.hit.primID].shape, o, d);
        int skip = -1;
        for (int i = 0; self && i < all.count; ++i)
            if (skip < 0 || std::fabs(all.at[i].t) < std::fabs(all.at[skip].t)) skip = i;
        for (int i = 0; i < all.count; ++i)
            if (i != skip &&
                (!solid_hit || std::fabs(all.at[i].t - t) < std::fabs(solid_hit->t - t)))
                solid_hit = all.at[i];
    }
    if (rh.hit.geomID == k_solid_geom) {
        // As for spheres below, keep the double distance when it is the same crossing; unlike
        // them also for instanced solids and rays without a precise form (solids are always
        // intersected in double), so the hit point lies on the surface along the line traced.
        const double offset =
            ray.has_precise ? (to_double(ray.origin) - ray.precise_origin).length() / d.length()
                            : 0.0;
        if (solid_hit && std::fabs(solid_hit->t - t) <= 1e-3 * (1.0 + t) + 2.0 * offset)
            t = solid_hit->t;
    } else if (ray.has_precise && !float_analytic && rh.hit.geomID < k_solid_geom) {
        // Recompute the analytic hit along the double-precision ray (same primitive; if the
        // double ray grazes past it, keep Embree's float distance). Under an instance (an
        // ellipsoid) along the exact ray moved into object space in double above: t is the same
        // parameter in both spaces (an affine map keeps o + t·d), while Embree's float t came
        // from its float transform of the ray and missed by 1.5× the hit's 2-ulp bound at
        // oblique angles (issue 17).
        const bool self = ray.origin_primitive == hit.primitive;
        const double precise =
            rh.hit.geomID == k_sphere_geom
                ? analytic::sphere(o, d, set->spheres[rh.hit.primID].center,
                                   set->spheres[rh.hit.primID].radius, 0.0, double(INFINITY), self,
                                   set->spheres[rh.hit.primID].graze_tolerance)
                : analytic::plane(o, d, set->planes[rh.hit.primID].point,
                                  set->planes[rh.hit.primID].normal, 0.0, double(INFINITY), self);
        // The float ray starts at the offset origin, so its distance differs from the double
        // one by up to that offset as well: without it in the window, secondary rays ~1e4 from
        // the camera (offsets ~1e-3) kept the float distance and missed the chord's end by up
        // to 3e-3 (tests/extremes SelfIntersection).
        // The offset is computed only when the window without it does not already hold
        // (adding it can only widen the window: rounding is monotonic), which is nearly always.
        if (std::isfinite(precise)) {
            const double gap = std::fabs(precise - t);
            const double window = 1e-3 * (1.0 + t);
            if (gap <= window ||
                gap <= window + 2.0 * ((to_double(ray.origin) - ray.precise_origin).length() /
                                       ray.precise_direction.length()))
                t = precise;
        }
    }

    Vec3d p, n;
    std::optional<Vec3d> shading; // interpolated vertex normal, when the mesh has them
    double magnitude = 0.0;       // largest coordinate the hit point's rounding scales with
    double ulps = 2.0;            // error of the float hit point, in units of eps·magnitude
    double mesh_error = -1.0;     // a triangle's bound, computed whole (triangle_error.h)
    Vec3d dpdu, dpdv;             // when the material filters textures (Hit::dpdu)
    bool has_dp = false;
    if (rh.hit.geomID == k_sphere_geom) {
        const SphereRecord& s = set->spheres[rh.hit.primID];
        // Re-project onto the surface (pbrt-v4 Sphere::BasicIntersect): removes the error that
        // grows with t along o + t·d.
        const Vec3d radial = o + d * t - s.center;
        n = radial / radial.length();
        p = s.center + n * s.radius;
        hit.material = s.material;
        if (s.needs_uv) {
            hit.u = static_cast<float>(0.5 + std::atan2(n.z, n.x) / (2.0 * k_pi));
            hit.v = static_cast<float>(std::acos(std::clamp(n.y, -1.0, 1.0)) / k_pi);
        }
        if (s.needs_differentials) {
            // p = c + r·(sin θ cos φ, cos θ, sin θ sin φ) with φ = 2π(u − 1/2), θ = πv:
            // ∂p/∂u = 2πr·(−sin θ sin φ, 0, sin θ cos φ), ∂p/∂v = πr·(cos θ cos φ, −sin θ,
            // cos θ sin φ) (pbrt-v3 §3.2.2, with this file's u and v); none at the poles.
            const double sin_theta = std::sqrt(n.x * n.x + n.z * n.z);
            if (sin_theta > 1e-9) {
                dpdu = Vec3d(-n.z, 0.0, n.x) * (2.0 * k_pi * s.radius);
                dpdv = Vec3d(n.y * n.x / sin_theta, -sin_theta, n.y * n.z / sin_theta) *
                       (k_pi * s.radius);
                has_dp = true;
            }
        }
    } else if (rh.hit.geomID == k_csg_geom) {
        const CsgRecord& csg = set->csgs[rh.hit.primID];
        std::uint32_t leaf = static_cast<std::uint32_t>(rh.hit.u); // csg_geometry.cpp
        n = Vec3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        // Classify the ray again in double (along the exact ray when there is one): the callback
        // kept only a float distance. If this ray grazes past what the float one hit, keep that.
        const bool self = ray.origin_primitive.geom == rh.hit.geomID &&
                          ray.origin_primitive.prim == rh.hit.primID &&
                          ray.origin_primitive.inst == rh.hit.instID[0];
        const auto precise =
            csg.tree.intersect(o, d, 0.0, INFINITY, self ? ray.origin_primitive.part : k_no_leaf,
                               self ? accel::csg_origin_error(o) : 0.0);
        const double offset =
            ray.has_precise && !to_object
                ? (to_double(ray.origin) - ray.precise_origin).length() / d.length()
                : 0.0;
        if (precise && std::fabs(precise->t - t) <= 1e-3 * (1.0 + t) + 2.0 * offset) {
            t = precise->t;
            n = precise->normal;
            leaf = precise->leaf;
        }
        n = n.length() > 0.0 ? n / n.length() : Vec3d(0.0, 1.0, 0.0);
        p = o + d * t;
        hit.material = csg.tree.leaves()[leaf].material;
        hit.primitive.part = leaf;
        ulps = 4.0; // p = o + t·d in double, not projected onto the surface
    } else if (rh.hit.geomID == k_solid_geom) {
        const SolidRecord& sr = set->solids[rh.hit.primID];
        p = solid_surface_point(sr.shape, o + d * t);
        n = solid_hit ? solid_hit->normal
                      : Vec3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
        hit.material = sr.material;
        if (sr.needs_uv) {
            double u = 0.0, v = 0.0;
            solid_uv(sr.shape, p, u, v);
            hit.u = static_cast<float>(u);
            hit.v = static_cast<float>(v);
        }
    } else if (rh.hit.geomID == k_plane_geom) {
        const PlaneRecord& pl = set->planes[rh.hit.primID];
        p = o + d * t;
        p -= pl.normal * pl.normal.dot(p - pl.point); // project onto the plane
        n = pl.normal;
        hit.material = pl.material;
        if (pl.needs_uv) {
            // In-plane coordinates on a fixed tangent basis (the axis least aligned with n
            // first).
            const Vec3d t1 = t1_of(n);
            const Vec3d t2 = n.cross(t1);
            hit.u = static_cast<float>((p - pl.point).dot(t1));
            hit.v = static_cast<float>((p - pl.point).dot(t2));
        }
        if (pl.needs_differentials) {
            dpdu = t1_of(n);
            dpdv = n.cross(dpdu);
            has_dp = true;
        }
    } else {
        const MeshRecord& mesh = set->meshes[rh.hit.geomID - k_first_mesh_geom];
        const std::uint32_t* tri = &mesh.indices[3 * rh.hit.primID];
        const Vec3d v0 = to_double(mesh.vertices[tri[0]]);
        const Vec3d v1 = to_double(mesh.vertices[tri[1]]);
        const Vec3d v2 = to_double(mesh.vertices[tri[2]]);
        const double u = rh.hit.u, v = rh.hit.v;
        // Barycentric hit point (Wächter & Binder, RTG ch. 6): its error does not grow with t.
        p = v0 * (1.0 - u - v) + v1 * u + v2 * v;
        hit.u = rh.hit.u;
        hit.v = rh.hit.v;
        if (!mesh.uvs.empty()) {
            const float w = 1.0f - rh.hit.u - rh.hit.v;
            const float* uv0 = &mesh.uvs[2 * tri[0]];
            const float* uv1 = &mesh.uvs[2 * tri[1]];
            const float* uv2 = &mesh.uvs[2 * tri[2]];
            hit.u = w * uv0[0] + rh.hit.u * uv1[0] + rh.hit.v * uv2[0];
            hit.v = w * uv0[1] + rh.hit.u * uv1[1] + rh.hit.v * uv2[1];
        }
        if (mesh.needs_differentials) {
            // ∂p/∂u, ∂p/∂v of the triangle's uv mapping (pbrt-v3 §3.6.2): solve
            // p0 − p2 = ∂p/∂u·Δu02 + ∂p/∂v·Δv02 and the same for p1 − p2; without uvs, u and v
            // are the barycentrics b1, b2 and p = v0 + b1(v1 − v0) + b2(v2 − v0).
            if (mesh.uvs.empty()) {
                dpdu = v1 - v0;
                dpdv = v2 - v0;
                has_dp = true;
            } else {
                const float* uv0 = &mesh.uvs[2 * tri[0]];
                const float* uv1 = &mesh.uvs[2 * tri[1]];
                const float* uv2 = &mesh.uvs[2 * tri[2]];
                const double du02 = double(uv0[0]) - uv2[0], dv02 = double(uv0[1]) - uv2[1];
                const double du12 = double(uv1[0]) - uv2[0], dv12 = double(uv1[1]) - uv2[1];
                const double det = du02 * dv12 - dv02 * du12;
                if (std::fabs(det) > 1e-20) {
                    const Vec3d dp02 = v0 - v2, dp12 = v1 - v2;
                    dpdu = (dp02 * dv12 - dp12 * dv02) / det;
                    dpdv = (dp12 * du02 - dp02 * du12) / det;
                    has_dp = true;
                }
            }
        }
        if (!mesh.colors.empty()) {
            const float w = 1.0f - rh.hit.u - rh.hit.v;
            hit.vertex_color = mesh.colors[tri[0]] * w + mesh.colors[tri[1]] * rh.hit.u +
                               mesh.colors[tri[2]] * rh.hit.v;
        }
        if (!mesh.normals.empty()) {
            // Phong's interpolated normal (CACM 18(6), 1975), renormalised.
            const Vec3d ns = to_double(mesh.normals[tri[0]]) * (1.0 - u - v) +
                             to_double(mesh.normals[tri[1]]) * u +
                             to_double(mesh.normals[tri[2]]) * v;
            if (ns.length() > 1e-12) shading = ns / ns.length();
        }
        n = (v1 - v0).cross(v2 - v0);
        const double len = n.length();
        n = len > 0.0 ? n / len : Vec3d(0.0, 1.0, 0.0);
        // The bound of this triangle's own hit point (triangle_error.cpp), not of the largest
        // coordinate: 32 eps·max|vertex| was 3.8e-4 on a 200-unit ground box and lifted
        // shadow rays over the objects standing on it (issue 17).
        mesh_error = accel::triangle_offset_bound({v0, v1, v2, p, to_render, to_object});
        hit.material = mesh.material;
    }
    if (has_dp) {
        if (to_render) {
            dpdu = transform_vector(*to_render, dpdu);
            dpdv = transform_vector(*to_render, dpdv);
        }
        hit.dpdu = to_float(dpdu);
        hit.dpdv = to_float(dpdv);
    }
    if (to_render) {
        p = transform_point(*to_render, p);
        n = transform_normal(*to_object, n).normalized();
        if (shading) shading = transform_normal(*to_object, *shading).normalized();
    }
    magnitude = std::max(magnitude, max_abs_component(p));
    hit.position = to_float(p);
    hit.precise_position = p;
    hit.oriented = rh.hit.geomID < k_first_mesh_geom;
    const std::uint64_t within = hit.oriented ? rh.hit.primID : 0xFFFFFFFFu;
    hit.object = (std::uint64_t(rh.hit.instID[0] + 1u) << 40) ^
                 (std::uint64_t(rh.hit.geomID) << 32) ^ within;
    hit.geometric_normal = to_float(n);
    hit.shading_normal = to_float(shading ? *shading : n);
    hit.position_error =
        static_cast<float>(mesh_error >= 0.0 ? mesh_error : ulps * k_float_epsilon * magnitude);
    return hit;
}

std::uint32_t AccelScene::shape_of(const PrimitiveRef& p) const {
    const Impl& s = *m_impl;
    if (!p.valid()) return k_invalid_id;
    if (p.inst != RTC_INVALID_GEOMETRY_ID) {
        const std::size_t index = p.inst - s.first_instance_geom;
        return index < s.instances.size() ? s.instances[index].shape_index : k_invalid_id;
    }
    // The fixed geometry IDs say which record list the primitive indexes.
    const GeometrySet& set = s.top;
    auto from = [&](const auto& records, std::size_t i) {
        return i < records.size() ? records[i].shape_index : k_invalid_id;
    };
    switch (p.geom) {
    case k_sphere_geom:
        return from(set.spheres, p.prim);
    case k_plane_geom:
        return from(set.planes, p.prim);
    case k_solid_geom:
        return from(set.solids, p.prim);
    case k_csg_geom:
        return from(set.csgs, p.prim);
    default:
        return from(set.meshes, p.geom - k_first_mesh_geom);
    }
}

std::vector<ContainingSolid> AccelScene::solids_containing(const Vec3d& point) const {
    struct Found {
        double size;
        ContainingSolid solid;
    };
    std::vector<Found> found;
    const Impl& s = *m_impl;
    auto visit = [&](const GeometrySet& set, const Vec3d& p, unsigned inst, double scale) {
        auto key = [&](unsigned geom, unsigned prim) {
            return (std::uint64_t(inst + 1u) << 40) ^ (std::uint64_t(geom) << 32) ^ prim;
        };
        for (std::size_t i = 0; i < set.spheres.size(); ++i)
            if ((p - set.spheres[i].center).length() < set.spheres[i].radius)
                found.push_back({set.spheres[i].radius * scale,
                                 {key(k_sphere_geom, unsigned(i)), set.spheres[i].material}});
        for (std::size_t i = 0; i < set.solids.size(); ++i) {
            const SolidShape& shape = set.solids[i].shape;
            if (!solid_is_closed(shape) || !solid_inside(shape, p)) continue;
            Vec3d lo, hi;
            solid_bounds(shape, lo, hi);
            found.push_back({0.5 * (hi - lo).length() * scale,
                             {key(k_solid_geom, unsigned(i)), set.solids[i].material}});
        }
        for (std::size_t i = 0; i < set.csgs.size(); ++i) {
            const CsgTree& tree = set.csgs[i].tree;
            if (!tree.inside(p)) continue;
            // The medium is the first of its solids holding the point (the CSG is one
            // object).
            std::uint32_t material = tree.leaves().front().material;
            for (const CsgLeaf& leaf : tree.leaves())
                if (!leaf.clip_only && solid_inside(leaf.shape, p)) {
                    material = leaf.material;
                    break;
                }
            Vec3d lo, hi;
            tree.bounds(lo, hi);
            const double size = std::min(1e300, (hi - lo).length());
            found.push_back({0.5 * size * scale, {key(k_csg_geom, unsigned(i)), material}});
        }
    };
    visit(s.top, point, RTC_INVALID_GEOMETRY_ID, 1.0);
    for (std::size_t i = 0; i < s.instances.size(); ++i) {
        const Vec3d local = transform_point(s.render_to_object[i], point);
        const double scale = std::cbrt(std::fabs(s.instances[i].object_to_render.determinant()));
        visit(s.prototypes[s.instances[i].prototype], local,
              s.first_instance_geom + static_cast<unsigned>(i), scale);
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const Found& a, const Found& b) { return a.size > b.size; });
    std::vector<ContainingSolid> out;
    for (const Found& f : found) out.push_back(f.solid);
    return out;
}

Hit AccelScene::intersect(const Ray& ray, RayCounters& counters) const {
    if (!is_valid_ray(ray)) {
        ++counters.invalid;
        return Hit{};
    }
    if (counters.record) counters.recorded.push_back({ray, RecordedQuery::Kind::closest});
    RTCRayHit rh = to_embree(ray, m_impl->reach);
    accel::IntersectContext ctx;
    init_context(ctx, ray);
    rtcIntersect1(m_impl->top_scene, &ctx.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Hit{};
    return m_impl->make_hit(ray, rh);
}

SceneQueries::Occlusion AccelScene::Impl::occlusion(const Ray& ray, RayCounters& counters,
                                                    bool probe) const {
    ++counters.shadow;
    if (!is_valid_ray(ray)) {
        ++counters.invalid;
        return {};
    }
    if (counters.record)
        counters.recorded.push_back(
            {ray, probe ? RecordedQuery::Kind::probe : RecordedQuery::Kind::occluded});
    RTCRay r;
    to_embree(ray, reach, r);
    accel::IntersectContext ctx;
    init_context(ctx, ray);
    ctx.pass_transmissive = probe;
    rtcOccluded1(top_scene, &ctx.base, &r);
    return {r.tfar < 0.0f, ctx.met_transmissive};
}

bool AccelScene::occluded(const Ray& ray, RayCounters& counters) const {
    return m_impl->occlusion(ray, counters, false).blocked;
}

SceneQueries::Occlusion AccelScene::occluded_by_opaque(const Ray& ray,
                                                       RayCounters& counters) const {
    return m_impl->occlusion(ray, counters, true);
}

double AccelScene::replay(const std::vector<RecordedQuery>& queries, int threads) const {
    const RTCScene scene = m_impl->top_scene;
    const auto start = std::chrono::steady_clock::now();
    auto trace = [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const RecordedQuery& q = queries[i];
            accel::IntersectContext ctx;
            init_context(ctx, q.ray);
            ctx.pass_transmissive = q.kind == RecordedQuery::Kind::probe;
            RTCRayHit rh = to_embree(q.ray, m_impl->reach);
            if (q.kind == RecordedQuery::Kind::closest)
                rtcIntersect1(scene, &ctx.base, &rh);
            else
                rtcOccluded1(scene, &ctx.base, &rh.ray);
        }
    };
    tbb::task_arena arena(threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096), trace);
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace glint
