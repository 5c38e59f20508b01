#include "mesh_subdivision.h"

#include "number_tuples.h"

#include "glint/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace glint {

namespace {

// A vertex index read from `item`, reported when it is not an integer in [0, vertex_count).
std::optional<std::uint32_t> read_index(const ir::Node& item, const std::string& subject,
                                        std::size_t vertex_count, Diagnostics& diagnostics) {
    auto index = read_number(item, subject, diagnostics);
    if (!index) return std::nullopt;
    if (std::floor(*index) != *index || *index < 0 || *index >= static_cast<double>(vertex_count)) {
        diagnostics.error(item.loc, subject +
                                        ": vertex index out of range (expected an integer "
                                        "in [0, " +
                                        std::to_string(vertex_count) + "), got " + item.scalar +
                                        ")");
        return std::nullopt;
    }
    return static_cast<std::uint32_t>(*index);
}

const char* scheme_names = "catmull-clark, loop";

std::optional<SubdivisionScheme> parse_scheme(const std::string& s) {
    if (s == "catmull-clark") return SubdivisionScheme::catmull_clark;
    if (s == "loop") return SubdivisionScheme::loop;
    return std::nullopt;
}

std::optional<SubdivisionBoundary> parse_boundary(const std::string& s) {
    if (s == "none") return SubdivisionBoundary::none;
    if (s == "edge-only") return SubdivisionBoundary::edge_only;
    if (s == "edge-and-corner") return SubdivisionBoundary::edge_and_corner;
    return std::nullopt;
}

// A required sharpness in [0, 10] (OpenSubdiv: 10 and above is infinitely sharp).
std::optional<double> read_sharpness(ObjectReader& r) {
    if (!r.has("sharpness")) {
        r.error("sharpness", "missing (expected a number in [0, 10]; 10 is infinitely sharp)");
        return std::nullopt;
    }
    const std::size_t before = r.diagnostics().list().size();
    const double s = r.number("sharpness", 0.0, 0.0, k_max_sharpness);
    if (r.diagnostics().list().size() != before) return std::nullopt;
    return s;
}

// `creases: [{edge: [i, j], sharpness: s}, ...]`; every edge must be an edge of the cage.
void read_creases(ObjectReader& mesh, std::size_t vertex_count,
                  const std::set<std::pair<std::uint32_t, std::uint32_t>>& edges,
                  SubdivisionDesc& desc) {
    const ir::Node* list = mesh.get("creases");
    if (!list) return;
    if (list->kind != ir::NodeKind::sequence) {
        mesh.error("creases", "not a list (expected a list of {edge: [i, j], sharpness: s}, got " +
                                  list->describe() + ")");
        return;
    }
    for (std::size_t i = 0; i < list->items.size(); ++i) {
        ObjectReader r(*list->items[i], mesh.subject("creases") + "[" + std::to_string(i) + "]",
                       mesh.diagnostics());
        if (!r.is_map()) continue;
        const ir::Node* edge = r.get("edge");
        const auto sharpness = read_sharpness(r);
        std::optional<std::uint32_t> a, b;
        if (!edge) {
            r.error("edge", "missing (expected [i, j], two vertex indices)");
        } else if (edge->kind != ir::NodeKind::sequence || edge->items.size() != 2) {
            r.error("edge", "not an edge (expected [i, j], two vertex indices, got " +
                                edge->describe() + ")");
        } else {
            a = read_index(*edge->items[0], r.subject("edge"), vertex_count, r.diagnostics());
            b = read_index(*edge->items[1], r.subject("edge"), vertex_count, r.diagnostics());
            if (a && b && !edges.count({std::min(*a, *b), std::max(*a, *b)})) {
                r.error("edge", "not an edge of the cage (expected two vertices adjacent in a "
                                "face, got " +
                                    std::to_string(*a) + " and " + std::to_string(*b) + ")");
                a.reset();
            }
        }
        r.finish();
        if (a && b && sharpness) desc.creases.push_back({*a, *b, *sharpness});
    }
}

// `corners: [{vertex: i, sharpness: s}, ...]`.
void read_corners(ObjectReader& mesh, std::size_t vertex_count, SubdivisionDesc& desc) {
    const ir::Node* list = mesh.get("corners");
    if (!list) return;
    if (list->kind != ir::NodeKind::sequence) {
        mesh.error("corners", "not a list (expected a list of {vertex: i, sharpness: s}, got " +
                                  list->describe() + ")");
        return;
    }
    for (std::size_t i = 0; i < list->items.size(); ++i) {
        ObjectReader r(*list->items[i], mesh.subject("corners") + "[" + std::to_string(i) + "]",
                       mesh.diagnostics());
        if (!r.is_map()) continue;
        std::optional<std::uint32_t> vertex;
        if (const ir::Node* v = r.get("vertex"))
            vertex = read_index(*v, r.subject("vertex"), vertex_count, r.diagnostics());
        else
            r.error("vertex", "missing (expected a vertex index)");
        const auto sharpness = read_sharpness(r);
        r.finish();
        if (vertex && sharpness) desc.corners.push_back({*vertex, *sharpness});
    }
}

// `subdivision: {scheme, level}` or `{scheme, adaptive: {pixel_tolerance}}`.
bool read_subdivision_map(ObjectReader& mesh, const ir::Node& node, SubdivisionDesc& desc) {
    ObjectReader r(node, mesh.subject("subdivision"), mesh.diagnostics());
    if (!r.is_map()) return false;
    const std::size_t before = r.diagnostics().list().size();
    desc.loc = node.loc;
    desc.subject = mesh.subject("subdivision");
    const std::string scheme = r.string("scheme", "catmull-clark");
    if (auto s = parse_scheme(scheme))
        desc.scheme = *s;
    else
        r.error("scheme",
                "unknown scheme \"" + scheme + "\" (expected one of: " + scheme_names + ")");
    const bool has_level = r.has("level");
    const ir::Node* adaptive = r.get("adaptive");
    if (has_level && adaptive) {
        r.error("adaptive", "not allowed with \"level\" (expected either a fixed level or "
                            "adaptive: {pixel_tolerance: P})");
    } else if (has_level) {
        desc.level = r.integer("level", 0, 0, k_max_subdivision_level);
    } else if (adaptive) {
        ObjectReader a(*adaptive, r.subject("adaptive"), r.diagnostics());
        if (a.is_map()) {
            if (!a.has("pixel_tolerance"))
                a.error("pixel_tolerance", "missing (expected a number of pixels > 0)");
            desc.pixel_tolerance = a.positive_number("pixel_tolerance", 1.0, 1e6);
            a.finish();
        }
    } else {
        r.error("level", "missing (expected level: N, an integer in [0, " +
                             std::to_string(k_max_subdivision_level) +
                             "], or adaptive: {pixel_tolerance: P})");
    }
    r.finish();
    return r.diagnostics().list().size() == before;
}

// The largest edge of the cage in pixels, seen through `to_world` by the scene's camera: edge
// length over the size of a pixel at the distance of the edge's midpoint from the camera
// (2·d·tan(fov/2)/height for perspective, view height/height for orthographic), the distance
// taken as at least half the edge (a camera touching the surface).
// The smaller side of a cylinder camera's pixel at distance d (camera_cylinder.h): the angle
// per pixel times d around the axis; along it |up| or |right| per image, at unit distance
// (types 1, 2) or in world units (types 3, 4).
double cylinder_pixel(const CameraDesc& cam, double d, const ImageDesc& image) {
    if (!cam.vectors) return 0.0;
    const bool vertical_axis = cam.cylinder == 1 || cam.cylinder == 3;
    const double around =
        d * radians(cam.angle_degrees) / (vertical_axis ? image.width : image.height);
    const double axis = vertical_axis ? cam.vectors->up.length() / image.height
                                      : cam.vectors->right.length() / image.width;
    return std::min(around, cam.cylinder <= 2 ? d * axis : axis);
}

// The smaller side of an angular camera's pixel at distance d (glint/render/camera_angular.h):
// d times the smaller angle per pixel across or up the image, as at the image's centre (the
// fisheye and ultra_wide_angle grow faster towards their edges; not measured).
double angular_pixel(const CameraDesc& cam, double d, const ImageDesc& image) {
    if (!cam.vectors) return 0.0;
    const double w = image.width, h = image.height;
    const double lr = cam.vectors->right.length(), lu = cam.vectors->up.length();
    const double a = radians(cam.angle_degrees);
    double across = 0.0, up = 0.0; // radians per pixel
    switch (cam.type) {
    case CameraType::fisheye:
        across = a * lr / w;
        up = a * lu / h;
        break;
    case CameraType::ultra_wide_angle:
        across = a / w;
        up = a * lu / lr / h;
        break;
    case CameraType::panoramic:
        across = k_pi / w;
        up = k_pi / h;
        break;
    case CameraType::spherical:
        across = a / w;
        up = radians(cam.vertical_angle_degrees) / h;
        break;
    default:
        return 0.0;
    }
    return d * std::min(across, up);
}

double largest_projected_edge(const std::vector<Vec3d>& vertices, const SubdivisionDesc& desc,
                              const Mat4d& to_world, const SceneDesc& scene) {
    std::vector<Vec3d> world;
    world.reserve(vertices.size());
    for (const Vec3d& v : vertices) world.push_back(transform_point(to_world, v));
    const CameraDesc& cam = scene.camera;
    const double rows = scene.image.height;
    // The view's half height over its distance (perspective), or its height (orthographic).
    double tan_half = std::tan(radians(cam.fov_degrees) / 2.0);
    double view_height = cam.height;
    if (cam.vectors) {
        tan_half = cam.vectors->up.length() / (2.0 * cam.vectors->direction.length());
        view_height = cam.vectors->up.length();
    }
    double largest = 0.0;
    std::size_t first = 0;
    for (const std::uint32_t n : desc.face_sizes) {
        for (std::uint32_t k = 0; k < n; ++k) {
            const Vec3d& a = world[desc.face_indices[first + k]];
            const Vec3d& b = world[desc.face_indices[first + (k + 1) % n]];
            const double length = (b - a).length();
            double pixel = view_height / rows;
            const double d = std::max(((a + b) * 0.5 - cam.position).length(), length / 2.0);
            if (cam.type == CameraType::perspective) pixel = 2.0 * d * tan_half / rows;
            if (cam.type == CameraType::cylinder) pixel = cylinder_pixel(cam, d, scene.image);
            if (is_angular(cam.type)) pixel = angular_pixel(cam, d, scene.image);
            if (pixel > 0.0) largest = std::max(largest, length / pixel);
        }
        first += n;
    }
    return largest;
}

// Level at which the largest projected edge, halved by every level, is below the tolerance.
int adaptive_level(double largest_pixels, double tolerance) {
    int level = 0;
    while (level < k_max_subdivision_level && largest_pixels > tolerance) {
        largest_pixels /= 2.0;
        ++level;
    }
    return level;
}

void check_budget(const SubdivisionDesc& desc, Diagnostics& diagnostics) {
    const std::uint64_t triangles = subdivided_triangle_count(desc, desc.level);
    if (triangles > k_max_subdivision_triangles)
        diagnostics.error(desc.loc, desc.subject + ": too many triangles at level " +
                                        std::to_string(desc.level) + " (expected at most " +
                                        std::to_string(k_max_subdivision_triangles) + ", got " +
                                        std::to_string(triangles) + ")");
}

void resolve(ShapeDesc& shape, const std::vector<Mat4d>& placements, const SceneDesc& scene,
             Diagnostics& diagnostics) {
    if (!shape.subdivision) return;
    SubdivisionDesc& desc = *shape.subdivision;
    if (desc.pixel_tolerance > 0.0) {
        double largest = 0.0;
        for (const Mat4d& m : placements)
            largest = std::max(largest, largest_projected_edge(shape.vertices, desc, m, scene));
        desc.level = adaptive_level(largest, desc.pixel_tolerance);
    }
    check_budget(desc, diagnostics);
}

} // namespace

void declare_mesh_subdivision_keys(ObjectReader& r) {
    for (const char* key : {"faces", "subdivision", "boundary", "creases", "corners"}) r.has(key);
}

bool read_mesh_faces(ObjectReader& r, std::size_t vertex_count,
                     std::vector<std::uint32_t>& face_sizes,
                     std::vector<std::uint32_t>& face_indices) {
    const ir::Node* faces = r.get("faces");
    if (!faces) return false;
    if (faces->kind != ir::NodeKind::sequence || NumberTuples(*faces).size() == 0) {
        r.error("faces", "missing or empty (expected a list of [i, j, k, ...] vertex indices)");
        return false;
    }
    const NumberTuples t(*faces);
    bool ok = true;
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Built only for a problem, or for yaml-cpp's nodes (read_number's subject).
        auto subject = [&] { return r.subject("faces") + "[" + std::to_string(i) + "]"; };
        if (t.length(i) < 3) {
            r.diagnostics().error(t.loc(i), subject() +
                                                ": not a face (expected a list of at least 3 "
                                                "vertex indices, got " +
                                                t.describe(i) + ")");
            ok = false;
            continue;
        }
        face_sizes.push_back(static_cast<std::uint32_t>(t.length(i)));
        for (std::size_t k = 0; k < t.length(i); ++k) {
            const auto index = t.number(i, k, subject, r.diagnostics());
            if (!index) {
                ok = false;
                continue;
            }
            if (std::floor(*index) != *index || *index < 0 ||
                *index >= static_cast<double>(vertex_count)) {
                // As read_index reports it.
                r.diagnostics().error(t.loc(i, k), subject() +
                                                       ": vertex index out of range (expected "
                                                       "an integer in [0, " +
                                                       std::to_string(vertex_count) + "), got " +
                                                       t.text(i, k) + ")");
                ok = false;
                continue;
            }
            face_indices.push_back(static_cast<std::uint32_t>(*index));
        }
    }
    return ok;
}

void finish_mesh_topology(ObjectReader& r, ShapeDesc& shape, const char* faces_key,
                          std::vector<std::uint32_t> face_sizes,
                          std::vector<std::uint32_t> face_indices) {
    const ir::Node* subdivision = r.get("subdivision");
    if (!subdivision) {
        for (const char* key : {"boundary", "creases", "corners"})
            if (r.get(key))
                r.error(key, "only used with subdivision (expected a subdivision key, or no " +
                                 std::string(key) + ")");
        // Faces become triangles: as they are, or ear-clipped as planar polygons.
        std::size_t first = 0;
        for (std::size_t f = 0; f < face_sizes.size(); ++f) {
            const std::uint32_t n = face_sizes[f];
            if (n == 3) {
                shape.indices.insert(shape.indices.end(), face_indices.begin() + first,
                                     face_indices.begin() + first + 3);
            } else {
                std::vector<Vec3d> outline;
                for (std::uint32_t k = 0; k < n; ++k)
                    outline.push_back(shape.vertices[face_indices[first + k]]);
                const Triangulation tri = triangulate_polygon(outline);
                if (!tri.problem.empty())
                    r.error(faces_key, "face " + std::to_string(f) + ": polygon " + tri.problem +
                                           "; without subdivision faces are triangulated as "
                                           "planar polygons");
                for (const std::uint32_t k : tri.indices)
                    shape.indices.push_back(face_indices[first + k]);
            }
            first += n;
        }
        return;
    }

    SubdivisionDesc desc;
    const std::size_t before = r.diagnostics().list().size();
    if (!shape.normals.empty())
        r.error("normals", "not used with subdivision (expected no normals: the limit surface's "
                           "normals are computed)");
    read_subdivision_map(r, *subdivision, desc);
    const std::string boundary = r.string("boundary", "edge-and-corner");
    if (auto b = parse_boundary(boundary))
        desc.boundary = *b;
    else
        r.error("boundary", "unknown boundary rule \"" + boundary +
                                "\" (expected one of: edge-and-corner, edge-only, none)");
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    std::size_t first = 0;
    for (const std::uint32_t n : face_sizes) {
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::uint32_t a = face_indices[first + k], b = face_indices[first + (k + 1) % n];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
        first += n;
    }
    read_creases(r, shape.vertices.size(), edges, desc);
    read_corners(r, shape.vertices.size(), desc);
    if (desc.scheme == SubdivisionScheme::loop) {
        for (std::size_t f = 0; f < face_sizes.size(); ++f)
            if (face_sizes[f] != 3) {
                r.error(faces_key, "face " + std::to_string(f) + " has " +
                                       std::to_string(face_sizes[f]) +
                                       " vertices (expected triangles only: the loop scheme "
                                       "subdivides triangle cages)");
                break;
            }
    }
    if (r.diagnostics().list().size() != before) return;
    desc.face_sizes = std::move(face_sizes);
    desc.face_indices = std::move(face_indices);
    for (const std::string& problem : check_subdivision_cage(shape.vertices.size(), desc))
        r.error(faces_key, problem);
    if (r.diagnostics().list().size() != before) return;
    if (desc.pixel_tolerance == 0.0) check_budget(desc, r.diagnostics());
    shape.subdivision = std::move(desc);
}

void check_subdivision_keys(ObjectReader& r) {
    if (const ir::Node* subdivision = r.get("subdivision")) {
        SubdivisionDesc unused;
        read_subdivision_map(r, *subdivision, unused);
    }
}

void resolve_subdivision_levels(SceneDesc& scene, Diagnostics& diagnostics) {
    // Placements of each definition: its instances' transforms.
    std::vector<std::vector<Mat4d>> placements(scene.definitions.size());
    for (const ShapeDesc& s : scene.shapes)
        if (s.kind == ShapeKind::instance && s.definition < placements.size())
            placements[s.definition].push_back(s.transform);
    for (ShapeDesc& s : scene.shapes)
        if (s.subdivision && s.subdivision->pixel_tolerance > 0.0)
            resolve(s, {s.transform}, scene, diagnostics);
    for (std::size_t d = 0; d < scene.definitions.size(); ++d) {
        for (ShapeDesc& s : scene.definitions[d].shapes) {
            if (!s.subdivision || s.subdivision->pixel_tolerance <= 0.0) continue;
            std::vector<Mat4d> world;
            // Row vectors: object -> definition (the shape's transform) -> world (the instance's).
            for (const Mat4d& m : placements[d]) world.push_back(s.transform * m);
            resolve(s, world, scene, diagnostics);
        }
    }
    // The same budget for the scene as a whole (a definition is refined once, however many
    // instances place it), reported at the mesh that crosses it.
    std::uint64_t total = 0;
    auto add = [&](const ShapeDesc& s) {
        if (!s.subdivision) return false;
        const std::uint64_t n = subdivided_triangle_count(*s.subdivision, s.subdivision->level);
        if (n > k_max_subdivision_triangles) return false; // reported as this mesh's own
        total += n;
        if (total <= k_max_subdivision_triangles) return false;
        diagnostics.error(s.subdivision->loc, s.subdivision->subject +
                                                  ": the scene's subdivided meshes have " +
                                                  std::to_string(total) +
                                                  " triangles in all up to this one (expected "
                                                  "at most " +
                                                  std::to_string(k_max_subdivision_triangles) +
                                                  "; a limit, see the README's \"Limits\")");
        return true;
    };
    for (const ShapeDesc& s : scene.shapes)
        if (add(s)) return;
    for (const DefinitionDesc& def : scene.definitions)
        for (const ShapeDesc& s : def.shapes)
            if (add(s)) return;
}

} // namespace glint
