#include "object_reader.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace glint {

std::string format_number(double v) {
    std::ostringstream s;
    s.precision(15);
    s << v;
    return s.str();
}

namespace {

std::string range_text(double min, double max) {
    if (std::isinf(min) && std::isinf(max)) return "a finite number";
    if (std::isinf(max)) return "a number >= " + format_number(min);
    if (std::isinf(min)) return "a number <= " + format_number(max);
    return "a number in [" + format_number(min) + ", " + format_number(max) + "]";
}

} // namespace

std::optional<double> read_number(const ir::Node& node, const std::string& subject,
                                  Diagnostics& diagnostics) {
    if (node.kind == ir::NodeKind::scalar && !node.quoted) {
        const std::string& s = node.scalar;
        double value = 0.0;
        const char* begin = s.data();
        if (!s.empty() && s[0] == '+') ++begin; // YAML allows an explicit plus sign
        const auto result = std::from_chars(begin, s.data() + s.size(), value);
        if (result.ec == std::errc() && result.ptr == s.data() + s.size() && std::isfinite(value))
            return value;
        if (result.ec == std::errc::result_out_of_range) {
            diagnostics.error(node.loc, subject + ": out of range (expected a finite number, got " +
                                            node.describe() + ")");
            return std::nullopt;
        }
    }
    diagnostics.error(node.loc, subject + ": not a number (expected a finite number, got " +
                                    node.describe() + ")");
    return std::nullopt;
}

std::optional<Vec3d> read_vec3(const ir::Node& node, const std::string& subject,
                               Diagnostics& diagnostics) {
    if (node.kind != ir::NodeKind::sequence || node.items.size() != 3) {
        diagnostics.error(node.loc, subject + ": not a vector (expected a list of 3 numbers, got " +
                                        node.describe() + ")");
        return std::nullopt;
    }
    Vec3d v;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
        auto c = read_number(*node.items[i], subject + "[" + std::to_string(i) + "]", diagnostics);
        if (c)
            v[i] = *c;
        else
            ok = false;
    }
    return ok ? std::optional<Vec3d>(v) : std::nullopt;
}

std::optional<std::string> read_string(const ir::Node& node, const std::string& subject,
                                       Diagnostics& diagnostics) {
    if (node.kind != ir::NodeKind::scalar) {
        diagnostics.error(node.loc, subject + ": not a name (expected a string, got " +
                                        node.describe() + ")");
        return std::nullopt;
    }
    return node.scalar;
}

ObjectReader::ObjectReader(const ir::Node& node, std::string context, Diagnostics& diagnostics)
    : m_node(node), m_context(std::move(context)), m_diagnostics(diagnostics) {
    if (node.kind != ir::NodeKind::map)
        diagnostics.error(node.loc, m_context + ": not a map (expected a map of keys, got " +
                                        node.describe() + ")");
}

bool ObjectReader::has(const std::string& key) {
    m_known.insert(key);
    return m_node.find(key) != nullptr;
}

const ir::Node* ObjectReader::get(const std::string& key) {
    // Every key asked about is a known key of this object, present or not.
    m_known.insert(key);
    const ir::MapEntry* entry = m_node.find(key);
    return entry ? entry->value.get() : nullptr;
}

SourceLoc ObjectReader::loc(const std::string& key) const {
    const ir::MapEntry* entry = m_node.find(key);
    return entry ? entry->value->loc : m_node.loc;
}

std::string ObjectReader::subject(const std::string& key) const {
    return m_context + " key \"" + key + "\"";
}

void ObjectReader::error(const std::string& key, const std::string& problem) {
    m_diagnostics.error(loc(key), subject(key) + ": " + problem);
}

double ObjectReader::number(const std::string& key, double fallback, double min, double max) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    auto value = read_number(*node, subject(key), m_diagnostics);
    if (!value) return fallback;
    if (*value < min || *value > max) {
        error(key, "out of range (expected " + range_text(min, max) + ", got " +
                       format_number(*value) + ")");
        return fallback;
    }
    return *value;
}

double ObjectReader::positive_number(const std::string& key, double fallback, double max) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    auto value = read_number(*node, subject(key), m_diagnostics);
    if (!value) return fallback;
    if (!(*value > 0.0) || *value > max) {
        error(key, "out of range (expected a number > 0 and <= " + format_number(max) + ", got " +
                       format_number(*value) + ")");
        return fallback;
    }
    return *value;
}

int ObjectReader::integer(const std::string& key, int fallback, int min, int max) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    auto value = read_number(*node, subject(key), m_diagnostics);
    if (!value) return fallback;
    if (std::floor(*value) != *value || *value < min || *value > max) {
        error(key, "out of range (expected an integer in [" + std::to_string(min) + ", " +
                       std::to_string(max) + "], got " + format_number(*value) + ")");
        return fallback;
    }
    return static_cast<int>(*value);
}

bool ObjectReader::boolean(const std::string& key, bool fallback) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    if (node->kind == ir::NodeKind::scalar && !node->quoted) {
        if (node->scalar == "true") return true;
        if (node->scalar == "false") return false;
    }
    error(key, "not a boolean (expected true or false, got " + node->describe() + ")");
    return fallback;
}

Vec3d ObjectReader::vec3(const std::string& key, const Vec3d& fallback) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    return read_vec3(*node, subject(key), m_diagnostics).value_or(fallback);
}

std::optional<Vec3d> ObjectReader::color_double(const std::string& key, double min, double max) {
    const ir::Node* node = get(key);
    if (!node) return std::nullopt;
    // A single number means a grey.
    if (node->kind == ir::NodeKind::scalar) {
        auto v = read_number(*node, subject(key), m_diagnostics);
        if (!v) return std::nullopt;
        if (*v < min || *v > max) {
            error(key, "out of range (expected " + range_text(min, max) + ", got " +
                           format_number(*v) + ")");
            return std::nullopt;
        }
        return Vec3d(*v);
    }
    if (node->kind != ir::NodeKind::sequence || node->items.size() != 3) {
        error(key, "not a color (expected a number or a list of 3 numbers [r, g, b], got " +
                       node->describe() + ")");
        return std::nullopt;
    }
    Vec3d c;
    for (int i = 0; i < 3; ++i) {
        auto v = read_number(*node->items[i], subject(key) + "[" + std::to_string(i) + "]",
                             m_diagnostics);
        if (!v) return std::nullopt;
        if (*v < min || *v > max) {
            m_diagnostics.error(node->items[i]->loc, subject(key) + "[" + std::to_string(i) +
                                                         "]: out of range (expected " +
                                                         range_text(min, max) + ", got " +
                                                         format_number(*v) + ")");
            return std::nullopt;
        }
        c[i] = *v;
    }
    return c;
}

Color ObjectReader::color(const std::string& key, const Color& fallback, double min, double max) {
    const std::optional<Vec3d> c = color_double(key, min, max);
    if (!c) return fallback;
    return Color(static_cast<float>(c->x), static_cast<float>(c->y), static_cast<float>(c->z));
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback) {
    const ir::Node* node = get(key);
    if (!node) return fallback;
    return read_string(*node, subject(key), m_diagnostics).value_or(fallback);
}

std::optional<std::string> ObjectReader::required_string(const std::string& key) {
    const ir::Node* node = get(key);
    if (!node) {
        error(key, "missing (expected a string)");
        return std::nullopt;
    }
    return read_string(*node, subject(key), m_diagnostics);
}

std::optional<Vec3d> ObjectReader::required_vec3(const std::string& key) {
    const ir::Node* node = get(key);
    if (!node) {
        error(key, "missing (expected a list of 3 numbers)");
        return std::nullopt;
    }
    return read_vec3(*node, subject(key), m_diagnostics);
}

void ObjectReader::finish() {
    if (m_node.kind != ir::NodeKind::map) return;
    std::string known;
    for (const ir::MapEntry& e : m_node.entries) {
        if (m_known.count(e.key)) continue;
        if (known.empty()) {
            for (const std::string& k : m_known) known += (known.empty() ? "" : ", ") + k;
        }
        m_diagnostics.error(
            e.key_loc, m_context + " key \"" + e.key + "\": unknown" +
                           (known.empty() ? std::string() : " (expected one of: " + known + ")"));
    }
}

} // namespace glint
