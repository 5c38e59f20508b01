// Keyframed values: any number or list of numbers in a scene may be written as
//   {keys: {FRAME: VALUE, ...}, interpolation: linear|smooth}
// and is replaced, before validation, by its value at the frame being rendered — so keyed values
// are checked exactly like written ones. Frames outside the keys hold the first or last value.
// `smooth` eases in and out of every key (cubic Hermite with zero tangents, s = 3t² − 2t³).
#include "glint/scene/loader.h"
#include "scene/object_reader.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace glint {

namespace {

bool is_keyed(const ir::Node& n) {
    return n.kind == ir::NodeKind::map && n.find("keys");
}

std::string number_text(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Values of one key as numbers (a scalar is a list of one).
std::optional<std::vector<double>> numbers(const ir::Node& n, const std::string& subject,
                                           Diagnostics& d) {
    std::vector<double> out;
    if (n.kind == ir::NodeKind::sequence) {
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            auto v = read_number(*n.items[i], subject + "[" + std::to_string(i) + "]", d);
            if (!v) return std::nullopt;
            out.push_back(*v);
        }
        return out;
    }
    auto v = read_number(n, subject, d);
    if (!v) return std::nullopt;
    return std::vector<double>{*v};
}

ir::NodePtr evaluate(const ir::Node& keyed, double frame, Diagnostics& d) {
    ObjectReader r(keyed, "animated value", d);
    const ir::Node* keys = r.get("keys");
    const std::string interpolation = r.string("interpolation", "linear");
    r.finish();
    if (interpolation != "linear" && interpolation != "smooth")
        r.error("interpolation", "unknown interpolation \"" + interpolation +
                                     "\" (expected one of: linear, smooth)");
    if (!keys || keys->kind != ir::NodeKind::map || keys->entries.empty()) {
        r.error("keys", "not keys (expected a map of frame: value, got " +
                            (keys ? keys->describe() : std::string("nothing")) + ")");
        return nullptr;
    }
    std::map<double, std::vector<double>> table;
    bool sequence = false;
    std::size_t width = 0;
    for (const ir::MapEntry& e : keys->entries) {
        ir::Node key_node;
        key_node.kind = ir::NodeKind::scalar;
        key_node.scalar = e.key;
        key_node.loc = e.key_loc;
        auto f = read_number(key_node, "animated value key \"" + e.key + "\"", d);
        auto v = numbers(*e.value, "animated value at frame " + e.key, d);
        if (!f || !v) continue;
        if (width == 0) {
            width = v->size();
            sequence = e.value->kind == ir::NodeKind::sequence;
        } else if (v->size() != width) {
            d.error(e.value->loc, "animated value at frame " + e.key + ": has " +
                                      std::to_string(v->size()) + " numbers (expected " +
                                      std::to_string(width) + ", as the first key)");
            continue;
        }
        table[*f] = *v;
    }
    if (table.empty()) return nullptr;
    std::vector<double> value;
    if (frame <= table.begin()->first) {
        value = table.begin()->second;
    } else if (frame >= table.rbegin()->first) {
        value = table.rbegin()->second;
    } else {
        const auto hi = table.upper_bound(frame);
        const auto lo = std::prev(hi);
        double t = (frame - lo->first) / (hi->first - lo->first);
        if (interpolation == "smooth") t = t * t * (3.0 - 2.0 * t);
        for (std::size_t i = 0; i < width; ++i)
            value.push_back(lo->second[i] + (hi->second[i] - lo->second[i]) * t);
    }
    auto scalar = [&](double v) {
        auto n = std::make_shared<ir::Node>();
        n->kind = ir::NodeKind::scalar;
        n->scalar = number_text(v);
        n->loc = keyed.loc;
        return n;
    };
    if (!sequence) return scalar(value[0]);
    auto list = std::make_shared<ir::Node>();
    list->kind = ir::NodeKind::sequence;
    list->loc = keyed.loc;
    for (double v : value) list->items.push_back(scalar(v));
    return list;
}

void walk(ir::NodePtr& node, double frame, Diagnostics& d, bool& found) {
    if (is_keyed(*node)) {
        found = true;
        if (ir::NodePtr value = evaluate(*node, frame, d)) node = value;
        return;
    }
    for (auto& item : node->items) walk(item, frame, d, found);
    for (auto& entry : node->entries) walk(entry.value, frame, d, found);
}

} // namespace

bool evaluate_animation(ir::NodePtr& document, double frame) {
    Diagnostics diagnostics;
    bool found = false;
    walk(document, frame, diagnostics, found);
    diagnostics.throw_if_any();
    return found;
}

} // namespace glint
