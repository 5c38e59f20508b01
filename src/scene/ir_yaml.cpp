#include "glint/scene/ir_yaml.h"

#include "fast_lists.h"

#include <charconv>
#include <sstream>
#include <string_view>

namespace glint {

namespace {

std::string scalar_text(const ir::Node& n) {
    if (!n.quoted) return n.scalar;
    // A double-quoted YAML string; control characters escaped (YAML 1.2 §5.7).
    std::string out = "\"";
    for (const char c : n.scalar) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7f) {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// Flow style ([…] and {…}) for nodes that hold no maps with nested maps: vectors, matrices,
// triangles and small parameter maps stay on one line.
bool flow(const ir::Node& n, int depth = 0) {
    if (n.kind == ir::NodeKind::scalar || n.kind == ir::NodeKind::null) return true;
    if (depth > 2) return false;
    if (n.kind == ir::NodeKind::sequence) {
        if (is_fast_list(n)) return true; // numbers on one line
        for (const auto& i : n.items)
            if (!flow(*i, depth + 1) || i->kind == ir::NodeKind::map) return false;
        return n.items.size() <= 64;
    }
    for (const auto& e : n.entries)
        if (!flow(*e.value, depth + 1) || e.value->kind == ir::NodeKind::map) return false;
    return true;
}

void write_flow(std::ostream& os, const ir::Node& n) {
    switch (n.kind) {
    case ir::NodeKind::null:
        os << "null";
        break;
    case ir::NodeKind::scalar:
        os << scalar_text(n);
        break;
    case ir::NodeKind::sequence:
        os << '[';
        if (is_fast_list(n)) {
            // Shortest text that reads back to the same double; tuples in brackets.
            char text[32];
            const std::size_t arity = fast_list_arity(n), per = arity ? arity : 1;
            for (std::size_t i = 0; i < per * fast_list_size(n); ++i) {
                const auto r = std::to_chars(text, text + sizeof text, fast_list_value(n, i));
                os << (i ? ", " : "") << (arity && i % arity == 0 ? "[" : "")
                   << std::string_view(text, std::size_t(r.ptr - text))
                   << (arity && i % arity == arity - 1 ? "]" : "");
            }
        }
        for (std::size_t i = 0; i < n.items.size(); ++i) {
            if (i) os << ", ";
            write_flow(os, *n.items[i]);
        }
        os << ']';
        break;
    case ir::NodeKind::map:
        os << '{';
        for (std::size_t i = 0; i < n.entries.size(); ++i) {
            if (i) os << ", ";
            os << n.entries[i].key << ": ";
            write_flow(os, *n.entries[i].value);
        }
        os << '}';
        break;
    }
}

void write_block(std::ostream& os, const ir::Node& n, int indent);

// A list of tuples of numbers (a mesh's vertices or triangles, fast_lists.h), as a flow list of
// one tuple a line, the form the fast reader takes: block style ("- [x, y, z]" a line) would
// leave a million of them to yaml-cpp, about 500 bytes a number.
bool tuple_lines(const ir::Node& v, const std::string& key) {
    if (fast_list_form(key) != FastListForm::tuples &&
        fast_list_form(key) != FastListForm::index_tuples)
        return false;
    if (v.kind != ir::NodeKind::sequence) return false;
    if (is_fast_list(v)) return fast_list_arity(v) != 0;
    if (v.items.size() <= 64) return false; // one line, as flow() writes it
    for (const auto& t : v.items) {
        if (t->kind != ir::NodeKind::sequence || t->items.empty()) return false;
        for (const auto& x : t->items)
            if (x->kind != ir::NodeKind::scalar || x->quoted) return false;
    }
    return true;
}

void write_tuple_lines(std::ostream& os, const ir::Node& v, int indent) {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    os << " [";
    if (is_fast_list(v)) {
        char text[32];
        const std::size_t arity = fast_list_arity(v);
        for (std::size_t i = 0; i < fast_list_size(v); ++i) {
            os << (i ? ",\n" + pad : "") << '[';
            for (std::size_t j = 0; j < arity; ++j) {
                // Shortest text that reads back to the same double.
                const auto r =
                    std::to_chars(text, text + sizeof text, fast_list_value(v, i * arity + j));
                os << (j ? ", " : "") << std::string_view(text, std::size_t(r.ptr - text));
            }
            os << ']';
        }
    } else {
        for (std::size_t i = 0; i < v.items.size(); ++i) {
            if (i) os << ",\n" << pad;
            write_flow(os, *v.items[i]);
        }
    }
    os << "]\n";
}

void write_value(std::ostream& os, const ir::Node& v, int indent, const std::string& key) {
    if (tuple_lines(v, key)) {
        write_tuple_lines(os, v, indent);
    } else if (flow(v) && !(v.kind == ir::NodeKind::map && v.entries.empty() && false)) {
        os << ' ';
        write_flow(os, v);
        os << '\n';
    } else {
        os << '\n';
        write_block(os, v, indent + 2);
    }
}

void write_block(std::ostream& os, const ir::Node& n, int indent) {
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    if (n.kind == ir::NodeKind::map) {
        for (const auto& e : n.entries) {
            os << pad << e.key << ':';
            write_value(os, *e.value, indent, e.key);
        }
    } else if (n.kind == ir::NodeKind::sequence) {
        for (const auto& item : n.items) {
            os << pad << "-";
            if (flow(*item)) {
                os << ' ';
                write_flow(os, *item);
                os << '\n';
            } else if (item->kind == ir::NodeKind::map && !item->entries.empty()) {
                // "- key: value" with the following keys aligned under the first.
                bool first = true;
                for (const auto& e : item->entries) {
                    os << (first ? " " : pad + "  ") << e.key << ':';
                    write_value(os, *e.value, indent + 2, e.key);
                    first = false;
                }
            } else {
                os << '\n';
                write_block(os, *item, indent + 2);
            }
        }
    } else {
        os << pad;
        write_flow(os, n);
        os << '\n';
    }
}

} // namespace

std::string ir_to_yaml(const ir::Node& document) {
    std::ostringstream os;
    write_block(os, document, 0);
    return os.str();
}

} // namespace glint
