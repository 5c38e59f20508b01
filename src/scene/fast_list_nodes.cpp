// The packed numbers of a fast list (layout in fast_lists.h): read, and turned back into items.
#include "fast_lists.h"

#include <charconv>
#include <cstdint>
#include <cstring>

namespace glint {

namespace {

std::uint32_t header(const ir::Node& node, int k) {
    std::uint32_t v = 0;
    std::memcpy(&v, node.scalar.data() + 4 * k, 4);
    return v;
}

std::uint32_t u32_at(const ir::Node& node, std::size_t offset) {
    std::uint32_t v = 0;
    std::memcpy(&v, node.scalar.data() + offset, 4);
    return v;
}

// Numbers in all (items times the tuple length, or items).
std::size_t number_count(const ir::Node& node) {
    const std::size_t arity = header(node, 0), items = header(node, 1);
    return arity ? arity * items : items;
}

} // namespace

bool is_fast_list(const ir::Node& node) {
    return node.kind == ir::NodeKind::sequence && !node.scalar.empty();
}

std::size_t fast_list_size(const ir::Node& node) {
    return header(node, 1);
}

std::size_t fast_list_arity(const ir::Node& node) {
    return header(node, 0);
}

double fast_list_value(const ir::Node& node, std::size_t k) {
    double v = 0.0;
    std::memcpy(&v, node.scalar.data() + 8 + 8 * k, 8);
    return v;
}

SourceLoc fast_list_loc(const ir::Node& node, std::size_t k) {
    const std::size_t n = number_count(node);
    return SourceLoc{node.loc.file, static_cast<int>(u32_at(node, 8 + 8 * n + 4 * k)),
                     static_cast<int>(u32_at(node, 8 + 12 * n + 4 * k))};
}

SourceLoc fast_tuple_loc(const ir::Node& node, std::size_t i) {
    const std::size_t n = number_count(node), t = fast_list_size(node);
    return SourceLoc{node.loc.file, static_cast<int>(u32_at(node, 8 + 16 * n + 4 * i)),
                     static_cast<int>(u32_at(node, 8 + 16 * n + 4 * t + 4 * i))};
}

void materialise_fast_list(ir::Node& node) {
    if (!is_fast_list(node)) return;
    auto number = [&node](std::size_t k) {
        auto item = std::make_shared<ir::Node>();
        item->kind = ir::NodeKind::scalar;
        item->loc = fast_list_loc(node, k);
        char text[32];
        const auto r = std::to_chars(text, text + sizeof text, fast_list_value(node, k));
        item->scalar.assign(text, r.ptr);
        return item;
    };
    const std::size_t arity = fast_list_arity(node), size = fast_list_size(node);
    std::vector<ir::NodePtr> items;
    items.reserve(size);
    for (std::size_t i = 0; i < size; ++i) {
        if (arity == 0) {
            items.push_back(number(i));
            continue;
        }
        auto tuple = std::make_shared<ir::Node>();
        tuple->kind = ir::NodeKind::sequence;
        tuple->loc = fast_tuple_loc(node, i);
        for (std::size_t j = 0; j < arity; ++j) tuple->items.push_back(number(i * arity + j));
        items.push_back(std::move(tuple));
    }
    node.items = std::move(items);
    node.scalar.clear();
}

} // namespace glint
