#pragma once
// Small builders for IR maps made in code: those the glTF importer hands to the validator, and
// the validator's default material. Their plugin parameters are checked against the plugins'
// schemas like any written in a scene file. Every node's location is the file given (the glTF
// file: no line, JSON paths are in the messages).
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/scene/ir.h"

#include <cstdio>
#include <memory>
#include <string>

namespace glint::gltf {

inline ir::NodePtr ir_string(const std::string& s, const std::string& file) {
    auto n = std::make_shared<ir::Node>();
    n->kind = ir::NodeKind::scalar;
    n->scalar = s;
    n->quoted = true;
    n->loc.file = file;
    return n;
}

inline ir::NodePtr ir_number(double v, const std::string& file) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v); // round-trips a double
    auto n = ir_string(text, file);
    n->quoted = false;
    return n;
}

inline ir::NodePtr ir_bool(bool v, const std::string& file) {
    auto n = ir_string(v ? "true" : "false", file);
    n->quoted = false;
    return n;
}

inline ir::NodePtr ir_triple(double a, double b, double c, const std::string& file) {
    auto n = std::make_shared<ir::Node>();
    n->kind = ir::NodeKind::sequence;
    n->loc.file = file;
    n->items = {ir_number(a, file), ir_number(b, file), ir_number(c, file)};
    return n;
}

inline ir::NodePtr ir_color(const Color& c, const std::string& file) {
    return ir_triple(c[0], c[1], c[2], file);
}

inline ir::NodePtr ir_vec3(const Vec3d& v, const std::string& file) {
    return ir_triple(v.x, v.y, v.z, file);
}

inline ir::NodePtr ir_map(const std::string& file) {
    auto n = std::make_shared<ir::Node>();
    n->kind = ir::NodeKind::map;
    n->loc.file = file;
    return n;
}

inline void ir_set(ir::Node& map, const std::string& key, ir::NodePtr value) {
    if (ir::MapEntry* e = map.find(key)) {
        e->value = std::move(value);
        return;
    }
    map.entries.push_back(ir::MapEntry{key, map.loc, std::move(value)});
}

} // namespace glint::gltf
