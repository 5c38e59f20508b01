#pragma once
// Plugin parameters: the schema a plugin declares (name, type, default, range, one-line doc) and
// the validated values its factory receives. The schema is also the plugin's documentation.
#include "glint/core/color.h"
#include "glint/core/error.h"
#include "glint/core/math.h"
#include "glint/render/texture.h"
#include "glint/render/warp.h"

#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace glint {

// transform: a list of transform operations (docs/scene-format.md "Transform operations"), held
// as the composed matrix (Imath row-vector convention, p' = p·M); the default is the identity.
// color_map: a list of [value, colour-or-texture] entries (glint/render/pattern.h).
// warps: a list of POV-Ray warps and transforms (glint/render/warp.h); the default is none.
enum class ParamType { number, integer, boolean, color, vec3, string, transform, color_map, warps };

const char* to_string(ParamType type);

struct TextureDesc;
class Texture;
using TextureDescPtr = std::shared_ptr<const TextureDesc>; // a validated, not yet built texture
using TexturePtr = std::shared_ptr<const Texture>;         // a built texture

// One entry of a color_map parameter: a pattern value and what the map holds there, a colour or
// a texture (a texture description until instantiation builds it).
struct ColorMapEntry {
    double value = 0.0;
    Color color;
    TextureDescPtr desc;
    TexturePtr texture;
};
using ColorMap = std::vector<ColorMapEntry>;

using ParamValue = std::variant<double, long long, bool, Color, Vec3d, std::string, TextureDescPtr,
                                TexturePtr, Mat4d, ColorMap, WarpList>;

struct ParamSpec {
    std::string name;
    ParamType type = ParamType::number;
    ParamValue default_value = 0.0;
    // Inclusive range for number and integer (and every band of a color); ignored otherwise.
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    std::string doc;
    std::vector<std::string> choices; // string parameters: the allowed values (empty = any)
    bool nonzero = false;             // vec3 parameters: the zero vector is rejected
    bool texturable = false;          // color parameters: a texture may be given instead
    // color parameters: only a texture (one that perturbs normals, a material's `normal`); the
    // default colour stands for "none" and cannot be written
    bool texture_only = false;
    // color parameters: not a colour (per-band indices, coverage, packed data): kept as written
    // when the scene's colours are converted into the rendering space (docs/colour.md)
    bool data = false;
    // string parameters: the scene must write it (the image texture's `file`); checked at
    // validation, so `glint check` reports it as `render` would
    bool required = false;
};

// Validated parameters: every name of the schema is present (given or defaulted), types match.
class ParamValues {
  public:
    void set(const std::string& name, ParamValue value) { m_values[name] = std::move(value); }
    // Whether the scene wrote the parameter (rather than taking the schema default); presets
    // fill in only what was not written.
    void mark_given(const std::string& name) { m_given.insert(name); }
    bool given(const std::string& name) const { return m_given.count(name) != 0; }

    double number(const std::string& name) const { return std::get<double>(at(name)); }
    long long integer(const std::string& name) const { return std::get<long long>(at(name)); }
    bool boolean(const std::string& name) const { return std::get<bool>(at(name)); }
    Color color(const std::string& name) const { return std::get<Color>(at(name)); }
    Vec3d vec3(const std::string& name) const { return std::get<Vec3d>(at(name)); }
    // A data colour (ParamSpec::data) as the scene wrote it, in double: the float bands of
    // color() round, e.g., a conductor's eta of 2/3 by 2e-8, which moves its reflectance near
    // the critical angle by 2e-5 (docs/extremes.md, "Conductor indices"). Values that did not
    // come from the scene (defaults, presets) are the float colour widened.
    Vec3d color_precise(const std::string& name) const {
        auto it = m_precise.find(name);
        if (it != m_precise.end()) return it->second;
        const Color c = color(name);
        return {c[0], c[1], c[2]};
    }
    void set_precise(const std::string& name, const Vec3d& value) { m_precise[name] = value; }
    const std::string& string(const std::string& name) const {
        return std::get<std::string>(at(name));
    }
    // A texturable colour: the built texture, or the plain colour wrapped as a constant one.
    TexturePtr texture(const std::string& name) const {
        const ParamValue& v = at(name);
        if (auto t = std::get_if<TexturePtr>(&v)) return *t;
        return std::make_shared<ConstantTexture>(std::get<Color>(v));
    }
    const Mat4d& transform(const std::string& name) const { return std::get<Mat4d>(at(name)); }
    const ColorMap& color_map(const std::string& name) const {
        return std::get<ColorMap>(at(name));
    }
    const WarpList& warps(const std::string& name) const { return std::get<WarpList>(at(name)); }
    const ParamValue& value(const std::string& name) const { return at(name); }
    bool is_texture(const std::string& name) const {
        return std::holds_alternative<TexturePtr>(at(name));
    }
    // For the instantiate stage, which replaces texture descriptions by built textures.
    std::map<std::string, ParamValue>& values() { return m_values; }
    const std::map<std::string, ParamValue>& values() const { return m_values; }

  private:
    // Header-only so that plugins need nothing from glint's library to read their parameters.
    const ParamValue& at(const std::string& name) const {
        auto it = m_values.find(name);
        // Validation fills every declared name; asking for another one is a bug in the plugin.
        if (it == m_values.end()) throw std::out_of_range("undeclared plugin parameter " + name);
        return it->second;
    }
    std::map<std::string, ParamValue> m_values;
    std::set<std::string> m_given;
    std::map<std::string, Vec3d> m_precise; // data colours in double (color_precise)
};

struct TextureDesc {
    std::string type;
    ParamValues params;
    SourceLoc loc; // where the scene wrote it
};

} // namespace glint
