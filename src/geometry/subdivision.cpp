#include "glint/geometry/subdivision.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/sdc/crease.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace glint {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// Far reports errors through one process-wide callback without a user pointer; the messages go
// to the collector of the thread that is building a refiner, if any (thread_local, so two scenes
// built at once do not mix their messages).
thread_local std::vector<std::string>* t_far_errors = nullptr;

void collect_far_error(Far::ErrorType, const char* message) {
    if (t_far_errors) t_far_errors->push_back(message ? message : "(no message)");
}

// Collects Far errors for its lifetime.
class FarErrorScope {
  public:
    explicit FarErrorScope(std::vector<std::string>& sink) : m_previous(t_far_errors) {
        Far::SetErrorCallback(collect_far_error);
        t_far_errors = &sink;
    }
    ~FarErrorScope() { t_far_errors = m_previous; }
    FarErrorScope(const FarErrorScope&) = delete;
    FarErrorScope& operator=(const FarErrorScope&) = delete;

  private:
    std::vector<std::string>* m_previous;
};

// A primvar OpenSubdiv refines: N doubles (positions, uvs), with the Clear/AddWithWeight
// interface PrimvarRefiner expects (far_tutorial_1_1).
template <int N> struct Primvar {
    double v[N];
    void Clear(void* = nullptr) {
        for (double& x : v) x = 0.0;
    }
    void AddWithWeight(const Primvar& src, float weight) {
        for (int i = 0; i < N; ++i) v[i] += static_cast<double>(weight) * src.v[i];
    }
};
using Point = Primvar<3>;
using Uv = Primvar<2>;

struct FarTopology {
    std::vector<int> face_sizes;
    std::vector<int> face_indices;
    std::vector<int> crease_pairs;
    std::vector<float> crease_weights;
    std::vector<int> corner_vertices;
    std::vector<float> corner_weights;
    Far::TopologyDescriptor descriptor;
};

void describe(FarTopology& t, std::size_t vertex_count, const SubdivisionDesc& desc) {
    t.face_sizes.assign(desc.face_sizes.begin(), desc.face_sizes.end());
    t.face_indices.assign(desc.face_indices.begin(), desc.face_indices.end());
    for (const SubdivisionCrease& c : desc.creases) {
        t.crease_pairs.push_back(static_cast<int>(c.a));
        t.crease_pairs.push_back(static_cast<int>(c.b));
        t.crease_weights.push_back(static_cast<float>(c.sharpness));
    }
    for (const SubdivisionCorner& c : desc.corners) {
        t.corner_vertices.push_back(static_cast<int>(c.vertex));
        t.corner_weights.push_back(static_cast<float>(c.sharpness));
    }
    Far::TopologyDescriptor& d = t.descriptor;
    d.numVertices = static_cast<int>(vertex_count);
    d.numFaces = static_cast<int>(t.face_sizes.size());
    d.numVertsPerFace = t.face_sizes.data();
    d.vertIndicesPerFace = t.face_indices.data();
    d.numCreases = static_cast<int>(t.crease_weights.size());
    d.creaseVertexIndexPairs = t.crease_pairs.data();
    d.creaseWeights = t.crease_weights.data();
    d.numCorners = static_cast<int>(t.corner_weights.size());
    d.cornerVertexIndices = t.corner_vertices.data();
    d.cornerWeights = t.corner_weights.data();
}

std::unique_ptr<Far::TopologyRefiner> make_refiner(std::size_t vertex_count,
                                                   const SubdivisionDesc& desc,
                                                   std::vector<std::string>& errors) {
    FarTopology topology;
    describe(topology, vertex_count, desc);
    Sdc::Options options;
    switch (desc.boundary) {
    case SubdivisionBoundary::none:
        options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_NONE);
        break;
    case SubdivisionBoundary::edge_only:
        options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
        break;
    case SubdivisionBoundary::edge_and_corner:
        options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
        break;
    }
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options factory_options(
        desc.scheme == SubdivisionScheme::loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, options);
    factory_options.validateFullTopology = true;
    FarErrorScope scope(errors);
    std::unique_ptr<Far::TopologyRefiner> refiner(
        Factory::Create(topology.descriptor, factory_options));
    if (!refiner && errors.empty()) errors.push_back("OpenSubdiv rejected the cage");
    return refiner;
}

// The normal of face `fv` at its corner k from the two face edges meeting there (counter-
// clockwise faces give the outward normal); not normalised, zero when they are parallel.
Vec3d corner_normal(const std::vector<Vec3d>& positions, Far::ConstIndexArray fv, int k) {
    const int m = fv.size();
    const Vec3d& p = positions[fv[k]];
    return (positions[fv[(k + 1) % m]] - p).cross(positions[fv[(k + m - 1) % m]] - p);
}

} // namespace

std::uint64_t subdivided_triangle_count(const SubdivisionDesc& desc, int level) {
    std::uint64_t count = 0;
    for (const std::uint32_t n : desc.face_sizes) {
        if (level == 0)
            count += n - 2;
        else if (desc.scheme == SubdivisionScheme::loop)
            count += std::uint64_t(1) << (2 * level); // 4^level per triangle
        else
            count += 2ull * n * (std::uint64_t(1) << (2 * (level - 1))); // n quads, 4^(l−1) each
    }
    return count;
}

std::vector<std::string> check_subdivision_cage(std::size_t vertex_count,
                                                const SubdivisionDesc& desc) {
    std::vector<std::string> problems;
    auto refiner = make_refiner(vertex_count, desc, problems);
    if (!refiner) return problems;
    const Far::TopologyLevel& base = refiner->GetLevel(0);
    for (int e = 0; e < base.GetNumEdges(); ++e) {
        if (!base.IsEdgeNonManifold(e)) continue;
        const auto v = base.GetEdgeVertices(e);
        const std::string edge = "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ")";
        const int faces = base.GetEdgeFaces(e).size();
        if (v[0] == v[1]) {
            const std::string problem = "degenerate edge " + edge +
                                        ": a face repeats a vertex (expected distinct vertices "
                                        "along every face)";
            // Far makes one edge (v, v) per repetition; one report per vertex is enough.
            if (std::find(problems.begin(), problems.end(), problem) == problems.end())
                problems.push_back(problem);
        } else if (faces > 2)
            problems.push_back("non-manifold edge " + edge + ": " + std::to_string(faces) +
                               " faces share it (expected at most 2)");
        else
            problems.push_back("non-manifold edge " + edge +
                               ": its faces run along it in the same direction (expected "
                               "consistent winding)");
    }
    for (int v = 0; v < base.GetNumVertices(); ++v) {
        if (!base.IsVertexNonManifold(v) || base.GetVertexEdges(v).size() == 0) continue;
        // Vertices on a non-manifold edge are reported with the edge.
        bool on_bad_edge = false;
        for (const int e : base.GetVertexEdges(v)) on_bad_edge |= base.IsEdgeNonManifold(e);
        if (!on_bad_edge)
            problems.push_back("non-manifold vertex " + std::to_string(v) +
                               " (expected its faces to form one fan)");
    }
    return problems;
}

SubdividedMesh subdivide(const std::vector<Vec3d>& vertices, const std::vector<double>& uvs,
                         const SubdivisionDesc& desc, const SubdivideOptions& options) {
    std::vector<std::string> errors;
    auto refiner = make_refiner(vertices.size(), desc, errors);
    const int level = desc.level;
    if (refiner && level > 0) {
        FarErrorScope scope(errors);
        Far::TopologyRefiner::UniformOptions uniform(level);
        uniform.fullTopologyInLastLevel = true; // edges of the last level, for limit tangents
        refiner->RefineUniform(uniform);
    }
    if (!refiner || !errors.empty())
        throw Error(ErrorKind::scene, desc.loc,
                    desc.subject + ": OpenSubdiv: " + (errors.empty() ? "failed" : errors.front()));

    // Positions (and uvs) level by level (PrimvarRefiner::Interpolate), then to the limit.
    const int total = refiner->GetNumVerticesTotal();
    std::vector<Point> points(static_cast<std::size_t>(total));
    for (std::size_t i = 0; i < vertices.size(); ++i)
        points[i] = Point{{vertices[i].x, vertices[i].y, vertices[i].z}};
    const bool has_uvs = !uvs.empty();
    std::vector<Uv> uv_points(has_uvs ? static_cast<std::size_t>(total) : 0);
    for (std::size_t i = 0; has_uvs && i < vertices.size(); ++i)
        uv_points[i] = Uv{{uvs[2 * i], uvs[2 * i + 1]}};
    Far::PrimvarRefiner primvar(*refiner);
    Point* src = points.data();
    Uv* uv_src = uv_points.data();
    for (int l = 1; l <= level; ++l) {
        Point* dst = src + refiner->GetLevel(l - 1).GetNumVertices();
        primvar.Interpolate(l, src, dst);
        src = dst;
        if (has_uvs) {
            Uv* uv_dst = uv_src + refiner->GetLevel(l - 1).GetNumVertices();
            primvar.Interpolate(l, uv_src, uv_dst);
            uv_src = uv_dst;
        }
    }
    const Far::TopologyLevel& last = refiner->GetLevel(level);
    const auto n = static_cast<std::size_t>(last.GetNumVertices());
    std::vector<Point> limit(n), tangent1(n), tangent2(n);
    primvar.Limit(src, limit, tangent1, tangent2);

    SubdividedMesh out;
    out.positions.resize(n);
    out.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.positions[i] = Vec3d(limit[i].v[0], limit[i].v[1], limit[i].v[2]);
        const Vec3d t1(tangent1[i].v[0], tangent1[i].v[1], tangent1[i].v[2]);
        const Vec3d t2(tangent2[i].v[0], tangent2[i].v[1], tangent2[i].v[2]);
        const Vec3d normal = t1.cross(t2);
        out.normals[i] = normal.length() > 0.0 ? normal / normal.length() : Vec3d(0.0);
    }
    if (has_uvs) {
        std::vector<Uv> uv_limit(n);
        primvar.Limit(uv_src, uv_limit);
        out.uvs.resize(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            out.uvs[2 * i] = uv_limit[i].v[0];
            out.uvs[2 * i + 1] = uv_limit[i].v[1];
        }
    }

    // Degenerate tangents (rare: a sharp corner of a collapsed face) leave a zero normal; use
    // the faces around the vertex instead.
    for (std::size_t i = 0; i < n; ++i) {
        if (out.normals[i].length() > 0.0) continue;
        Vec3d sum(0.0);
        for (const int f : last.GetVertexFaces(static_cast<int>(i)))
            sum += corner_normal(out.positions, last.GetFaceVertices(f), 0);
        out.normals[i] = sum.length() > 0.0 ? sum / sum.length() : Vec3d(0.0, 0.0, 1.0);
    }

    // On an infinitely sharp crease or corner the limit surface has a different tangent plane on
    // each side, which one vertex normal cannot carry: such vertices get a copy per face with
    // that face's own normal at the corner (its edges there, on the limit surface; O(h) from the
    // one-sided limit normal), so a sharp edge shades sharp.
    std::vector<char> sharp(n, 0);
    for (int e = 0; e < last.GetNumEdges(); ++e) {
        if (last.IsEdgeBoundary(e) || !Sdc::Crease::IsInfinite(last.GetEdgeSharpness(e))) continue;
        const auto ev = last.GetEdgeVertices(e);
        sharp[ev[0]] = sharp[ev[1]] = 1;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (Sdc::Crease::IsInfinite(last.GetVertexSharpness(static_cast<int>(i)))) sharp[i] = 1;

    // Faces -> triangles: quads split along (0, 2), other polygons fanned from their first vertex
    // (only level-0 Catmull–Clark cages have them; Loop levels are all triangles).
    out.face_count = static_cast<std::size_t>(last.GetNumFaces());
    out.indices.reserve(3 * subdivided_triangle_count(desc, level));
    std::vector<std::uint32_t> corner;
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        // With boundary `none` OpenSubdiv tags the faces on the boundary as holes: their
        // vertices support the interior faces' limit surface, but they have none of their own.
        if (last.IsFaceHole(f)) continue;
        const auto fv = last.GetFaceVertices(f);
        corner.assign(fv.begin(), fv.end());
        for (int k = 0; k < fv.size(); ++k) {
            if (!sharp[fv[k]]) continue;
            const Vec3d normal = corner_normal(out.positions, fv, k);
            if (normal.length() == 0.0) continue;
            corner[k] = static_cast<std::uint32_t>(out.positions.size());
            out.positions.push_back(out.positions[fv[k]]);
            out.normals.push_back(normal.normalized());
            if (has_uvs) {
                out.uvs.push_back(out.uvs[2 * fv[k]]);
                out.uvs.push_back(out.uvs[2 * fv[k] + 1]);
            }
        }
        for (std::size_t k = 1; k + 1 < corner.size(); ++k) {
            out.indices.push_back(corner[0]);
            out.indices.push_back(corner[k]);
            out.indices.push_back(corner[k + 1]);
        }
    }

    if (options.keep_control_points) {
        out.control_points.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            out.control_points[i] = Vec3d(src[i].v[0], src[i].v[1], src[i].v[2]);
        for (int e = 0; e < last.GetNumEdges(); ++e) {
            const auto ev = last.GetEdgeVertices(e);
            out.edges.push_back(static_cast<std::uint32_t>(ev[0]));
            out.edges.push_back(static_cast<std::uint32_t>(ev[1]));
        }
    }
    return out;
}

} // namespace glint
