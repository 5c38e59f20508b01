#pragma once
// The values of the SDL interpreter: numbers, vectors and colours (POV-Ray's promotion rules,
// reference §3.3.1.5–3.3.1.7), strings, arrays, and the scene items a `#declare` can hold
// (pigment, finish, interior, texture, object, camera, light). Items are immutable once made;
// a modifier applied to a declared item works on a copy.
#include "glint/core/error.h"
#include "glint/core/math.h"
#include "glint/core/visibility.h"
#include "glint/geometry/lathe.h"
#include "glint/geometry/polygon.h"
#include "glint/render/warp.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace glint::pov {

// One use of a feature glint cannot express yet. Items remember theirs, and only the items
// that end up in the scene report them: declaring a marble texture in an include is no error.
struct Use {
    std::string feature;
    SourceLoc loc;
    std::uint64_t order = 0; // when it was read, to list features in the order of the file
};
using Uses = std::vector<Use>;

// A vector of 2 to 5 components; colours are rgbft (5 components, `color` set).
struct Vector {
    std::array<double, 5> c{0.0, 0.0, 0.0, 0.0, 0.0};
    int size = 3;
    bool color = false;
};

struct Pigment;

// One entry of a color_map or pigment_map (reference §3.4.6.1.2–3): a colour, or a pigment.
struct MapEntry {
    double value = 0.0;
    Vector color{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    std::shared_ptr<const Pigment> pigment; // pigment_map entries
};

// An image_map (reference §3.4.7.6, §3.4.7.7): the file and its bitmap modifiers.
struct ImageMap {
    std::string file;   // as found on the search path (as written when it was not found)
    std::string format; // the BITMAP_TYPE keyword (png, jpeg, ...), or the file's extension
    int map_type = 0;   // 0 planar, 1 spherical, 2 cylindrical, 5 torus
    bool once = false;
    int interpolate = 0; // 0 none, 2 bilinear, 3 bicubic, 4 normalized distance
    double filter_all = 0.0, transmit_all = 0.0;
    std::optional<double> gamma; // `gamma G`
    bool gamma_srgb = false;     // `gamma srgb`
    // Set by the filter_transmit copy of a pigment (pov_ir_textures.cpp): the image's (f, t, 0).
    bool filter_transmit = false;
};

struct Pigment {
    // pattern: a colour-mapped pattern named by `pattern` (gradient, bozo, wood, ...);
    // checker, hexagon and brick: the colour-list patterns (color1..3 or slot pigments); image:
    // an image_map.
    enum class Kind { color, checker, pattern, hexagon, brick, image } kind = Kind::color;
    ImageMap image;
    Vector color{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};  // POV-Ray's default pigment is black
    Vector color1{{0.0, 0.0, 1.0, 0.0, 0.0}, 5, true}; // checker defaults: blue and green
    Vector color2{{0.0, 1.0, 0.0, 0.0, 0.0}, 5, true};
    Vector color3{{1.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    std::array<std::shared_ptr<const Pigment>, 3> slots; // `checker pigment {…}, pigment {…}`
    Mat4d transform; // pattern space -> world (row vectors, p' = p·M)
    // warp { } (reference §3.4.7.5.5) with the transforms between warps, in the order written
    // (glint/render/warp.h); `transform` then holds only what follows the last one.
    WarpList warps;
    bool given = false; // written in the scene (not the default)
    // Patterns and their modifiers (reference §3.4.7.5).
    std::string pattern;
    std::string keyword;      // the SDL pattern name (spotted and bumps share bozo's plugin)
    Vec3d direction{1, 0, 0}; // gradient
    double arms = 1.0;        // spiral1, spiral2
    double agate_turb = 1.0;  // agate's built-in turbulence (measured: `agate` is agate_turb 1)
    // crackle's modifiers and their defaults (§3.4.7.2.3)
    Vec3d crackle_form{-1, 1, 0};
    double metric = 2.0, offset = 0.0;
    bool solid = false;
    std::vector<MapEntry> map;
    bool map_given = false;
    bool is_map = false; // a declared color_map / pigment_map, not a pigment
    // A normal { } (reference §3.4.6.2) is held as a pattern pigment marked is_normal, with the
    // Amount after its pattern (or bump_size) and its accuracy; its colour parts are unused.
    bool is_normal = false;
    double amount = 0.5, accuracy = 0.02;
    std::string wave; // empty: the pattern's default
    double exponent = 1.0, frequency = 1.0, phase = 0.0;
    Vec3d turbulence{0, 0, 0};
    int octaves = 6;
    double omega = 0.5, lambda = 2.0;
    Vec3d brick_size{8, 3, 4.5};
    double mortar = 0.5;
    Uses uses;
};

// POV-Ray 3.7's default finish (povray-3.7.md §3); `#default { finish {…} }` replaces it.
struct Finish {
    Vector ambient{{0.1, 0.1, 0.1, 0.0, 0.0}, 5, true};
    Vector emission{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    double diffuse = 0.6, brilliance = 1.0, phong = 0.0, phong_size = 40.0, specular = 0.0,
           roughness = 0.05, metallic = 0.0;
    Vector reflection{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    std::optional<Vector> reflection_min;
    double reflection_falloff = 1.0, reflection_metallic = 0.0, reflection_exponent = 1.0;
    bool fresnel = false, conserve_energy = false;
    std::optional<double> ior; // the 3.1 syntax `finish { ior … }`
    Uses uses;
};

struct Interior {
    double ior = 1.0, fade_distance = 0.0, fade_power = 0.0;
    Vector fade_color{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    Uses uses;
};

struct TextureMap;

struct Texture {
    Pigment pigment;
    std::optional<Pigment> normal; // normal { }: a Pigment marked is_normal
    Finish finish;
    // The layers stacked on this one (reference manual "Layered Textures"), bottom first, each
    // without layers of its own.
    std::vector<Texture> layers;
    // `PATTERN … texture_map { … }` (reference manual "Texture Maps"): when set, the texture is
    // its entries, and pigment, normal and finish are unused.
    std::shared_ptr<const TextureMap> map;
    Uses uses;
};

// A texture_map: the pattern with its modifiers (a pattern pigment whose colour map is unused)
// and the entries' values and textures, in order.
struct TextureMap {
    Pigment pattern;
    std::vector<std::pair<double, Texture>> entries;
};

// material { texture {…} interior {…} }: what it sets, applied to an object as written.
struct Material {
    std::optional<Texture> texture;
    std::optional<Interior> interior;
};

struct Triangle {
    std::array<Vec3d, 3> p;
    std::optional<std::array<Vec3d, 3>> n; // smooth_triangle
};

struct Object {
    // csg: intersection, difference or merge (reference §3.4.6); a union is a group, flattened
    // into its children unless it sits inside a csg.
    enum class Kind {
        sphere,
        plane,
        box,
        mesh,
        group,
        cylinder,
        cone,
        disc,
        torus,
        superellipsoid, // <e, n>: `number`, `number2`
        lathe,          // `lathe_spline`, `lathe_points`
        text,
        prism,   // linear_sweep: `contours` joined by `lathe_spline`, heights `number`, `number2`
        poly,    // quadric, cubic, quartic, poly, polynomial: `number` is the order
        polygon, // its sub-polygons as outlines with holes: `regions`
        csg
    } kind = Kind::sphere;
    enum class Csg { intersection, difference, merge } csg = Csg::intersection;
    bool inverse = false; // `inverse`: the complement
    // no_image, no_reflection, no_shadow (reference §3.4.5.5.6–8): the ray classes that see it
    // (core/visibility.h); a union's apply to all its parts.
    std::uint8_t visibility = k_seen_by_all;
    bool double_illuminate = false; // §3.4.5.5.9; a union's holds for all its parts
    std::vector<std::shared_ptr<const Object>> clip; // `clipped_by { … }`: what is kept
    // `bounded_by { … }` of a quadric or poly: which rays see it (docs/povray-compat.md)
    std::vector<std::shared_ptr<const Object>> bound;
    SourceLoc loc;
    // sphere centre; plane normal; box corners; cylinder and cone base and cap; disc centre and
    // normal
    Vec3d a, b;
    // sphere, cylinder and disc radius; plane distance along the normal; cone base radius; torus
    // major radius
    double number = 0.0;
    double number2 = 0.0;               // cone cap radius; disc hole radius; torus minor radius
    bool open = false;                  // cylinder, cone
    std::optional<Vec3d> inside_vector; // mesh: a solid in CSG (§3.4.2.2.3)
    // text: the font file (found on the library path, else as written), the string; its
    // thickness is `number` and its per-character offset `a`
    std::string font, text;
    // poly: POV-Ray's poly coefficients, in its order (glint/geometry/polynomial.h)
    std::vector<double> coefficients;
    // prism: its sub-prisms, each a closed outline of <x, z> points (linear_spline: first point
    // not repeated; the curved splines: as written, control points included)
    std::vector<std::vector<std::array<double, 2>>> contours;
    // lathe: its spline and <r, y> points, as written; prism: its spline
    LatheSpline lathe_spline = LatheSpline::linear;
    bool conic = false; // prism: conic_sweep
    std::vector<std::array<double, 2>> lathe_points;
    std::vector<PolygonRegion> regions; // polygon
    std::vector<Triangle> triangles;
    std::vector<std::shared_ptr<const Object>> children; // union and csg
    std::optional<Texture> texture; // unset: inherit (a union's) or the default texture
    std::optional<Interior> interior;
    Mat4d transform;  // object -> world (leaves; a union's or csg's go to its children)
    int textures = 0; // texture blocks given: more than one is a layered texture
    // A declared sky_sphere is held as a group carrying its pigments, bottom first, with its
    // transforms applied (used only by sky_sphere { Identifier }).
    std::vector<Pigment> sky;
    Uses uses;
};

struct Camera {
    bool orthographic = false;
    // `cylinder N` (1–4; 0: not a cylinder camera) and its angle around the axis in degrees,
    // 90 unless written (measured; glint/render/camera_cylinder.h).
    int cylinder = 0;
    double cylinder_angle = 90.0;
    // fisheye, ultra_wide_angle, panoramic or spherical (empty: none of them;
    // glint/render/camera_angular.h), its angle in degrees as written (POV-Ray's default, 90 or
    // for spherical 360, applies when none is; panoramic has none) and the spherical camera's
    // vertical angle as written (half the horizontal one when none is).
    std::string angular;
    std::optional<double> angular_angle, vertical_angle;
    Vec3d location{0, 0, 0}, direction{0, 0, 1}, up{0, 1, 0}, right{1.33, 0, 0}, sky{0, 1, 0};
    // For the orthographic camera's second mode (pov_items.cpp, camera_block): the look_at
    // point (POV-Ray's default <0, 0, 1>, kept even when none is written), whether right or up
    // was ever written, and whether the view has been sized from them already.
    Vec3d look_at{0, 0, 1};
    bool right_or_up_written = false;
    bool ortho_sized = false;
    Uses uses;
    SourceLoc loc;
};

struct Light {
    enum class Kind { point, spot, parallel } kind = Kind::point;
    Vec3d position{0, 0, 0}, point_at{0, 0, 1};
    Vector color{{1.0, 1.0, 1.0, 0.0, 0.0}, 5, true};
    double radius = 30.0, falloff = 45.0, tightness = 0.0, fade_distance = 0.0, fade_power = 0.0;
    bool shadowless = false;
    // media_attenuation on: fog and media dim the light on its way (reference §3.4.8.1.9); where
    // it was written.
    std::optional<SourceLoc> media_attenuation;
    Uses uses;
    SourceLoc loc;
};

// fog { … } (reference manual §3.4.3.3).
struct Fog {
    int type = 1; // 1 constant, 2 ground
    double distance = 0.0, offset = 0.0, altitude = 0.0;
    Vector color{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    Vec3d up{0, 1, 0};
    SourceLoc loc;
};

// A `transform { … }` value.
struct Transform {
    Mat4d m;
};

struct Array;
using Value = std::variant<
    std::monostate, double, Vector, std::string, std::shared_ptr<Array>,
    std::shared_ptr<const Transform>, std::shared_ptr<const Pigment>, std::shared_ptr<const Finish>,
    std::shared_ptr<const Interior>, std::shared_ptr<const Texture>, std::shared_ptr<const Object>,
    std::shared_ptr<const Camera>, std::shared_ptr<const Light>, std::shared_ptr<const Material>>;

struct Array {
    std::vector<int> dims;
    std::vector<Value> items; // row-major; monostate = not yet assigned
};

// A float or vector as an rgbft colour: a float is grey (filter and transmit 0), three
// components are rgb, four rgbf, five rgbft.
Vector as_color(const Value& v);

// "a float", "a vector", "an object": for "expected X, got Y" messages.
std::string type_name(const Value& v);

} // namespace glint::pov
