// Golden tests for bad input: every malformed scene in tests/scenes/bad/ must be rejected with the
// exact diagnostics (file:line:col: error: message), all of them, and the right ErrorKind; `--set`
// overrides are checked like values written in the file; the CLI maps the errors to exit codes.
#include "glint/core/error.h"
#include "glint/plugin/registry.h"
#include "glint/scene/scene_desc.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace glint;

namespace {

const std::string k_bad_dir = std::string(GLINT_SOURCE_DIR) + "/tests/scenes/bad";
const std::string k_default_scene = std::string(GLINT_SOURCE_DIR) + "/scenes/default.yaml";

const char* kind_name(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::render:
        return "render";
    case ErrorKind::scene:
        return "scene";
    case ErrorKind::missing_file:
        return "missing_file";
    case ErrorKind::output:
        return "output";
    case ErrorKind::resource:
        return "resource";
    case ErrorKind::interrupted:
        return "interrupted";
    }
    return "?";
}

// Replaces every "{dir}" with the directory of the bad scenes and "{file}" with the case's file.
std::string expand(std::string text, const std::string& file) {
    const auto replace_all = [&text](const std::string& from, const std::string& to) {
        for (std::size_t at = text.find(from); at != std::string::npos;
             at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    };
    replace_all("{file}", file);
    replace_all("{dir}", k_bad_dir);
    return text;
}

struct BadCase {
    const char* name; // tests/scenes/bad/<name>.yaml
    ErrorKind kind;
    std::vector<std::string> expected; // every diagnostic, in order, with {file} and {dir}
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) {
    return os << c.name;
}

struct Outcome {
    bool threw = false;
    ErrorKind kind = ErrorKind::render;
    std::vector<std::string> diagnostics;
};

Outcome load(const std::string& path, const std::vector<std::string>& overrides = {}) {
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    Outcome outcome;
    try {
        (void)load_scene(path, overrides, registry);
    } catch (const Error& e) {
        outcome.threw = true;
        outcome.kind = e.kind();
        for (const Diagnostic& d : e.diagnostics()) outcome.diagnostics.push_back(d.format());
    }
    return outcome;
}

const std::vector<BadCase> k_cases = {
    {"csg_bad",
     ErrorKind::scene,
     {"{file}:5:16: error: shapes[0] key \"operation\": unknown csg operation \"subtract\" "
      "(expected one of: difference, intersection, merge, union)",
      "{file}:8:9: error: shapes[0] children[1]: the mesh is not closed: the edge from vertex 0 "
      "to vertex 1 has 1 triangle(s) (expected a closed mesh inside a csg, every edge shared by "
      "an even number)",
      "{file}:9:9: error: shapes[0] children[2] key \"children\": missing (expected a non-empty "
      "list of solids)",
      "{file}:10:62: error: shapes[0] children[3] key \"inverse\": not a boolean (expected true "
      "or false, got \"1\")",
      "{file}:10:49: error: shapes[0] children[3] key \"children\": not a list of solids "
      "(expected a non-empty list of shapes such as {type: sphere}, got a list of 0)",
      "{file}:11:79: error: shapes[0] children[4] key \"bounded_by\": only on a top-level csg "
      "(expected it on the outermost csg)",
      "{file}:12:16: error: shapes[0] children[5] key \"type\": not a solid (expected one of: "
      "box, cone, csg, cylinder, disc, mesh, plane, poly, quadric, sphere, text, torus; got "
      "polygon)",
      "{file}:13:106: error: shapes[0] children[6] key \"inside_vector\": not a direction "
      "(expected a non-zero finite vector)",
      "{file}:14:102: error: shapes[1] key \"inside_vector\": only on a mesh inside a csg (a "
      "mesh elsewhere is a surface)",
      "{file}:18:9: error: shapes[2] children[0]: a mesh inside a csg has normals (expected "
      "none: a csg hit is shaded with the triangle's own normal and has no uv)",
      "{file}:19:9: error: shapes[2] children[1]: a subdivision mesh inside a csg (expected "
      "triangles: the cage is refined after csg is built)"}},
    {"text_no_font",
     ErrorKind::missing_file,
     {"{file}:3:24: error: shapes[0] key \"font\": font \"no_such_font.ttf\" not found (looked "
      "in {dir}, /usr/share/povray-3.7/include, /usr/local/share/povray-3.7/include)"}},
    {"text_bad",
     ErrorKind::scene,
     {"{file}:3:44: error: shapes[0] key \"string\": empty (expected at least one character)",
      "{file}:4:60: error: shapes[1] key \"thickness\": out of range (expected a number > 0 and "
      "<= 1e+15, got 0)",
      "{file}:5:60: error: shapes[2] key \"thickness\": not a number (expected a finite number, "
      "got \".nan\")",
      "{file}:6:5: error: shapes[3] key \"thickness\": missing (expected a number > 0)",
      "{file}:7:44: error: shapes[4] key \"string\": no visible glyph in \" \" (expected a "
      "character the font draws)"}},
    {"polygon_empty",
     ErrorKind::scene,
     {"{file}:4:31: error: shapes[0] key \"vertices\": polygon has 0 vertices (expected at least "
      "3)"}},
    {"material_empty_name",
     ErrorKind::scene,
     {"{file}:4:30: error: shapes[0] key \"material\": empty name (expected the name of a "
      "material)"}},
    {"rotate_scalar",
     ErrorKind::scene,
     {"{file}:5:26: error: shapes[0] key \"transform\"[0] rotate: not a rotation (expected [rx, "
      "ry, rz] in degrees or {axis: [x, y, z], angle: degrees}, got \"45\")"}},
    {"translate_huge",
     ErrorKind::scene,
     {"{file}:5:29: error: shapes[0] key \"transform\"[0] translate: out of range (expected "
      "components within +-1e+15)"}},
    {"camera_cylinder_bad",
     ErrorKind::scene,
     {"{file}:5:13: error: camera key \"cylinder\": out of range (expected an integer in [1, 4], "
      "got 5)",
      "{file}:6:10: error: camera key \"angle\": out of range (expected degrees in (0, 360], got "
      "400)",
      "{file}:7:8: error: camera key \"fov\": not used with direction/right/up (the vectors span "
      "the view; remove \"fov\")"}},
    {"camera_cylinder_without_vectors",
     ErrorKind::scene,
     {"{file}:4:9: error: camera key \"type\": a cylinder camera needs direction, right and up "
      "(POV-Ray's camera vectors; docs/scene-format.md \"Cylindrical camera\")"}},
    {"camera_angle_on_perspective",
     ErrorKind::scene,
     {"{file}:6:13: error: camera key \"cylinder\": only used by a cylinder camera (remove "
      "\"cylinder\" or write type: cylinder)",
      "{file}:5:10: error: camera key \"angle\": only used by a cylinder, fisheye, spherical or "
      "ultra_wide_angle camera (remove \"angle\")"}},
    {"camera_angular_bad",
     ErrorKind::scene,
     {"{file}:5:10: error: camera key \"angle\": out of range (expected degrees in (0, 360], got "
      "400)",
      "{file}:6:19: error: camera key \"vertical_angle\": only used by a spherical camera "
      "(remove \"vertical_angle\" or write type: spherical)"}},
    {"camera_spherical_bad",
     ErrorKind::scene,
     {"{file}:6:19: error: camera key \"vertical_angle\": out of range (expected degrees in (0, "
      "360], got 0)"}},
    {"camera_panoramic_angle",
     ErrorKind::scene,
     {"{file}:5:10: error: camera key \"angle\": only used by a cylinder, fisheye, spherical or "
      "ultra_wide_angle camera (remove \"angle\")"}},
    {"camera_fisheye_without_vectors",
     ErrorKind::scene,
     {"{file}:4:9: error: camera key \"type\": a fisheye camera needs direction, right and up "
      "(POV-Ray's camera vectors; docs/scene-format.md \"Angular cameras\")"}},
    {"camera_height_on_perspective",
     ErrorKind::scene,
     {"{file}:5:11: error: camera key \"height\": not used by a perspective camera (expected "
      "\"fov\")"}},
    {"unknown_top_key",
     ErrorKind::scene,
     {"{file}:3:1: error: scene key \"camra\": unknown (expected one of: animation, background, "
      "camera, colors, definitions, fog, glint, image, include, integrator, lights, materials, "
      "quality, "
      "shapes, sky)"}},
    {"unknown_camera_key",
     ErrorKind::scene,
     {"{file}:5:3: error: camera key \"fvo\": unknown (expected one of: aspect, direction, fov, "
      "gltf, height, look_at, position, right, type, up)"}},
    {"gltf_unknown_names",
     ErrorKind::scene,
     {"{file}:7:17: error: shapes[0] key \"materials\": no material \"Glossy\" in "
      "lamp_quad.gltf (expected one of: Matte)",
      "{file}:8:14: error: shapes[0] key \"lights\": no light \"Sun\" in lamp_quad.gltf "
      "(expected one of: Lamp)",
      "{file}:3:16: error: camera key \"gltf\": no camera \"Back\" in the scene's glTF files "
      "(expected one of: Front, or the index 0)"}},
    {"gltf_in_definition",
     ErrorKind::scene,
     {"{file}:4:17: error: definition \"thing\" key \"type\": a glTF file inside a definition "
      "(place it with a gltf shape in \"shapes\" instead)",
      "{file}:6:5: error: shapes[0] key \"file\": missing (expected a string)"}},
    {"fov_180",
     ErrorKind::scene,
     {"{file}:5:8: error: camera key \"fov\": out of range (expected degrees in (0, 180), got "
      "180)"}},
    {"polygon_bowtie",
     ErrorKind::scene,
     {"{file}:5:15: error: shapes[0] key \"vertices\": polygon is self-intersecting (edge 0 "
      "crosses edge 2)"}},
    {"polygon_nonplanar",
     ErrorKind::scene,
     {"{file}:5:15: error: shapes[0] key \"vertices\": polygon is not planar (vertex 1 is "
      "0.408248 from the plane of vertices 0, 2, 3)"}},
    {"missing_version",
     ErrorKind::scene,
     {"{file}:2:1: error: scene key \"glint\": missing (expected the format version, glint: 1, "
      "at the top of the file)"}},
    {"version_2",
     ErrorKind::scene,
     {"{file}:2:8: error: scene key \"glint\": unsupported format version (expected 1, got 2)"}},
    {"yaml_syntax", ErrorKind::scene, {"{file}:4:47: error: syntax: illegal flow end"}},
    {"duplicate_key",
     ErrorKind::scene,
     {"{file}:6:3: error: key \"fov\": duplicate (first written at {file}:4:3)"}},
    {"radius_string",
     ErrorKind::scene,
     {"{file}:5:13: error: shapes[0] key \"radius\": not a number (expected a finite number, got "
      "\"big\")"}},
    {"radius_negative",
     ErrorKind::scene,
     {"{file}:5:13: error: shapes[0] key \"radius\": out of range (expected a number > 0 and <= "
      "1e+15, got -2)"}},
    {"coordinate_nan",
     ErrorKind::scene,
     {"{file}:5:17: error: shapes[0] key \"center\"[1]: not a number (expected a finite number, "
      "got \".nan\")"}},
    {"coordinate_huge",
     ErrorKind::scene,
     {"{file}:5:13: error: shapes[0] key \"center\"[0]: out of range (expected a coordinate "
      "within +-1e+15, got 1e+300)"}},
    {"vec3_two_components",
     ErrorKind::scene,
     {"{file}:4:13: error: camera key \"position\": not a vector (expected a list of 3 numbers, "
      "got a list of 2)"}},
    {"look_at_equals_position",
     ErrorKind::scene,
     {"{file}:5:12: error: camera key \"look_at\": equals the camera position (expected a point "
      "to look at)"}},
    {"resolution_non_integer",
     ErrorKind::scene,
     {"{file}:4:16: error: image key \"resolution\"[0]: out of range (expected an integer in "
      "[1, 65536], got 640.5)"}},
    {"unknown_shape_type",
     ErrorKind::scene,
     {"{file}:4:11: error: shapes[0] key \"type\": unknown shape type \"cube\" (expected one of: "
      "box, cone, csg, cylinder, disc, gltf, instance, mesh, plane, poly, polygon, quadric, "
      "sphere, spheres, text, torus)"}},
    {"poly_bad",
     ErrorKind::scene,
     {"{file}:4:35: error: shapes[0] key \"coefficients\": all coefficients are 0 (expected at "
      "least one term in x, y or z that is not 0)",
      "{file}:5:35: error: shapes[1] key \"coefficients\": only the constant term is not 0, so "
      "there is no surface (expected at least one term in x, y or z that is not 0)",
      "{file}:6:35: error: shapes[2] key \"coefficients\": wrong length (expected a list of 10 "
      "numbers, got 3 numbers)",
      "{file}:7:60: error: shapes[3] key \"coefficients\"[8]: not a number (expected a finite "
      "number, got \".nan\")",
      "{file}:8:25: error: shapes[4] key \"order\": out of range (expected an integer in [2, 4], "
      "got 5)",
      "{file}:9:5: error: shapes[5] key \"order\": missing (expected an integer in [2, 4])",
      "{file}:10:42: error: shapes[6] key \"coefficients\": wrong length (expected a list of 20 "
      "numbers for order 3, got 10 numbers)",
      "{file}:11:5: error: shapes[7] key \"coefficients\": missing (expected a list of 10 "
      "numbers)"}},
    {"prism_curve_bad",
     ErrorKind::scene,
     {"{file}:4:66: error: shapes[0] key \"contours\"[0]: the curve ends at [0, 8], not where it "
      "starts (expected it closed at [0, 0])",
      "{file}:5:63: error: shapes[1] key \"contours\"[0]: a bezier spline needs 4 points per "
      "segment (a multiple of 4), got 5",
      "{file}:6:62: error: shapes[2] key \"contours\"[0]: a cubic spline needs at least 4 points, "
      "got 3",
      "{file}:7:27: error: shapes[3] key \"spline\": expected one of linear, quadratic, cubic, "
      "bezier, got 'nurbs'",
      "{file}:8:42: error: shapes[4] key \"heights\": a conic sweep's heights must lie on one side "
      "of 0 (the apex), got -1 and 1",
      "{file}:9:26: error: shapes[5] key \"sweep\": expected linear or conic, got 'radial'"}},
    {"prism_bad",
     ErrorKind::scene,
     {"{file}:4:28: error: shapes[0] key \"heights\": expected two different heights within "
      "+-1e+15, got 1 and 1",
      "{file}:5:47: error: shapes[1] key \"contours\"[0]: expected a list of at least 3 [x, z] "
      "points, got a list of 2",
      "{file}:6:28: error: shapes[2] key \"heights\": expected [y1, y2], two different numbers, "
      "got a list of 1",
      "{file}:7:5: error: shapes[3] key \"heights\": missing (expected [y1, y2], two different "
      "numbers)",
      "{file}:8:56: error: shapes[4] key \"contours\"[0][1]: expected an [x, z] point, got a list "
      "of 3",
      "{file}:9:47: error: shapes[5] key \"contours\"[0]: every point lies on one line (expected "
      "an outline with area)",
      "{file}:10:56: error: shapes[6] key \"contours\"[0][1]: out of range (expected coordinates "
      "within +-1e+15)",
      "{file}:11:5: error: shapes[7] key \"contours\": missing (expected a list of contours, each "
      "a list of at least 3 [x, z] points)"}},
    {"warps_bad",
     ErrorKind::scene,
     {"{file}:4:53: error: material \"a\" key \"pigment\" key \"warps\": not a list (expected "
      "a list of warps such as {type: repeat, direction: [2, 0, 0]}, got a map)",
      "{file}:5:80: error: material \"b\" key \"pigment\" key \"warps\"[0] key \"direction\": "
      "not along one axis (expected a vector with exactly one non-zero component, within "
      "+-1e+09)",
      "{file}:5:99: error: material \"b\" key \"pigment\" key \"warps\"[1] key \"type\": "
      "unknown warp type \"spiral\" (expected one of: transform, repeat, black_hole, "
      "turbulence, planar, spherical, cylindrical, toroidal, cubic)",
      "{file}:6:115: error: material \"c\" key \"pigment\" key \"warps\"[0] key \"repeat\": "
      "the hole leaves its cell along x (expected radius <= center <= repeat - radius, got "
      "center 0.2, radius 0.4, repeat 1)",
      "{file}:7:52: error: material \"d\" key \"pigment\" key \"warps\"[0] key \"radius\": "
      "missing (expected a number > 0)",
      "{file}:7:122: error: material \"d\" key \"pigment\" key \"warps\"[1] key "
      "\"orientation\": zero vector (expected a direction)",
      "{file}:8:66: error: material \"e\" key \"pigment\" key \"warps\"[0] key \"dist_exp\": "
      "unknown (expected one of: type)",
      "{file}:8:80: error: material \"e\" key \"pigment\" key \"warps\"[1]: not a warp "
      "(expected a map with a type, got \"7\")",
      "{file}:8:83: error: material \"e\" key \"pigment\" key \"warps\"[2] key \"transform\": "
      "missing (expected a list of operations)",
      "{file}:9:29: error: material \"f\" key \"normal\": texture type \"marble\" with warps "
      "perturbs no normal (glint warps colours only; expected no warps)"}},
    {"polygon_holes_bad",
     ErrorKind::scene,
     {"{file}:4:86: error: shapes[0] key \"holes\"[0][0]: not a vector (expected a list of 3 "
      "numbers, got \"1\")",
      "{file}:4:89: error: shapes[0] key \"holes\"[0][1]: not a vector (expected a list of 3 "
      "numbers, got \"1\")",
      "{file}:4:92: error: shapes[0] key \"holes\"[0][2]: not a vector (expected a list of 3 "
      "numbers, got \"0\")",
      "{file}:5:85: error: shapes[1] key \"holes\"[0]: not an outline (expected a list of at "
      "least 3 [x, y, z] points, got a list of 2)",
      "{file}:6:84: error: shapes[2] key \"holes\": polygon hole 0 is not strictly inside the "
      "outline (vertex 1 is not)",
      "{file}:7:84: error: shapes[3] key \"holes\": polygon hole 1 touches, crosses or nests "
      "with hole 0 (expected holes apart from each other)",
      "{file}:8:84: error: shapes[4] key \"holes\": not a list of up to 4096 holes (expected a "
      "list of outlines, each a list of [x, y, z] points, got a map)",
      "{file}:9:112: error: shapes[5] key \"holes\"[0][2][1]: not a number (expected a finite "
      "number, got \"nan\")"}},
    {"lathe_bad",
     ErrorKind::scene,
     {"{file}:4:27: error: shapes[0] key \"spline\": expected one of linear, quadratic, cubic, "
      "bezier, got 'hermite'",
      "{file}:5:43: error: shapes[1] key \"points\": a bezier spline needs 4 points per segment (a "
      "multiple of 4), got 5",
      "{file}:6:42: error: shapes[2] key \"points\": a cubic spline needs at least 4 points, got 3",
      "{file}:7:36: error: shapes[3] key \"points\"[1]: expected an [r, y] point, got a list of 1",
      "{file}:8:36: error: shapes[4] key \"points\"[1]: out of range (expected coordinates within "
      "+-1e+15)",
      "{file}:9:5: error: shapes[5] key \"points\": missing (expected a list of [r, y] points)"}},
    {"superellipsoid_bad",
     ErrorKind::scene,
     {"{file}:4:40: error: shapes[0] key \"exponents\"[0]: out of range (expected [e, n], two "
      "numbers in (0, 10], got 0)",
      "{file}:5:43: error: shapes[1] key \"exponents\"[1]: out of range (expected [e, n], two "
      "numbers in (0, 10], got 12)",
      "{file}:6:39: error: shapes[2] key \"exponents\": expected [e, n], two numbers in (0, 10], "
      "got a list of 1",
      "{file}:7:5: error: shapes[3] key \"exponents\": missing (expected [e, n], two numbers in "
      "(0, 10])"}},
    {"solid_degenerate",
     ErrorKind::scene,
     {"{file}:4:46: error: shapes[0] key \"corner2\": box of zero thickness along y (expected "
      "corner1 and corner2 to differ in every coordinate, got 0 twice)",
      "{file}:5:44: error: shapes[1] key \"cap\": the same point as base (expected an axis of "
      "non-zero length)",
      "{file}:6:63: error: shapes[2] key \"radius\": out of range (expected a number > 0 and <= "
      "1e+15, got 0)",
      "{file}:7:79: error: shapes[3] key \"cap_radius\": both radii are 0 (expected at least one "
      "radius > 0)",
      "{file}:8:48: error: shapes[4] key \"base_radius\": out of range (expected a number in [0, "
      "1e+15], got -1)",
      "{file}:8:89: error: shapes[4] key \"open\": not a boolean (expected true or false, got "
      "\"1\")",
      "{file}:9:45: error: shapes[5] key \"normal\": zero vector (expected a direction)",
      "{file}:9:80: error: shapes[5] key \"hole_radius\": not smaller than radius (expected a "
      "number in [0, 1), got 1)",
      "{file}:10:50: error: shapes[6] key \"minor_radius\": not smaller than major_radius "
      "(expected a number in (0, 1), got 1; spindle tori are not supported)",
      "{file}:11:5: error: shapes[7] key \"major_radius\": missing (expected a number > 0)",
      "{file}:12:46: error: shapes[8] key \"corner2\"[2]: out of range (expected a coordinate "
      "within +-1e+15, got 2e+15)"}},
    {"unknown_material_type",
     ErrorKind::scene,
     {"{file}:4:17: error: material \"shiny\" key \"type\": unknown material type \"metal\" "
      "(expected one of: hall, pbr, povray)"}},
    {"undefined_material",
     ErrorKind::scene,
     {"{file}:6:41: error: shapes[0] key \"material\": unknown material \"blue\" (expected one "
      "of: red)"}},
    {"undefined_definition",
     ErrorKind::scene,
     {"{file}:6:26: error: shapes[0] key \"of\": unknown definition \"rock\" (expected one of: "
      "pebble)"}},
    {"instance_in_definition",
     ErrorKind::scene,
     {"{file}:9:16: error: definition \"pile\" shapes[1] key \"type\": instance inside a "
      "definition (instances cannot be nested; Embree is built for one instance level)"}},
    {"mesh_index_out_of_range",
     ErrorKind::scene,
     {"{file}:6:24: error: shapes[0] key \"triangles\"[0]: vertex index out of range (expected "
      "an integer in [0, 3), got 3)"}},
    {"mesh_normals_count",
     ErrorKind::scene,
     {"{file}:7:14: error: shapes[0] key \"normals\": wrong count (expected one per vertex, 3, "
      "got 2)"}},
    {"mesh_uvs_nan",
     ErrorKind::scene,
     {"{file}:7:26: error: shapes[0] key \"normals\"[1]: zero vector (expected a direction)",
      "{file}:8:23: error: shapes[0] key \"uvs\"[1][1]: not a number (expected a finite number, "
      "got \".nan\")"}},
    {"mesh_faces_bad",
     ErrorKind::scene,
     {"{file}:7:12: error: shapes[0] key \"faces\": face 0: polygon is not planar (vertex 3 is "
      "0.707107 from the plane of vertices 0, 2, 1); without subdivision faces are triangulated "
      "as planar polygons",
      "{file}:9:42: error: shapes[1] key \"vertices\"[2][1]: not a number (expected a finite "
      "number, got \".nan\")"}},
    {"subdiv_non_manifold",
     ErrorKind::scene,
     {"{file}:6:12: error: shapes[0] key \"faces\": non-manifold edge (0, 1): 3 faces share it "
      "(expected at most 2)",
      "{file}:10:12: error: shapes[1] key \"faces\": degenerate edge (1, 1): a face repeats a "
      "vertex (expected distinct vertices along every face)"}},
    {"subdiv_bad_values",
     ErrorKind::scene,
     {"{file}:7:23: error: shapes[0] key \"faces\"[0]: vertex index out of range (expected an "
      "integer in [0, 4), got 4)",
      "{file}:8:49: error: shapes[0] key \"subdivision\" key \"level\": out of range (expected "
      "an integer in [0, 8], got 12)",
      "{file}:13:41: error: shapes[1] key \"creases\"[0] key \"sharpness\": out of range "
      "(expected a number in [0, 10], got -1)",
      "{file}:13:53: error: shapes[1] key \"creases\"[1] key \"edge\": not an edge of the cage "
      "(expected two vertices adjacent in a face, got 0 and 2)",
      "{file}:14:38: error: shapes[1] key \"corners\"[0] key \"sharpness\": not a number "
      "(expected a finite number, got \".nan\")",
      "{file}:18:27: error: shapes[2] key \"subdivision\" key \"scheme\": unknown scheme "
      "\"doo-sabin\" (expected one of: catmull-clark, loop)",
      "{file}:19:15: error: shapes[2] key \"boundary\": unknown boundary rule \"sharp\" "
      "(expected one of: edge-and-corner, edge-only, none)"}},
    {"subdiv_misused_keys",
     ErrorKind::scene,
     {"{file}:7:12: error: shapes[0] key \"faces\": face 0 has 4 vertices (expected triangles "
      "only: the loop scheme subdivides triangle cages)",
      "{file}:12:14: error: shapes[1] key \"creases\": only used with subdivision (expected a "
      "subdivision key, or no creases)",
      "{file}:15:12: error: shapes[2] key \"faces\": not allowed with \"triangles\" (expected "
      "one of triangles or faces)",
      "{file}:20:14: error: shapes[3] key \"normals\": not used with subdivision (expected no "
      "normals: the limit surface's normals are computed)",
      "{file}:21:39: error: shapes[3] key \"subdivision\" key \"adaptive\": not allowed with "
      "\"level\" (expected either a fixed level or adaptive: {pixel_tolerance: P})"}},
    {"subdiv_too_many_triangles",
     ErrorKind::scene,
     {"{file}:6:18: error: shapes[0] key \"subdivision\": too many triangles at level 8 "
      "(expected at most 5000000, got 52428800)"}},
    {"polygon_self_intersecting",
     ErrorKind::scene,
     {"{file}:5:15: error: shapes[0] key \"vertices\": polygon is self-intersecting (edge 0 "
      "crosses edge 2)"}},
    {"polygon_collinear",
     ErrorKind::scene,
     {"{file}:5:15: error: shapes[0] key \"vertices\": polygon has zero area (all its vertices "
      "are collinear or repeated)"}},
    {"zero_scale",
     ErrorKind::scene,
     {"{file}:6:17: error: shapes[0] key \"transform\"[0] scale: zero scale (expected non-zero "
      "factors; the shape would vanish)"}},
    {"unknown_transform_op",
     ErrorKind::scene,
     {"{file}:7:10: error: shapes[0] key \"transform\"[1]: unknown operation \"shear\" (expected "
      "one of: matrix, rotate, scale, translate)"}},
    // `glint check` passed it and only `render` failed (issue 17): ParamSpec::required.
    {"image_texture_no_file",
     ErrorKind::scene,
     {"{file}:5:36: error: material \"m\" key \"color\" key \"file\": missing (expected a "
      "string)"}},
    // An empty value points just after its key, not at the next line or past the end.
    {"empty_value",
     ErrorKind::scene,
     {"{file}:4:7: error: camera key \"fov\": not a number (expected a finite number, got "
      "nothing)",
      "{file}:6:12: error: shapes[0] key \"radius\": not a number (expected a finite number, "
      "got nothing)"}},
    {"include_missing",
     ErrorKind::missing_file,
     {"{file}:3:10: error: included file \"{dir}/no_such_file.yaml\": does not exist"}},
    {"cycle_a",
     ErrorKind::scene,
     {"{dir}/cycle_b.yaml:2:10: error: include \"{dir}/cycle_a.yaml\": include cycle (cycle_a.yaml "
      "-> cycle_b.yaml -> cycle_a.yaml)"}},
    {"several_errors",
     ErrorKind::scene,
     {"{file}:5:8: error: image key \"spp\": out of range (expected an integer in [1, 65536], "
      "got 0)",
      "{file}:7:8: error: camera key \"fov\": not a number (expected a finite number, got "
      "\"abc\")",
      "{file}:9:28: error: shapes[0] key \"radius\": out of range (expected a number > 0 and <= "
      "1e+15, got -1)",
      "{file}:9:32: error: shapes[0] key \"colour\": unknown (expected one of: center, "
      "graze_tolerance, material, radius, transform, type, visibility)",
      "{file}:10:12: error: shapes[1] key \"type\": unknown shape type \"teapot\" (expected one "
      "of: box, cone, csg, cylinder, disc, gltf, instance, mesh, plane, poly, polygon, quadric, "
      "sphere, spheres, text, torus)",
      "{file}:11:27: error: shapes[2] key \"normal\": zero vector (expected a direction)"}},
};

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, ReportsExactDiagnostics) {
    const BadCase& c = GetParam();
    const std::string file = k_bad_dir + "/" + c.name + ".yaml";
    const Outcome outcome = load(file);
    ASSERT_TRUE(outcome.threw) << file << " was accepted";
    EXPECT_EQ(kind_name(outcome.kind), std::string(kind_name(c.kind)));

    std::vector<std::string> expected;
    for (const std::string& e : c.expected) expected.push_back(expand(e, file));
    EXPECT_EQ(outcome.diagnostics.size(), expected.size());
    for (std::size_t i = 0; i < std::max(outcome.diagnostics.size(), expected.size()); ++i) {
        const std::string got = i < outcome.diagnostics.size() ? outcome.diagnostics[i] : "<none>";
        const std::string want = i < expected.size() ? expected[i] : "<none>";
        EXPECT_EQ(got, want) << "diagnostic " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Golden, BadScene, ::testing::ValuesIn(k_cases),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                             return std::string(param_info.param.name);
                         });

TEST(BadSceneFile, MissingSceneFileIsMissingFile) {
    const std::string file = k_bad_dir + "/does_not_exist.yaml";
    const Outcome outcome = load(file);
    ASSERT_TRUE(outcome.threw);
    EXPECT_EQ(kind_name(outcome.kind), std::string("missing_file"));
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              file + ": error: scene file \"" + file + "\": does not exist");
}

// --- `--set` overrides -------------------------------------------------------------------------

TEST(SceneOverride, PathThatMatchesNothingIsReported) {
    const Outcome outcome = load(k_default_scene, {"cameraa.fov=3"});
    ASSERT_TRUE(outcome.threw);
    EXPECT_EQ(kind_name(outcome.kind), std::string("scene"));
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set cameraa.fov=3: error: override \"cameraa.fov\": matches nothing (no "
              "\"cameraa\")");
}

TEST(SceneOverride, IndexPastTheEndIsReported) {
    const Outcome outcome = load(k_default_scene, {"shapes.9.radius=1"});
    ASSERT_TRUE(outcome.threw);
    EXPECT_EQ(kind_name(outcome.kind), std::string("scene"));
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set shapes.9.radius=1: error: override \"shapes.9.radius\": matches nothing "
              "(\"9\" is not an index below 7)");
}

TEST(SceneOverride, PathIntoASingleValueIsReported) {
    const Outcome outcome = load(k_default_scene, {"camera.fov.x=1"});
    ASSERT_TRUE(outcome.threw);
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set camera.fov.x=1: error: override \"camera.fov.x\": matches nothing (\"x\" is "
              "inside a single value)");
}

TEST(SceneOverride, ValueOfTheWrongTypeIsReported) {
    const Outcome outcome = load(k_default_scene, {"camera.fov=abc"});
    ASSERT_TRUE(outcome.threw);
    EXPECT_EQ(kind_name(outcome.kind), std::string("scene"));
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set camera.fov:1:1: error: camera key \"fov\": not a number (expected a finite "
              "number, got \"abc\")");
}

TEST(SceneOverride, ValueOutOfRangeIsReported) {
    const Outcome outcome = load(k_default_scene, {"shapes.1.radius=-1"});
    ASSERT_TRUE(outcome.threw);
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set shapes.1.radius:1:1: error: shapes[1] key \"radius\": out of range (expected "
              "a number > 0 and <= 1e+15, got -1)");
}

TEST(SceneOverride, ValidOverrideChangesTheValue) {
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    const SceneDesc plain = load_scene(k_default_scene, {}, registry);
    EXPECT_DOUBLE_EQ(plain.camera.fov_degrees, 40.0);
    const SceneDesc scene = load_scene(k_default_scene, {"camera.fov=30"}, registry);
    EXPECT_DOUBLE_EQ(scene.camera.fov_degrees, 30.0);
}

TEST(SceneOverride, LaterOverridesWin) {
    PluginRegistry registry({GLINT_PLUGIN_DIR});
    const SceneDesc scene =
        load_scene(k_default_scene, {"camera.fov=30", "camera.fov=50"}, registry);
    EXPECT_DOUBLE_EQ(scene.camera.fov_degrees, 50.0);
}

// --- the real CLI ------------------------------------------------------------------------------

struct CliResult {
    int exit_code = -1;
    std::string stderr_text;
};

// Runs `glint check FILE`, capturing stderr only (stdout is discarded).
CliResult run_check(const std::string& file) {
    const std::string command =
        std::string("'") + GLINT_BINARY + "' check '" + file + "' 2>&1 >/dev/null";
    CliResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        result.stderr_text.append(buffer, n);
    const int status = ::pclose(pipe);
    if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    return result;
}

TEST(BadSceneCli, SceneErrorExitsTwoWithLocatedMessage) {
    const std::string file = k_bad_dir + "/radius_negative.yaml";
    const CliResult r = run_check(file);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    // The error line starts the line (no timestamp), as compilers print it.
    EXPECT_EQ(r.stderr_text, file + ":5:13: error: shapes[0] key \"radius\": out of range "
                                    "(expected a number > 0 and <= 1e+15, got -2)\n");
}

TEST(BadSceneCli, AllErrorsOfAFileArePrinted) {
    const std::string file = k_bad_dir + "/several_errors.yaml";
    const CliResult r = run_check(file);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    for (const char* where : {":5:8: ", ":7:8: ", ":9:28: ", ":9:32: ", ":10:12: ", ":11:27: "})
        EXPECT_NE(r.stderr_text.find(file + where + "error: "), std::string::npos)
            << where << " missing from:\n"
            << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("6 errors"), std::string::npos) << r.stderr_text;
}

TEST(BadSceneCli, SubdivisionOverBudgetExitsTwoAndWritesNothing) {
    // The budget is checked at validation, before any refinement or output.
    const std::string file = k_bad_dir + "/subdiv_too_many_triangles.yaml";
    const std::string out = ::testing::TempDir() + "glint_subdiv_budget.png";
    std::remove(out.c_str());
    const std::string command = std::string("'") + GLINT_BINARY + "' render '" + file + "' -o '" +
                                out + "' 2>&1 >/dev/null";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
    const int status = ::pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << text;
    EXPECT_NE(text.find(file + ":6:18: error: shapes[0] key \"subdivision\": too many triangles"),
              std::string::npos)
        << text;
    FILE* written = std::fopen(out.c_str(), "rb");
    EXPECT_EQ(written, nullptr);
    if (written) std::fclose(written);
}

TEST(BadSceneCli, MissingIncludeExitsThree) {
    const std::string file = k_bad_dir + "/include_missing.yaml";
    const CliResult r = run_check(file);
    EXPECT_EQ(r.exit_code, 3) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(file + ":3:10: error: included file \"" + k_bad_dir +
                                 "/no_such_file.yaml\": does not exist"),
              std::string::npos)
        << r.stderr_text;
}

TEST(BadSceneCli, MissingSceneFileExitsThree) {
    const std::string file = k_bad_dir + "/does_not_exist.yaml";
    const CliResult r = run_check(file);
    EXPECT_EQ(r.exit_code, 3) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("scene file \"" + file + "\": does not exist"), std::string::npos)
        << r.stderr_text;
}

} // namespace

TEST(SceneOverride, IncludeCannotBeOverridden) {
    const Outcome outcome = load(k_default_scene, {"include=x.yaml"});
    ASSERT_TRUE(outcome.threw);
    ASSERT_EQ(outcome.diagnostics.size(), 1u);
    EXPECT_EQ(outcome.diagnostics[0],
              "--set include=x.yaml: error: override \"include\": includes are resolved before "
              "overrides (expected a scene value, not include)");
}
