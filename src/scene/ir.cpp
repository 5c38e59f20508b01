#include "glint/scene/ir.h"

#include "fast_lists.h"

namespace glint::ir {

const MapEntry* Node::find(const std::string& key) const {
    for (const MapEntry& e : entries)
        if (e.key == key) return &e;
    return nullptr;
}

MapEntry* Node::find(const std::string& key) {
    for (MapEntry& e : entries)
        if (e.key == key) return &e;
    return nullptr;
}

std::string Node::describe() const {
    switch (kind) {
    case NodeKind::null:
        return "nothing";
    case NodeKind::sequence:
        // A fast list (src/scene/fast_lists.h) keeps its numbers or tuples packed in `scalar`.
        return "a list of " +
               std::to_string(is_fast_list(*this) ? fast_list_size(*this) : items.size());
    case NodeKind::map:
        return "a map";
    case NodeKind::scalar:
        break;
    }
    return "\"" + scalar + "\"";
}

} // namespace glint::ir
