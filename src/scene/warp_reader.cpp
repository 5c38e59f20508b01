#include "warp_reader.h"

#include "object_reader.h"
#include "transform_reader.h"

#include <cmath>

namespace glint {

namespace {

constexpr double k_max_component = 1e9;

// A vector key within +-1e9, or the fallback (reported when out of range).
Vec3d bounded_vec3(ObjectReader& r, const std::string& key, const Vec3d& fallback) {
    const Vec3d v = r.vec3(key, fallback);
    if (max_abs_component(v) > k_max_component) {
        r.error(key, "out of range (expected components within +-1e+09)");
        return fallback;
    }
    return v;
}

// A direction key, normalised (orientation, normal): zero is reported.
Vec3d unit_vec3(ObjectReader& r, const std::string& key, const Vec3d& fallback) {
    const Vec3d v = bounded_vec3(r, key, fallback);
    if (v.length() == 0.0) {
        r.error(key, "zero vector (expected a direction)");
        return fallback;
    }
    return v / v.length();
}

bool read_repeat(ObjectReader& r, WarpStep& s) {
    const auto direction = r.required_vec3("direction");
    if (!direction) return false;
    const int nonzero = (direction->x != 0.0) + (direction->y != 0.0) + (direction->z != 0.0);
    if (nonzero != 1 || max_abs_component(*direction) > k_max_component) {
        // POV-Ray: "Can only repeat along 1 axis."
        r.error("direction", "not along one axis (expected a vector with exactly one non-zero "
                             "component, within +-1e+09)");
        return false;
    }
    s.vector = *direction;
    s.offset = bounded_vec3(r, "offset", Vec3d(0, 0, 0));
    const Vec3d flip = bounded_vec3(r, "flip", Vec3d(0, 0, 0));
    s.flip = Vec3d(flip.x != 0.0, flip.y != 0.0, flip.z != 0.0);
    return true;
}

bool read_black_hole(ObjectReader& r, WarpStep& s) {
    const auto center = r.required_vec3("center");
    if (!r.has("radius")) {
        r.error("radius", "missing (expected a number > 0)");
        return false;
    }
    s.radius = r.positive_number("radius", 1.0, k_max_component);
    s.strength = r.number("strength", 1.0, -k_max_component, k_max_component);
    s.falloff = r.number("falloff", 2.0, 0.0, 1e6);
    s.inverse_hole = r.boolean("inverse", false);
    s.offset = bounded_vec3(r, "repeat", Vec3d(0, 0, 0));
    if (!center || max_abs_component(*center) > k_max_component) return false;
    s.vector = *center;
    // §3.4.7.5.5.1: "each black hole must be totally enclosed within each block": for each
    // repeated axis radius <= centre <= repeat - radius. POV-Ray moves or widens what breaks
    // it (the SDL reader does so, as POV-Ray); a glint scene says what it means.
    for (int a = 0; a < 3; ++a) {
        const double cell = s.offset[a];
        if (cell == 0.0) continue;
        const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
        if (cell < 0.0) {
            r.error("repeat", std::string("negative along ") + axis +
                                  " (expected 0 for no repeat, or the cell's width)");
            return false;
        }
        if (s.vector[a] < s.radius || s.vector[a] + s.radius > cell) {
            r.error("repeat", std::string("the hole leaves its cell along ") + axis +
                                  " (expected radius <= center <= repeat - radius, got center " +
                                  format_number(s.vector[a]) + ", radius " +
                                  format_number(s.radius) + ", repeat " + format_number(cell) +
                                  ")");
            return false;
        }
    }
    return true;
}

} // namespace

WarpList read_warps(const ir::Node& node, const std::string& subject, Diagnostics& diagnostics) {
    WarpList warps;
    if (node.kind != ir::NodeKind::sequence) {
        diagnostics.error(node.loc, subject +
                                        ": not a list (expected a list of warps such as "
                                        "{type: repeat, direction: [2, 0, 0]}, got " +
                                        node.describe() + ")");
        return warps;
    }
    if (node.items.size() > 64) {
        diagnostics.error(node.loc, subject + ": more than 64 warps");
        return warps;
    }
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const ir::Node& item = *node.items[i];
        const std::string item_subject = subject + "[" + std::to_string(i) + "]";
        if (item.kind != ir::NodeKind::map) {
            diagnostics.error(item.loc, item_subject +
                                            ": not a warp (expected a map with a type, "
                                            "got " +
                                            item.describe() + ")");
            continue;
        }
        ObjectReader r(item, item_subject, diagnostics);
        const auto type = r.required_string("type");
        if (!type) continue;
        WarpStep s;
        bool ok = true;
        if (*type == "transform") {
            s.kind = WarpStep::Kind::transform;
            if (const ir::Node* t = r.get("transform")) {
                s.transform = read_transform_ops(*t, r.subject("transform"), diagnostics);
                s.inverse = s.transform.inverse();
            } else {
                r.error("transform", "missing (expected a list of operations)");
                ok = false;
            }
        } else if (*type == "repeat") {
            s.kind = WarpStep::Kind::repeat;
            ok = read_repeat(r, s);
        } else if (*type == "black_hole") {
            s.kind = WarpStep::Kind::black_hole;
            ok = read_black_hole(r, s);
        } else if (*type == "turbulence") {
            s.kind = WarpStep::Kind::turbulence;
            const auto amount = r.required_vec3("amount");
            ok = amount && max_abs_component(*amount) <= k_max_component;
            if (amount && !ok)
                r.error("amount", "out of range (expected components within +-1e+09)");
            if (ok) s.vector = *amount;
            s.octaves = r.integer("octaves", 6, 1, 9);
            s.omega = r.number("omega", 0.5, -1e6, 1e6);
            s.lambda = r.number("lambda", 2.0, -1e6, 1e6);
        } else if (*type == "planar") {
            s.kind = WarpStep::Kind::planar;
            s.vector = unit_vec3(r, "normal", Vec3d(0, 0, 1));
            s.distance = r.number("distance", 0.0, -k_max_component, k_max_component);
        } else if (*type == "spherical" || *type == "cylindrical" || *type == "toroidal") {
            s.kind = *type == "spherical"     ? WarpStep::Kind::spherical
                     : *type == "cylindrical" ? WarpStep::Kind::cylindrical
                                              : WarpStep::Kind::toroidal;
            s.vector = unit_vec3(r, "orientation", Vec3d(0, 0, 1));
            s.dist_exp = r.number("dist_exp", 0.0, -1e3, 1e3);
            if (s.kind == WarpStep::Kind::toroidal)
                s.major_radius = r.number("major_radius", 1.0, -k_max_component, k_max_component);
        } else if (*type == "cubic") {
            s.kind = WarpStep::Kind::cubic;
        } else {
            r.error("type", "unknown warp type \"" + *type +
                                "\" (expected one of: transform, repeat, black_hole, turbulence, "
                                "planar, spherical, cylindrical, toroidal, cubic)");
            continue; // its other keys mean nothing without a known type
        }
        r.finish();
        if (ok) warps.push_back(s);
    }
    return warps;
}

} // namespace glint
