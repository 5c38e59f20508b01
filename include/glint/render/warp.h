#pragma once
// Warps: POV-Ray's `warp { }` pattern modifiers (reference manual §3.4.7.5.5), which move the
// point a pattern is evaluated at in well-defined geometric ways, interleaved with transforms.
// A texture's `warps` parameter lists them in the order POV-Ray writes them; each acts on the
// pattern as the steps before it left it ("Multiple warps and transformations are evaluated in
// the order in which you specify them", §3.4.7.5.5). For the point that means the reverse order:
// the texture's `transform` is undone first, then the last step, ..., then the first, then
// classic turbulence (§3.4.7.5.5.8: "First any turbulence not inside a warp statement is
// applied"), then the pattern.
//
// Every formula below was measured against POV-Ray 3.7.0.10: `#debug` of
// `function { pigment { function { (x + 50) / 100 } color_map { [0 rgb 0] [1 rgb 1] } WARP } }`
// (and y, z) gives the point POV-Ray evaluates, to 1e-6 (docs/povray-compat.md "Warps").
#include "glint/core/math.h"

#include <vector>

namespace glint {

struct WarpStep {
    enum class Kind {
        transform,   // a transform between warps: the point goes through its inverse
        repeat,      // §3.4.7.5.5.2: a slice of the pattern repeated along one axis
        black_hole,  // §3.4.7.5.5.1: points inside a sphere pushed from (or towards) its centre
        turbulence,  // §3.4.7.5.5.3: Perlin's random walk, at this place in the order
        planar,      // §3.4.7.5.5.7: the pattern of one plane, extruded along z
        spherical,   // §3.4.7.5.5.7: the image map's mappings, as a warp
        cylindrical, //
        toroidal,    //
        cubic,       // §3.4.7.5.5.7: the box's uv layout
    };
    Kind kind = Kind::transform;
    Mat4d transform;           // transform: the step's transform (row vectors, p' = p·M)
    Mat4d inverse;             // and its inverse, which the point goes through
    Vec3d vector{0, 0, 0};     // repeat: the width along its axis; black_hole: the centre;
                               // turbulence: the amount; planar: the plane's unit normal;
                               // spherical, cylindrical, toroidal: the unit orientation
    Vec3d offset{0, 0, 0};     // repeat: added per copy; black_hole: the repeat cell (0: none)
    Vec3d flip{0, 0, 0};       // repeat: 1 on the axes mirrored in every other copy
    double radius = 1.0;       // black_hole
    double strength = 1.0;     // black_hole
    double falloff = 2.0;      // black_hole
    bool inverse_hole = false; // black_hole: points pushed towards the centre instead
    double distance = 0.0;     // planar: the plane's distance along its normal
    double dist_exp = 0.0;     // spherical, cylindrical, toroidal
    double major_radius = 1.0; // toroidal
    int octaves = 6;           // turbulence
    double omega = 0.5, lambda = 2.0;
    bool operator==(const WarpStep&) const = default;
};

using WarpList = std::vector<WarpStep>;

// The point of the pattern seen at q through one step.
Vec3d warp_point(const WarpStep& step, const Vec3d& q);
// Through every step, the last first (the order above).
Vec3d warp_point(const WarpList& warps, Vec3d q);

} // namespace glint
