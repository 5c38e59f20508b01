#pragma once
// Typed, checked reading of one IR map. Every key that is read is marked used; finish() reports
// the ones that were not as unknown, so a typo is never silently ignored. Problems are collected
// in Diagnostics and a default is returned, so validation goes on and reports everything.
#include "glint/core/color.h"
#include "glint/core/math.h"
#include "glint/scene/ir.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace glint {

// Shortest round-trip text of a number, as messages print values ("180", "1e+15").
std::string format_number(double v);

// Value readers for a single node; `subject` names it in messages ("camera key \"fov\"").
std::optional<double> read_number(const ir::Node& node, const std::string& subject,
                                  Diagnostics& diagnostics);
std::optional<Vec3d> read_vec3(const ir::Node& node, const std::string& subject,
                               Diagnostics& diagnostics);
std::optional<std::string> read_string(const ir::Node& node, const std::string& subject,
                                       Diagnostics& diagnostics);

class ObjectReader {
  public:
    // `context` names the object in messages, e.g. "camera" or "shapes[2] (sphere)".
    ObjectReader(const ir::Node& node, std::string context, Diagnostics& diagnostics);

    bool is_map() const { return m_node.kind == ir::NodeKind::map; }
    const ir::Node& node() const { return m_node; }
    const std::string& context() const { return m_context; }
    Diagnostics& diagnostics() { return m_diagnostics; }

    // Like get(), `has` marks `key` as a known key of the object.
    bool has(const std::string& key);
    // The value of `key` (marked used), or nullptr.
    const ir::Node* get(const std::string& key);
    // The location of `key`'s value, or of the object when it is absent.
    SourceLoc loc(const std::string& key) const;
    std::string subject(const std::string& key) const;

    // Range checks are inclusive; a value out of range is reported with the range.
    double number(const std::string& key, double fallback, double min, double max);
    double positive_number(const std::string& key, double fallback, double max);
    int integer(const std::string& key, int fallback, int min, int max);
    bool boolean(const std::string& key, bool fallback);
    Vec3d vec3(const std::string& key, const Vec3d& fallback);
    Color color(const std::string& key, const Color& fallback, double min, double max);
    // The same colour in double, as written (nullopt when absent or in error; the error is
    // reported once, as color() does).
    std::optional<Vec3d> color_double(const std::string& key, double min, double max);
    std::string string(const std::string& key, const std::string& fallback);
    // Reports "missing" when absent.
    std::optional<std::string> required_string(const std::string& key);
    std::optional<Vec3d> required_vec3(const std::string& key);

    // Reports every key present but never asked about.
    void finish();

    void error(const std::string& key, const std::string& problem);

  private:
    const ir::Node& m_node;
    std::string m_context;
    Diagnostics& m_diagnostics;
    std::set<std::string> m_known; // keys asked about, sorted for messages
};

} // namespace glint
