// warp { … } (POV-Ray 3.7 reference §3.4.7.5.5), read into Pigment::warps; the IR's `warps`
// parameter draws them (glint/render/warp.h, where each formula is measured).
#include "pov_reader.h"

#include <algorithm>

namespace glint::pov {

namespace {

// The unit vector of v, or nothing for the zero vector.
bool unit(Vec3d& v) {
    const double length = v.length();
    if (!(length > 0.0)) return false;
    v /= length;
    return true;
}

} // namespace

void Reader::warp_block(const Token& keyword, Pigment& p, bool classic) {
    expect("{", "after warp");
    if (p.is_normal) {
        // Where POV-Ray samples a warped normal pattern is not measured; glint warps colours.
        unsupported(keyword, "warp in a normal");
        skip_past("}", keyword);
        return;
    }
    const Token kind = next();
    if (kind.is("}")) fail(kind.loc, "empty warp (expected a warp type such as repeat)");
    const std::string w = kind.kind == TokenKind::identifier ? kind.text : "";
    WarpStep s;
    if (w == "turbulence") {
        s.kind = WarpStep::Kind::turbulence;
        s.vector = vec3();
        for (;;) {
            const Token i = next();
            if (i.is("}")) break;
            if (i.is_word("octaves"))
                s.octaves = static_cast<int>(number()); // truncated, as the manual says
            else if (i.is_word("omega"))
                s.omega = number();
            else if (i.is_word("lambda"))
                s.lambda = number();
            else
                fail(i.loc, "expected octaves, omega, lambda or '}' in warp, got " + i.describe());
        }
        // Before any transform or warp, a turbulence warp is classic turbulence (§3.4.7.5.5.8:
        // that is applied first, as this would be); the IR keeps that form.
        if (classic) {
            p.turbulence = s.vector;
            p.octaves = s.octaves;
            p.omega = s.omega;
            p.lambda = s.lambda;
            return;
        }
        s.octaves = std::clamp(s.octaves, 1, 9);
    } else if (w == "repeat") {
        s.kind = WarpStep::Kind::repeat;
        s.vector = vec3();
        const int nonzero = (s.vector.x != 0.0) + (s.vector.y != 0.0) + (s.vector.z != 0.0);
        if (nonzero != 1)
            fail(kind.loc, "warp repeat: can only repeat along one axis (expected a vector with "
                           "one non-zero component)");
        for (;;) {
            const Token i = next();
            if (i.is("}")) break;
            if (i.is_word("offset"))
                s.offset = vec3();
            else if (i.is_word("flip")) {
                const Vec3d f = vec3();
                s.flip = Vec3d(f.x != 0.0, f.y != 0.0, f.z != 0.0);
            } else
                fail(i.loc, "expected offset, flip or '}' in warp repeat, got " + i.describe());
        }
    } else if (w == "black_hole") {
        s.kind = WarpStep::Kind::black_hole;
        s.vector = vec3();
        optional_comma();
        s.radius = number();
        if (!(s.radius > 0.0)) fail(kind.loc, "warp black_hole: radius not above 0");
        for (;;) {
            const Token i = next();
            if (i.is("}")) break;
            if (i.is_word("strength"))
                s.strength = number();
            else if (i.is_word("falloff"))
                s.falloff = number();
            else if (i.is_word("inverse"))
                s.inverse_hole = true;
            else if (i.is_word("repeat"))
                s.offset = vec3();
            else if (i.is_word("turbulence") || i.is_word("type")) {
                // turbulence jitters each copy "by a different random amount": POV-Ray's random
                // numbers, which glint does not reproduce; `type` is undocumented.
                unsupported(i, "warp black_hole " + i.text);
                skip_past("}", keyword);
                return;
            } else
                fail(i.loc, "expected strength, falloff, inverse, repeat or '}' in warp "
                            "black_hole, got " +
                                i.describe());
        }
        if (s.falloff < 0.0) fail(kind.loc, "warp black_hole: falloff below 0");
        // POV-Ray's own corrections (§3.4.7.5.5.1, measured): per repeated axis a centre closer
        // to the cell's edge than the radius is moved to the radius, silently, and a cell too
        // small for the hole is widened to centre + radius, with a warning.
        for (int a = 0; a < 3; ++a) {
            if (s.offset[a] == 0.0) continue;
            if (s.offset[a] < 0.0) {
                unsupported(kind, "warp black_hole with a negative repeat");
                return;
            }
            s.vector[a] = std::max(s.vector[a], s.radius);
            if (s.offset[a] < s.vector[a] + s.radius) {
                if (m_log)
                    m_log->warn(kind.loc.to_string() + ": black hole repeat vector " + "xyz"[a] +
                                " too small; widened to centre + radius");
                s.offset[a] = s.vector[a] + s.radius;
            }
        }
    } else if (w == "planar") {
        s.kind = WarpStep::Kind::planar;
        s.vector = Vec3d(0, 0, 1);
        if (!peek().is("}")) {
            s.vector = vec3();
            optional_comma();
            s.distance = number();
            if (!unit(s.vector)) fail(kind.loc, "warp planar: zero normal");
        }
        expect("}", "to close warp planar");
    } else if (w == "spherical" || w == "cylindrical" || w == "toroidal") {
        s.kind = w == "spherical"     ? WarpStep::Kind::spherical
                 : w == "cylindrical" ? WarpStep::Kind::cylindrical
                                      : WarpStep::Kind::toroidal;
        s.vector = Vec3d(0, 0, 1);
        for (;;) {
            const Token i = next();
            if (i.is("}")) break;
            if (i.is_word("orientation")) {
                s.vector = vec3();
                if (!unit(s.vector)) fail(i.loc, "warp " + w + ": zero orientation");
            } else if (i.is_word("dist_exp"))
                s.dist_exp = number();
            else if (i.is_word("major_radius") && w == "toroidal")
                s.major_radius = number();
            else
                fail(i.loc, "expected orientation, dist_exp" +
                                std::string(w == "toroidal" ? ", major_radius" : "") +
                                " or '}' in warp " + w + ", got " + i.describe());
        }
    } else if (w == "cubic") {
        s.kind = WarpStep::Kind::cubic;
        expect("}", "to close warp cubic");
    } else {
        unsupported(kind, "warp " + w);
        skip_past("}", keyword);
        return;
    }
    // The transforms written since the last warp become a step of their own, so that the
    // warps and transforms apply in the order written.
    if (p.transform != Mat4d()) {
        WarpStep t;
        t.kind = WarpStep::Kind::transform;
        t.transform = p.transform;
        t.inverse = p.transform.inverse();
        p.warps.push_back(t);
        p.transform = Mat4d();
    }
    p.warps.push_back(s);
}

} // namespace glint::pov
