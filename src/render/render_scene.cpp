#include "glint/render/render_scene.h"

#include "glint/geometry/subdivision.h"
#include "glint/geometry/transform.h"
#include "glint/image/colour_config.h"
#include "glint/plugin/instantiate.h"
#include "glint/scene/sphere_array.h"
#include "render_csg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

namespace glint {

namespace {

Mat4d render_transform(const Mat4d& object_to_world, const Vec3d& render_origin) {
    return object_to_world * translation(-render_origin);
}

// A triangle of zero area to double precision: two indices equal, or its edges parallel
// (|e1 × e2| ≤ 1e-12 |e1| |e2|, i.e. an angle below 1e-12 rad, far below what float can
// resolve). It can never be hit properly and has no normal (numerics.md §5, §7 case 26b).
bool is_degenerate(const std::vector<Vec3d>& v, const std::uint32_t* tri) {
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) return true;
    const Vec3d e1 = v[tri[1]] - v[tri[0]], e2 = v[tri[2]] - v[tri[0]];
    return !(e1.cross(e2).length() > 1e-12 * e1.length() * e2.length());
}

// Zero-area triangles per mesh, keyed by the shape's place in the scene ("s3": shapes[3],
// "d1/0": definitions[1]'s first shape), so a definition committed for several instances
// counts once. Reported as one warning (zero_area_warning).
struct ZeroArea {
    SourceLoc loc;
    std::size_t skipped = 0, total = 0;
};
using ZeroAreaTally = std::map<std::string, ZeroArea>;

// Polls the stop once per 2^20 units of work (triangles, vertices, spheres), so that baking a
// 10 M-triangle mesh (about a second) still ends within milliseconds of a stop (issue 17,
// "stops are prompt everywhere"); a relaxed load per million units costs nothing measurable.
class WorkPoll {
  public:
    explicit WorkPoll(const StopToken* stop) : m_stop(stop) {}
    void done(std::size_t units = 1) {
        m_units += units;
        if (m_units < k_every) return;
        m_units = 0;
        if (m_stop) m_stop->check();
    }

  private:
    static constexpr std::size_t k_every = std::size_t{1} << 20;
    const StopToken* m_stop;
    std::size_t m_units = 0;
};

// The triangles without the degenerate ones. A polygon's own triangulation can end with a
// zero-area ear when vertices lie on one edge (a square with an edge midpoint), which is dropped
// without a word since the outline itself is fine; a mesh's are counted in `tally`.
std::vector<std::uint32_t> proper_triangles(const ShapeDesc& shape, const std::string& key,
                                            ZeroAreaTally& tally, WorkPoll& poll) {
    std::vector<std::uint32_t> out;
    std::size_t skipped = 0;
    const std::size_t count = shape.indices.size() / 3;
    for (std::size_t i = 0; i < count; ++i) {
        poll.done();
        const std::uint32_t* tri = &shape.indices[3 * i];
        if (is_degenerate(shape.vertices, tri)) {
            ++skipped;
            continue;
        }
        out.insert(out.end(), tri, tri + 3);
    }
    if (skipped > 0 && shape.kind == ShapeKind::mesh)
        tally.emplace(key, ZeroArea{shape.loc, skipped, count});
    return out;
}

// One warning for the whole scene, naming each mesh by where the scene writes it (its
// file:line:col; a glTF file's meshes by the file): 98 meshes once gave 98 identical lines
// that named internal triangle indices.
void zero_area_warning(const ZeroAreaTally& tally, std::vector<std::string>& warnings) {
    if (tally.empty()) return;
    // Ordered by position in the scene (file, line, column) for a stable message.
    std::map<std::tuple<std::string, int, int>, ZeroArea> by_place;
    std::size_t skipped = 0;
    for (const auto& [key, z] : tally) {
        ZeroArea& p = by_place[{z.loc.file, z.loc.line, z.loc.column}];
        p.loc = z.loc;
        p.skipped += z.skipped;
        p.total += z.total;
        skipped += z.skipped;
    }
    auto counts = [](const ZeroArea& z) {
        return std::to_string(z.skipped) + " of " + std::to_string(z.total) + " triangles";
    };
    if (by_place.size() == 1) {
        const ZeroArea& z = by_place.begin()->second;
        warnings.push_back(z.loc.to_string() + ": mesh: " + counts(z) +
                           " have zero area and are skipped (they can never be hit)");
        return;
    }
    constexpr std::size_t k_listed = 5;
    std::string list;
    std::size_t listed = 0;
    for (const auto& [place, z] : by_place) {
        (void)place;
        if (listed++ == k_listed) break;
        list += (list.empty() ? "" : "; ") + z.loc.to_string() + " (" + counts(z) + ")";
    }
    if (by_place.size() > k_listed)
        list += "; and " + std::to_string(by_place.size() - k_listed) + " more";
    warnings.push_back(std::to_string(skipped) + " triangles have zero area and are skipped " +
                       "(they can never be hit), in " + std::to_string(by_place.size()) +
                       " meshes: " + list);
}

// Adds one shape to `set` with its transform baked in, in double before rounding to float.
// Returns false when the shape needs an instance instead (a sphere under a non-similarity
// transform is an ellipsoid, which only its own object space can describe).
bool add_baked(GeometrySet& set, const ShapeDesc& shape, const Mat4d& object_to_render,
               const std::string& key, ZeroAreaTally& zero_area, WorkPoll& poll) {
    const Mat4d normal_matrix = object_to_render.inverse();
    switch (shape.kind) {
    case ShapeKind::sphere: {
        double scale = 1.0;
        if (!is_similarity(object_to_render, scale)) return false;
        if (is_sphere_array(shape)) {
            // Each sphere of the array becomes a record of the same user geometry as single
            // spheres, so the same exact double-precision sphere test intersects it
            // (user_geometry.cpp) and one Embree geometry holds them all, one primitive each.
            const std::size_t need = set.spheres.size() + shape.vertices.size();
            if (set.spheres.capacity() < need) // geometric growth: many small arrays stay linear
                set.spheres.reserve(std::max(need, 2 * set.spheres.capacity()));
            for (std::size_t i = 0; i < shape.vertices.size(); ++i) {
                poll.done();
                set.spheres.push_back(
                    SphereRecord{transform_point(object_to_render, shape.vertices[i]),
                                 shape.uvs[i] * scale, shape.material});
                set.spheres.back().visibility = shape.visibility;
            }
            return true;
        }
        set.spheres.push_back(SphereRecord{transform_point(object_to_render, shape.center),
                                           shape.radius * scale, shape.material});
        set.spheres.back().visibility = shape.visibility;
        set.spheres.back().graze_tolerance = shape.graze_tolerance * scale * scale;
        return true;
    }
    case ShapeKind::plane: {
        const Vec3d n = transform_normal(normal_matrix, shape.normal).normalized();
        set.planes.push_back(
            PlaneRecord{transform_point(object_to_render, shape.point), n, shape.material});
        set.planes.back().visibility = shape.visibility;
        return true;
    }
    case ShapeKind::polygon:
    case ShapeKind::mesh: {
        MeshRecord mesh;
        mesh.material = shape.material;
        mesh.visibility = shape.visibility;
        // A subdivision cage is refined here, in object space, once per shape (stage: commit).
        SubdividedMesh refined;
        if (shape.subdivision) refined = subdivide(shape.vertices, shape.uvs, *shape.subdivision);
        const bool sub = shape.subdivision.has_value();
        mesh.indices =
            sub ? std::move(refined.indices) : proper_triangles(shape, key, zero_area, poll);
        if (mesh.indices.empty()) return true; // nothing left to hit
        for (const Vec3d& v : sub ? refined.positions : shape.vertices) {
            poll.done();
            mesh.vertices.push_back(to_float(transform_point(object_to_render, v)));
        }
        for (const Vec3d& n : sub ? refined.normals : shape.normals) {
            poll.done();
            mesh.normals.push_back(to_float(transform_normal(normal_matrix, n).normalized()));
        }
        poll.done(sub ? refined.uvs.size() : shape.uvs.size());
        for (const double uv : sub ? refined.uvs : shape.uvs)
            mesh.uvs.push_back(static_cast<float>(uv));
        if (!sub)
            for (std::size_t i = 0; i + 2 < shape.colors.size(); i += 3)
                mesh.colors.emplace_back(static_cast<float>(shape.colors[i]),
                                         static_cast<float>(shape.colors[i + 1]),
                                         static_cast<float>(shape.colors[i + 2]));
        set.meshes.push_back(std::move(mesh));
        return true;
    }
    case ShapeKind::box:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
    case ShapeKind::disc:
    case ShapeKind::torus:
    case ShapeKind::prism: // an extruded outline, a glyph solid (validate_solid.cpp)
    case ShapeKind::quadric:
    case ShapeKind::poly:
    case ShapeKind::superellipsoid:
    case ShapeKind::lathe: {
        // Any affine transform: the solid carries it and is intersected in its own space.
        SolidRecord solid{shape.solid, shape.material};
        solid.visibility = shape.visibility;
        solid.shape.to_render = object_to_render;
        solid.shape.to_object = normal_matrix;
        set.solids.push_back(solid);
        return true;
    }
    case ShapeKind::text:
        // One Embree primitive per glyph: the BVH culls by each glyph's own box, so a ray near
        // a long string tests only the glyphs it passes, never the whole outline.
        for (SolidShape& g : text_glyph_solids(shape, object_to_render)) {
            set.solids.push_back(SolidRecord{std::move(g), shape.material});
            set.solids.back().visibility = shape.visibility;
        }
        return true;
    case ShapeKind::csg:
        add_csg(set, shape, object_to_render);
        return true;
    case ShapeKind::instance:
        return false;
    }
    return false;
}

// numerics.md §0 item 5 and §7 case 7: a shape smaller than ~1e3 float ulps of its distance
// from the camera cannot be resolved in float, whatever the offsets do.
void check_precision(const ShapeDesc& shape, const Mat4d& to_render,
                     std::vector<std::string>& warnings) {
    if (shape.kind != ShapeKind::sphere || is_sphere_array(shape)) return;
    const Vec3d centre = transform_point(to_render, shape.center);
    double scale = 1.0;
    if (!is_similarity(to_render, scale)) scale = 1.0;
    const float distance = static_cast<float>(max_abs_component(centre));
    const double ulp = std::nextafter(distance, INFINITY) - distance;
    if (shape.radius * scale < 1e3 * ulp)
        warnings.push_back(shape.loc.to_string() + ": sphere of radius " +
                           std::to_string(shape.radius * scale) + " is below 1000 float ulps of " +
                           "its distance from the camera; expect precision artefacts");
}

} // namespace

RenderGeometry build_render_geometry(const SceneDesc& scene, const Vec3d& render_origin,
                                     const StopToken* stop) {
    RenderGeometry out;
    ZeroAreaTally zero_area;
    WorkPoll poll(stop);
    // One prototype, in object space, per definition and the material and visibility that its
    // instances give it: instances that differ in neither share one Embree scene, and a
    // definition no instance places costs nothing.
    std::map<std::tuple<std::uint32_t, std::int64_t, std::uint8_t>, std::uint32_t> prototypes;
    auto prototype_for = [&](const ShapeDesc& instance) {
        const std::int64_t material = instance.material_given ? instance.material : -1;
        const auto key = std::make_tuple(instance.definition, material, instance.visibility);
        if (auto it = prototypes.find(key); it != prototypes.end()) return it->second;
        GeometrySet proto;
        const auto& parts = scene.definitions[instance.definition].shapes;
        for (std::size_t j = 0; j < parts.size(); ++j) {
            ShapeDesc shape = parts[j];
            // The instance's material fills the parts that name none (docs "instance").
            if (instance.material_given) inherit_material(shape, instance.material);
            shape.visibility &= instance.visibility;
            // Validation rejected spheres that a definition's transform would make ellipsoids.
            add_baked(proto, shape, shape.transform,
                      "d" + std::to_string(instance.definition) + "/" + std::to_string(j),
                      zero_area, poll);
        }
        const auto index = static_cast<std::uint32_t>(out.prototypes.size());
        out.prototypes.push_back(std::move(proto));
        prototypes.emplace(key, index);
        return index;
    };
    // Records added since `counts` belong to shape `index` (the objectId AOV).
    auto mark = [&out](const std::array<std::size_t, 5>& counts, std::uint32_t index) {
        GeometrySet& t = out.top;
        for (std::size_t i = counts[0]; i < t.spheres.size(); ++i) t.spheres[i].shape_index = index;
        for (std::size_t i = counts[1]; i < t.planes.size(); ++i) t.planes[i].shape_index = index;
        for (std::size_t i = counts[2]; i < t.solids.size(); ++i) t.solids[i].shape_index = index;
        for (std::size_t i = counts[3]; i < t.meshes.size(); ++i) t.meshes[i].shape_index = index;
        for (std::size_t i = counts[4]; i < t.csgs.size(); ++i) t.csgs[i].shape_index = index;
    };
    for (std::size_t index = 0; index < scene.shapes.size(); ++index) {
        const ShapeDesc& shape = scene.shapes[index];
        poll.done();
        const auto shape_index = static_cast<std::uint32_t>(index);
        const std::string key = "s" + std::to_string(index);
        const Mat4d to_render = render_transform(shape.transform, render_origin);
        check_precision(shape, to_render, out.warnings);
        const std::array<std::size_t, 5> counts = {out.top.spheres.size(), out.top.planes.size(),
                                                   out.top.solids.size(), out.top.meshes.size(),
                                                   out.top.csgs.size()};
        if (shape.kind == ShapeKind::instance) {
            out.instances.push_back(InstanceRecord{prototype_for(shape), to_render, shape_index});
        } else if (add_baked(out.top, shape, to_render, key, zero_area, poll)) {
            mark(counts, shape_index);
        } else {
            // A non-uniformly scaled sphere: its own prototype, placed by an instance.
            GeometrySet proto;
            ShapeDesc local = shape;
            local.transform = Mat4d();
            add_baked(proto, local, local.transform, key, zero_area, poll);
            out.instances.push_back(InstanceRecord{
                static_cast<std::uint32_t>(out.prototypes.size()), to_render, shape_index});
            out.prototypes.push_back(std::move(proto));
        }
    }
    zero_area_warning(zero_area, out.warnings);
    return out;
}

AccelOptions accel_options_for(const QualityDesc& quality) {
    AccelOptions o;
    o.quality = quality.build == BvhQuality::low    ? BuildQuality::low
                : quality.build == BvhQuality::high ? BuildQuality::high
                                                    : BuildQuality::medium;
    o.robust = quality.robust;
    o.float_analytic = quality.float_analytic;
    return o;
}

std::unique_ptr<RenderScene> build_render_scene(const SceneDesc& scene,
                                                const PluginRegistry& registry,
                                                const AccelOptions& options,
                                                const std::string& ocio_config) {
    auto rs = std::make_unique<RenderScene>();
    rs->image = scene.image;
    rs->quality = scene.quality;
    // Scene colours into the rendering space, once here (docs/colour.md).
    SceneColours colours(ocio_config);
    rs->background = colours.to_rendering(scene.background, scene.colorspace, scene.colorspace_loc);
    rs->render_origin = scene.camera.position;
    rs->camera = std::make_unique<Camera>(scene.camera, scene.image.width, scene.image.height,
                                          rs->render_origin);
    const CreateContext context{rs->render_origin,
                                std::filesystem::path(scene.file).parent_path().string(),
                                ocio_config,
                                &rs->warnings,
                                options.stop,
                                options.texture_cache_bytes,
                                ""}; // the user's texture cache
    if (options.stop) options.stop->check();
    ShadingObjects shading = instantiate_plugins(scene, registry, context, &colours);
    // Plugins convert their textures into the cache while they are created: look again after.
    if (options.stop) options.stop->check();
    rs->materials = std::move(shading.materials);
    for (const PluginDesc& m : scene.materials) rs->material_names.push_back(m.name);
    rs->lights = std::move(shading.lights);
    rs->integrator = std::move(shading.integrator);
    rs->sky = std::move(shading.sky);
    rs->fog = scene.fog;
    if (rs->fog)
        rs->fog->color =
            colours.to_rendering(rs->fog->color, scene.colorspace, scene.colorspace_loc);
    for (const auto& m : rs->materials) {
        rs->has_transmission = rs->has_transmission || (m && m->transmits());
        rs->uses_differentials = rs->uses_differentials || (m && m->uses_differentials());
    }

    if (options.stop) {
        // The geometry records are about the size of the shapes' arrays (meshes are copied in
        // float, spheres arrays as records): asked of --max-memory before they are made.
        long long bytes = 0;
        for (const ShapeDesc& shape : scene.shapes)
            bytes += static_cast<long long>(shape.vertices.size() * sizeof(shape.vertices[0]) +
                                            shape.indices.size() * sizeof(shape.indices[0]));
        options.stop->reserve(bytes);
    }
    RenderGeometry geometry = build_render_geometry(scene, rs->render_origin, options.stop);
    auto mark = [&](GeometrySet& set) {
        auto transmits = [&](std::uint32_t m) { return rs->materials[m]->transmits(); };
        // Only shapes whose material reads uv compute it at every hit.
        auto uses_uv = [&](std::uint32_t m) { return rs->materials[m]->uses_uv(); };
        // ... and ∂p/∂u, ∂p/∂v only where it filters a texture by the pixel footprint.
        auto filters = [&](std::uint32_t m) { return rs->materials[m]->uses_differentials(); };
        for (SphereRecord& s : set.spheres) {
            s.transmissive = transmits(s.material);
            s.needs_uv = uses_uv(s.material);
            s.needs_differentials = s.needs_uv && filters(s.material);
        }
        for (PlaneRecord& p : set.planes) {
            p.transmissive = transmits(p.material);
            p.needs_uv = uses_uv(p.material);
            p.needs_differentials = p.needs_uv && filters(p.material);
        }
        for (MeshRecord& m : set.meshes) {
            m.transmissive = transmits(m.material);
            m.needs_differentials = filters(m.material);
        }
        for (SolidRecord& s : set.solids) {
            s.transmissive = transmits(s.material);
            s.needs_uv = uses_uv(s.material);
        }
        for (CsgRecord& c : set.csgs)
            for (const CsgLeaf& leaf : c.tree.leaves())
                c.transmissive = c.transmissive || (!leaf.clip_only && transmits(leaf.material));
    };
    mark(geometry.top);
    for (GeometrySet& proto : geometry.prototypes) mark(proto);
    rs->warnings.insert(rs->warnings.end(), geometry.warnings.begin(), geometry.warnings.end());
    rs->accel =
        std::make_unique<AccelScene>(options, std::move(geometry.top),
                                     std::move(geometry.prototypes), std::move(geometry.instances));
    // The camera sits at the render-space origin; glass around it is where its rays start.
    if (rs->has_transmission) rs->camera_media = rs->accel->solids_containing(Vec3d(0.0));
    return rs;
}

} // namespace glint
