// Every triangle a segment meets, from Embree: an intersect filter collects each hit and rejects
// it, so the traversal goes on to the end of the segment (the "all hits" use of filter
// functions, Embree 3 API manual, rtcSetGeometryIntersectFilterFunction). The geometry's user
// data is unused; the hit list travels in the intersect context, extended as
// intersect_context.h extends it.
#include "mesh_line_query.h"

#include "glint/core/error.h"
#include "glint/core/stop.h"
#include "glint/geometry/mesh_solid.h"

namespace glint::accel {

namespace {

struct CollectContext {
    RTCIntersectContext base; // must stay first
    std::vector<std::uint32_t>* out;
};

void collect(const RTCFilterFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<CollectContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        ctx->out->push_back(RTCHitN_primID(args->hit, args->N, i));
        args->valid[i] = 0; // rejected: the ray goes on
    }
}

class EmbreeTriangleLineQuery final : public TriangleLineQuery {
  public:
    // The float vertices are taken about the mesh's centre, so their rounding is relative to
    // the mesh's size, not to its distance from the origin (numerics.md §1: a mesh at 1e6 would
    // otherwise move by 1/16 and lines near an edge find the neighbouring face).
    EmbreeTriangleLineQuery(RTCDevice device, const MeshSolid& mesh)
        : m_device(device), m_centre((mesh.lower + mesh.upper) * 0.5) {
        rtcRetainDevice(device);
        m_scene = rtcNewScene(device);
        rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_ROBUST);
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), mesh.vertices.size()));
        auto* indices = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh.indices.size() / 3));
        if (!vertices || !indices) {
            // Refused (the memory budget, docs/farm.md): the device has recorded the error and
            // the caller's check reports it, or the stop; the scene stays empty meanwhile.
            rtcReleaseGeometry(g);
            rtcCommitScene(m_scene);
            return;
        }
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
            for (int k = 0; k < 3; ++k)
                vertices[3 * v + k] = static_cast<float>(mesh.vertices[v][k] - m_centre[k]);
        for (std::size_t k = 0; k < mesh.indices.size(); ++k) indices[k] = mesh.indices[k];
        rtcSetGeometryIntersectFilterFunction(g, collect);
        rtcCommitGeometry(g);
        rtcAttachGeometry(m_scene, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(m_scene);
    }
    ~EmbreeTriangleLineQuery() override {
        rtcReleaseScene(m_scene);
        rtcReleaseDevice(m_device);
    }
    EmbreeTriangleLineQuery(const EmbreeTriangleLineQuery&) = delete;
    EmbreeTriangleLineQuery& operator=(const EmbreeTriangleLineQuery&) = delete;

    void triangles_met(const Vec3d& o, const Vec3d& d, double s_max,
                       std::vector<std::uint32_t>& out) const override {
        CollectContext ctx;
        rtcInitIntersectContext(&ctx.base);
        ctx.out = &out;
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(o.x - m_centre.x);
        rh.ray.org_y = static_cast<float>(o.y - m_centre.y);
        rh.ray.org_z = static_cast<float>(o.z - m_centre.z);
        rh.ray.dir_x = static_cast<float>(d.x);
        rh.ray.dir_y = static_cast<float>(d.y);
        rh.ray.dir_z = static_cast<float>(d.z);
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = static_cast<float>(s_max);
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(m_scene, &ctx.base, &rh);
    }

  private:
    RTCDevice m_device;
    Vec3d m_centre;
    RTCScene m_scene = nullptr;
};

} // namespace

void attach_mesh_line_queries(RTCDevice device, std::vector<CsgRecord>& csgs,
                              const StopToken* stop) {
    for (CsgRecord& record : csgs)
        for (std::uint32_t i = 0; i < record.tree.leaves().size(); ++i) {
            const SolidShape& shape = record.tree.leaves()[i].shape;
            if (shape.kind != SolidKind::mesh || shape.mesh_query) continue;
            if (stop && stop->stopped()) throw Error(ErrorKind::interrupted, k_stop_message);
            record.tree.set_mesh_query(
                i, std::make_shared<EmbreeTriangleLineQuery>(device, *shape.mesh));
        }
}

void attach_mesh_line_queries(std::vector<CsgRecord>& csgs) {
    RTCDevice device = rtcNewDevice(nullptr);
    if (!device) throw Error(ErrorKind::render, "cannot create an Embree device");
    // Each query holds the device as long as it lives.
    attach_mesh_line_queries(device, csgs, nullptr);
    rtcReleaseDevice(device);
}

} // namespace glint::accel
