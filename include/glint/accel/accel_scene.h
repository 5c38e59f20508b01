#pragma once
// Stage 4, commit: render-space geometry -> Embree scenes, and the ray queries on them.
// Every rtc* call of glint lives in src/accel/.
#include "glint/accel/ray.h"
#include "glint/core/stop.h"
#include "glint/geometry/csg.h"
#include "glint/geometry/solid.h"
#include "glint/render/integrator.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace glint {

struct SphereRecord {
    Vec3d center;
    double radius = 1.0;
    std::uint32_t material = 0;
    double graze_tolerance = 0.0; // render space: lines with r² − l² ≤ this miss (analytic.h)
    bool transmissive = false;    // its material may transmit light (Material::transmits)
    bool needs_uv = true;         // hits compute uv (its material reads it: Material::uses_uv)
    // Hits also compute ∂p/∂u, ∂p/∂v (its material filters textures: uses_differentials).
    bool needs_differentials = false;
    std::uint8_t visibility = k_seen_by_all; // which ray classes see it (ray.h)
    std::uint32_t shape_index = 0;           // in the scene's shape list (the objectId AOV)
};

struct PlaneRecord {
    Vec3d point;
    Vec3d normal; // unit
    std::uint32_t material = 0;
    bool transmissive = false;
    bool needs_uv = true;
    bool needs_differentials = false;
    std::uint8_t visibility = k_seen_by_all; // which ray classes see it (ray.h)
    std::uint32_t shape_index = 0;           // in the scene's shape list (the objectId AOV)
};

// An analytic solid (box, cylinder, cone, disc, torus) placed in render space by its own
// transform (shape.to_render / to_object), intersected in double (glint/geometry/solid.h).
struct SolidRecord {
    SolidShape shape;
    std::uint32_t material = 0;
    bool transmissive = false;
    bool needs_uv = true;
    std::uint8_t visibility = k_seen_by_all; // which ray classes see it (ray.h)
    std::uint32_t shape_index = 0;           // in the scene's shape list (the objectId AOV)
};

struct MeshRecord {
    std::vector<Vec3f> vertices;
    std::vector<std::uint32_t> indices; // three per triangle
    // Optional, one per vertex: unit normals in the record's space, and (u, v) pairs.
    std::vector<Vec3f> normals;
    std::vector<float> uvs;
    std::vector<Color> colors; // per-vertex colours (glTF COLOR_0), or none
    std::uint32_t material = 0;
    bool transmissive = false;
    bool needs_differentials = false;
    std::uint8_t visibility = k_seen_by_all;
    std::uint32_t shape_index = 0; // in the scene's shape list (the objectId AOV)
};

// One CSG object: a single Embree user primitive whose intersection classifies the ray against
// the whole tree (csg.h), in double precision, in the set's space.
struct CsgRecord {
    CsgTree tree;
    bool transmissive = false; // one of its solids' materials may transmit light
    std::uint8_t visibility = k_seen_by_all;
    std::uint32_t shape_index = 0; // in the scene's shape list (the objectId AOV)
};

// The shapes of one Embree scene: the top level, or one prototype that instances place.
struct GeometrySet {
    std::vector<SphereRecord> spheres;
    std::vector<PlaneRecord> planes;
    std::vector<MeshRecord> meshes;
    std::vector<SolidRecord> solids;
    std::vector<CsgRecord> csgs;
    bool empty() const {
        return spheres.empty() && planes.empty() && meshes.empty() && solids.empty() &&
               csgs.empty();
    }
};

struct InstanceRecord {
    std::uint32_t prototype = 0;
    Mat4d object_to_render;        // row vectors
    std::uint32_t shape_index = 0; // in the scene's shape list: the shape it places
};

enum class BuildQuality { low, medium, high };

struct AccelOptions {
    BuildQuality quality = BuildQuality::medium;
    // RTC_SCENE_FLAG_ROBUST: watertight triangle tests (numerics.md §0 item 4).
    bool robust = true;
    // Spheres and planes intersected in float instead of double, and their hits not recomputed
    // along the double-precision ray (quality.precision: float).
    bool float_analytic = false;
    // Polled by Embree's build progress and memory monitors: a stop or a refused allocation
    // cancels the commit (Error(interrupted), glint/core/stop.h). Null: never stops.
    const StopToken* stop = nullptr;
    // The texture cache's size limit for the image textures this scene converts
    // (CreateContext::texture_cache_bytes): < 0 the default, 0 no cache.
    long long texture_cache_bytes = -1;
};

class AccelScene final : public SceneQueries {
  public:
    AccelScene(const AccelOptions& options, GeometrySet top, std::vector<GeometrySet> prototypes,
               std::vector<InstanceRecord> instances);
    ~AccelScene() override;
    AccelScene(const AccelScene&) = delete;
    AccelScene& operator=(const AccelScene&) = delete;

    Hit intersect(const Ray& ray, RayCounters& counters) const override;
    bool occluded(const Ray& ray, RayCounters& counters) const override;
    Occlusion occluded_by_opaque(const Ray& ray, RayCounters& counters) const override;
    // Traces recorded queries again, exactly as Embree saw them (same rays, contexts and
    // filters) but with no hit records and no shading, on `threads` threads; returns seconds.
    double replay(const std::vector<RecordedQuery>& queries, int threads) const;
    // The spheres, closed solids and CSG solids (top level and instanced) strictly containing
    // `point`, largest first (a CSG by its bounding box's diagonal). Planes, discs and open
    // cylinders and cones are not counted: a plane written with its normal towards the camera,
    // as one side of a slab, would otherwise put the camera inside glass. Meshes are not solids
    // here.
    std::vector<ContainingSolid> solids_containing(const Vec3d& point) const;
    // The index in the scene's shape list of the shape a hit belongs to (under an instance: the
    // instance's), from Hit::primitive; k_invalid_id for an invalid one.
    std::uint32_t shape_of(const PrimitiveRef& primitive) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace glint
