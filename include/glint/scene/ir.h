#pragma once
// The scene IR: a tree of maps, sequences and scalars in which every node remembers where in which
// file it was written. YAML, JSON (a subset of YAML) and, later, glTF loaders all produce it;
// validation reads only this tree, never the text.
#include "glint/core/error.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace glint::ir {

enum class NodeKind { null, scalar, sequence, map };

struct Node;

struct MapEntry {
    std::string key;
    SourceLoc key_loc;
    std::shared_ptr<Node> value;
};

struct Node {
    NodeKind kind = NodeKind::null;
    SourceLoc loc;
    std::string scalar;                       // kind == scalar
    bool quoted = false;                      // scalar written in quotes: always a string
    std::vector<std::shared_ptr<Node>> items; // kind == sequence
    std::vector<MapEntry> entries;            // kind == map, in file order

    const MapEntry* find(const std::string& key) const;
    MapEntry* find(const std::string& key);
    // A short description for "expected X, got Y" messages: "a number", "a map", "\"abc\"".
    std::string describe() const;
};

using NodePtr = std::shared_ptr<Node>;

} // namespace glint::ir
