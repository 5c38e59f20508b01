#pragma once
// One scene text read two ways (issue 17): with the fast lists (src/scene/fast_lists.h), as
// parse_yaml_text reads a file, and by yaml-cpp alone (an empty FastLists), for the tests that
// compare the two: the same meshes and spheres, the same place for every number, the same
// messages.
#include "glint/scene/loader.h"
#include "scene/fast_lists.h"
#include "scene/yaml_to_ir.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace glint::test {

inline ir::NodePtr read(const std::string& text, bool fast, const std::string& file = "test.yaml") {
    if (fast) return parse_yaml_text(text, file);
    FastLists none; // yaml-cpp reads every list
    Diagnostics diagnostics;
    ir::NodePtr doc = yaml_to_ir(text, file, none, diagnostics, nullptr);
    diagnostics.throw_if_any();
    return doc;
}

// The value under `key` of shape `shape` of the document.
inline const ir::Node& key_of(const ir::Node& doc, const std::string& key, std::size_t shape = 0) {
    return *doc.find("shapes")->value->items.at(shape)->find(key)->value;
}

// The formatted messages of validating `doc`, or {"(no error)"}.
inline std::vector<std::string> errors_of(const ir::Node& doc) {
    try {
        (void)validate_scene(doc, builtin_registry());
    } catch (const Error& e) {
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) out.push_back(d.format());
        return out;
    }
    return {"(no error)"};
}

// The messages of `text`, asserting that both readers give them.
inline std::vector<std::string> both_errors(const std::string& text,
                                            const std::string& file = "test.yaml") {
    const auto fast = errors_of(*read(text, true, file));
    EXPECT_EQ(fast, errors_of(*read(text, false, file))) << text;
    return fast;
}

// The 1-based column of `what` in `line` (searched from `from`), as text.
inline std::string col(const std::string& line, const std::string& what, std::size_t from = 0) {
    return std::to_string(line.find(what, from) + 1);
}

// Everything a validated shape holds of a mesh (a sphere array: its centres and radii), exactly
// (hex floats), or the messages.
inline std::string mesh_text(const ir::Node& doc) {
    std::string out;
    try {
        const SceneDesc desc = validate_scene(doc, builtin_registry());
        char text[64];
        for (const ShapeDesc& s : desc.shapes) {
            for (const Vec3d& v : s.vertices)
                for (int k = 0; k < 3; ++k)
                    out += (std::snprintf(text, sizeof text, "%a,", v[k]), text);
            for (const std::uint32_t i : s.indices) out += std::to_string(i) + ",";
            for (const Vec3d& v : s.normals)
                for (int k = 0; k < 3; ++k)
                    out += (std::snprintf(text, sizeof text, "%a,", v[k]), text);
            for (const double u : s.uvs) out += (std::snprintf(text, sizeof text, "%a,", u), text);
            out += "|";
        }
    } catch (const Error& e) {
        for (const Diagnostic& d : e.diagnostics()) out += d.format() + "\n";
    }
    return out;
}

// Whether any node of `doc` is a packed list.
inline bool any_packed(const ir::Node& doc) {
    bool packed = is_fast_list(doc);
    for (const auto& e : doc.entries) packed |= any_packed(*e.value);
    for (const auto& i : doc.items) packed |= any_packed(*i);
    return packed;
}

// What a text gives read one way: a syntax error, or the meshes or the messages; `packed`: set
// when a list of it was packed.
inline std::string outcome(const std::string& yaml, bool fast, bool* packed = nullptr) {
    try {
        const ir::NodePtr doc = read(yaml, fast);
        if (packed) *packed |= any_packed(*doc);
        return mesh_text(*doc);
    } catch (const Error& e) {
        // A syntax error: parse_yaml_text reads the text as written again, with yaml-cpp alone.
        const std::string text = e.diagnostics().front().format();
        return text.find(": error: syntax: ") != std::string::npos ? "syntax" : "error: " + text;
    } catch (const std::exception&) { // yaml-cpp's syntax error, from yaml_to_ir
        return "syntax";
    }
}

} // namespace glint::test
