#include "pov_warp_text.h"

#include "pov_text.h"

namespace glint {

using pov_text::num;
using pov_text::vec;

std::string pov_warp_text(const WarpList& warps) {
    std::string out;
    for (const WarpStep& s : warps) {
        using K = WarpStep::Kind;
        switch (s.kind) {
        case K::transform:
            out += " " + pov_text::matrix(s.transform);
            continue;
        case K::repeat:
            out += " warp { repeat " + vec(s.vector) + " offset " + vec(s.offset) + " flip " +
                   vec(s.flip) + " }";
            continue;
        case K::black_hole:
            out += " warp { black_hole " + vec(s.vector) + ", " + num(s.radius) + " strength " +
                   num(s.strength) + " falloff " + num(s.falloff) +
                   (s.inverse_hole ? " inverse" : "") + " repeat " + vec(s.offset) + " }";
            continue;
        case K::turbulence:
            out += " warp { turbulence " + vec(s.vector) + " octaves " + std::to_string(s.octaves) +
                   " omega " + num(s.omega) + " lambda " + num(s.lambda) + " }";
            continue;
        case K::planar:
            out += " warp { planar " + vec(s.vector) + ", " + num(s.distance) + " }";
            continue;
        case K::spherical:
        case K::cylindrical:
        case K::toroidal:
            out += std::string(" warp { ") +
                   (s.kind == K::spherical     ? "spherical"
                    : s.kind == K::cylindrical ? "cylindrical"
                                               : "toroidal") +
                   " orientation " + vec(s.vector) + " dist_exp " + num(s.dist_exp) +
                   (s.kind == K::toroidal ? " major_radius " + num(s.major_radius) : "") + " }";
            continue;
        case K::cubic:
            out += " warp { cubic }";
            continue;
        }
    }
    return out;
}

} // namespace glint
