#pragma once
// Stage 2's result: a validated, typed scene description in world space (double precision).
// Every reference is resolved to an index and every plugin's parameters have been checked
// against its schema, so instantiation cannot fail on user input.
#include "glint/core/color.h"
#include "glint/core/error.h"
#include "glint/core/math.h"
#include "glint/core/visibility.h"
#include "glint/geometry/csg.h"
#include "glint/geometry/solid.h"
#include "glint/geometry/subdivision.h"
#include "glint/image/aov.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/params.h"
#include "glint/render/fog.h"
#include "glint/scene/ir.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct ImageDesc {
    int width = 640;
    int height = 480;
    int samples_per_pixel = 1;
    // What the scene's numbers are (docs/scene-format.md "image"): linear light (the default), or
    // values in a gamma or sRGB working space that every output decodes to linear first, as
    // POV-Ray does for `assumed_gamma` and for scenes without `#version 3.7` (povray-3.7.md §5).
    enum class WorkingSpace { linear, gamma, srgb } working_space = WorkingSpace::linear;
    double working_gamma = 1.0;
    // The AOVs written beside colour and coverage (docs/aovs.md), in the order asked, each once.
    std::vector<Aov> aovs;
};

// The quality knobs of the `quality` section (docs/scene-format.md, docs/speed-accuracy.md).
enum class SamplePattern { stratified, random };
enum class PixelFilter { box, tent, gaussian };
enum class FresnelChoice { material, exact, schlick };
enum class BvhQuality { low, medium, high };

struct QualityDesc {
    std::string preset; // the preset that filled the unwritten knobs, "" for none
    SamplePattern pattern = SamplePattern::stratified;
    // Whitted's adaptive supersampling (CACM 1980 §4; POV-Ray +AM2): pixel corners are traced
    // and a square is split in four while its corners differ by more than the threshold, up to
    // `adaptive_depth` times. 0 = off (spp samples per pixel instead).
    double adaptive_threshold = 0.0;
    int adaptive_depth = 2;
    PixelFilter filter = PixelFilter::box;
    double filter_radius = 0.5; // pixels; the filter's default radius unless written
    FresnelChoice fresnel = FresnelChoice::material;
    bool float_analytic = false;
    BvhQuality build = BvhQuality::medium;
    bool robust = true;
};

// cylinder: POV-Ray's cylindrical projection (docs/scene-format.md "Cylindrical camera"); the
// four after it POV-Ray's angular projections (glint/render/camera_angular.h). They need the
// camera vectors below.
enum class CameraType {
    perspective,
    orthographic,
    cylinder,
    fisheye,
    ultra_wide_angle,
    panoramic,
    spherical
};

// The type's name in a scene file (and POV-Ray's keyword for it).
inline const char* camera_type_name(CameraType type) {
    switch (type) {
    case CameraType::perspective:
        return "perspective";
    case CameraType::orthographic:
        return "orthographic";
    case CameraType::cylinder:
        return "cylinder";
    case CameraType::fisheye:
        return "fisheye";
    case CameraType::ultra_wide_angle:
        return "ultra_wide_angle";
    case CameraType::panoramic:
        return "panoramic";
    case CameraType::spherical:
        return "spherical";
    }
    return "perspective";
}

// The angular projections (glint/render/camera_angular.h).
inline bool is_angular(CameraType type) {
    return type == CameraType::fisheye || type == CameraType::ultra_wide_angle ||
           type == CameraType::panoramic || type == CameraType::spherical;
}

struct CameraDesc {
    CameraType type = CameraType::perspective;
    Vec3d position{0.0, 0.0, 0.0};
    Vec3d look_at{0.0, 0.0, -1.0};
    Vec3d up{0.0, 1.0, 0.0};
    double fov_degrees = 45.0;    // vertical field of view (perspective)
    double height = 2.0;          // height of the view in world units (orthographic)
    std::optional<double> aspect; // width / height; defaults to the image's
    // POV-Ray's camera model (docs/scene-format.md "Camera vectors"): when set, the view is
    // spanned by these vectors as given, lengths included, and look_at, up, fov, height and
    // aspect are not used. A pixel at normalised offsets x0, y0 in [-1/2, 1/2] (left to right,
    // bottom to top) looks along direction + x0·right + y0·up. Either handedness is allowed.
    struct Vectors {
        Vec3d direction, right, up;
    };
    std::optional<Vectors> vectors;
    // The cylinder camera (CameraType::cylinder): POV-Ray's type 1 (vertical axis along up,
    // fixed viewpoint), 2 (horizontal axis along right, fixed viewpoint), 3 (vertical axis, the
    // viewpoint moving along it) or 4 (horizontal axis, moving), and the angle in degrees the
    // image spans around the axis (include/glint/render/camera_cylinder.h).
    int cylinder = 1;
    // The angle the cylinder, fisheye, ultra_wide_angle camera spans (90 unless written), the
    // spherical camera's horizontal angle and its vertical one (360 and half the horizontal
    // unless written; glint/render/camera_angular.h).
    double angle_degrees = 90.0;
    double vertical_angle_degrees = 45.0;
};

struct PluginDesc {
    std::string type;
    std::string name; // the scene's name for it, or "" for anonymous ones
    ParamValues params;
    SourceLoc loc;
    // The colour space its colours are written in (materials and lights: their `colorspace`
    // key; glTF's: glint/image/colour_config.h k_builtin_lin_rec709); empty: the scene's.
    std::string colorspace{};
};

enum class ShapeKind {
    sphere,
    plane,
    polygon,
    mesh,
    instance,
    box,
    cylinder,
    cone,
    disc,
    torus,
    text,
    prism,
    quadric,
    poly,
    superellipsoid,
    lathe,
    csg
};

// A text shape (docs/scene-format.md "text"): the font as the scene names it and the file found,
// the string, the extrusion depth and per-character offset, and its laid-out glyphs (object
// space, glint/geometry/font.h), each one extruded glyph solid.
struct TextDesc {
    std::string font, font_path, string;
    double thickness = 1.0;
    Vec3d offset{0.0};
    std::vector<std::shared_ptr<const GlyphOutline>> glyphs;
};

struct ShapeDesc {
    ShapeKind kind = ShapeKind::sphere;
    SourceLoc loc;
    Mat4d transform; // object -> world (row vectors), identity by default
    std::uint32_t material = 0;
    // Which rays see it (glint/core/visibility.h; POV-Ray's no_image, no_reflection, no_shadow).
    // An instance's applies on top of its definition's shapes' own.
    std::uint8_t visibility = k_seen_by_all;

    // sphere
    Vec3d center{0.0};
    double radius = 1.0;
    double graze_tolerance = 0.0; // object space; a line with r² − l² ≤ this misses (POV-Ray)
    // plane
    Vec3d point{0.0};
    Vec3d normal{0.0, 1.0, 0.0};
    // polygon (vertices) and mesh (vertices + triangles)
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices; // three per triangle
    // mesh inside a csg: the direction of the inside test's ray (glint/geometry/mesh_solid.h)
    Vec3d inside_vector{0.0, 0.0, 1.0};
    // mesh, optional per-vertex attributes: empty, or one entry per vertex. Normals are in object
    // space (transformed by the inverse transpose); uvs are two doubles per vertex (u, v).
    std::vector<Vec3d> normals;
    std::vector<double> uvs;
    // Optional, three doubles per vertex: a linear RGB colour that multiplies the material's
    // base colour (glTF COLOR_0); meshes only, not subdivided ones.
    std::vector<double> colors;
    // mesh with `subdivision`: the cage (vertices above, faces here); `indices` stays empty and
    // the commit stage refines it with OpenSubdiv.
    std::optional<SubdivisionDesc> subdivision;
    // instance: index into SceneDesc::definitions
    std::uint32_t definition = 0;
    // box, cylinder, cone, disc, torus, prism, quadric, poly: the object-space solid
    // (glint/geometry/solid.h; a prism is an extruded outline, SolidKind::glyph); its
    // to_render/to_object stay identity here, the commit stage composes `transform` into them.
    SolidShape solid;
    // text: shared by every copy of the shape
    std::shared_ptr<const TextDesc> text;
    // csg (docs/scene-format.md "csg"): the operation (CsgOp::group is `union`), its children
    // (solids and csg nodes, each placed by its own transform inside this one's), the solids that
    // clip it (their intersection), and whether it is inverted. `material_given`: the shape wrote
    // `material`; a csg child without one takes its parent's, and so does a definition's shape
    // placed by an instance that names one.
    CsgOp csg_op = CsgOp::group;
    bool inverse = false;
    std::vector<ShapeDesc> children;
    std::vector<ShapeDesc> clipped_by;
    std::vector<ShapeDesc> bounded_by; // POV-Ray's bound on a top-level csg (geometry/csg.h)
    bool material_given = false;
};

// Gives `material` to the shape unless it names its own, and the same down its csg children
// with their parent's: a csg child without a material takes its parent's, and a definition's
// shape placed by an instance that names one takes the instance's.
void inherit_material(ShapeDesc& shape, std::uint32_t material);

inline bool is_solid_kind(ShapeKind k) {
    return k == ShapeKind::box || k == ShapeKind::cylinder || k == ShapeKind::cone ||
           k == ShapeKind::disc || k == ShapeKind::torus || k == ShapeKind::text ||
           k == ShapeKind::prism || k == ShapeKind::quadric || k == ShapeKind::poly ||
           k == ShapeKind::superellipsoid || k == ShapeKind::lathe;
}

// A named, reusable group of shapes placed by instances.
struct DefinitionDesc {
    std::string name;
    SourceLoc loc;
    std::vector<ShapeDesc> shapes;
};

struct SceneDesc {
    std::string file;
    ImageDesc image;
    QualityDesc quality;
    CameraDesc camera;
    Color background{0.0f};
    // `colors: {colorspace: NAME}`: the colour space the scene's colours are written in (a
    // space, alias or role of the OCIO config); empty: the rendering space (docs/colour.md).
    std::string colorspace;
    SourceLoc colorspace_loc; // where the scene wrote it
    // A texture seen by rays that hit nothing, looked up at the ray's unit direction (POV-Ray's
    // sky_sphere); it replaces `background` when given.
    std::optional<PluginDesc> sky;
    std::optional<Fog> fog;            // POV-Ray's fog over every ray outside objects
    std::vector<PluginDesc> materials; // index 0 is the default material
    std::vector<PluginDesc> lights;
    PluginDesc integrator;
    std::vector<DefinitionDesc> definitions;
    std::vector<ShapeDesc> shapes;
    double fps = 24.0; // animation: {fps: N}; frames are numbered, keys are by frame
    // The scene file and every file it includes (canonical paths): no output may replace one.
    std::vector<std::string> input_files;
};

class PluginRegistry;
class Logger;

struct ValidateOptions {
    Logger* log = nullptr;           // warnings of imported glTF files, defaults chosen
    bool standalone_gltf = false;    // the document is a bare .gltf/.glb: add a camera and a light
    const StopToken* stop = nullptr; // polled per shape and before large arrays (core/stop.h)
};

// The integrator of a scene that names none.
inline constexpr const char* k_default_integrator = "whitted";

// Validates a loaded document against the scene format and the plugins' schemas; throws
// Error(scene) listing every problem found, each with its file:line:col.
SceneDesc validate_scene(const ir::Node& document, const PluginRegistry& registry,
                         const ValidateOptions& options = {});

} // namespace glint

namespace glint {
// Stages 1 and 2 together: load the file and its includes, apply `--set` overrides in order,
// validate. Throws Error with every problem found.
// `frame` evaluates keyframed values; `animated` (if given) reports whether there were any.
// A .gltf/.glb path is a scene of its own (docs/gltf.md "On its own"); `log` receives import
// warnings and the defaults chosen. `preset` (from --preset) names a quality preset that beats
// the file's quality.preset; either fills only the knobs that neither the file nor the
// overrides wrote. A .pov path is read by the SDL reader with `pov` (its frame is `frame`).
SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides,
                     const PluginRegistry& registry, double frame = 0.0, bool* animated = nullptr,
                     Logger* log = nullptr, const std::string& preset = "",
                     const PovOptions& pov = {}, const StopToken* stop = nullptr);
} // namespace glint
