#include "glint/io/pov_export.h"

#include "glint/geometry/glyph.h"
#include "glint/geometry/lathe.h"

#include "glint/geometry/polynomial.h"

#include "glint/geometry/subdivision.h"
#include "glint/geometry/transform.h"
#include "glint/io/pov_text_turn.h"
#include "glint/scene/sphere_array.h"
#include "pov_text.h"
#include "pov_warp_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>
#include <variant>

namespace glint {

namespace {

using pov_text::matrix;
using pov_text::num;
using pov_text::vec;
// A POV-Ray string literal (reference §3.3.1.10 "Strings"): backslash escapes for '"' and '\\',
// and \uXXXX for characters outside ASCII (the scene string is valid UTF-8 after validation).
std::string pov_string(const std::string& utf8) {
    std::string out = "\"";
    for (std::size_t i = 0; i < utf8.size(); ++i) {
        const auto c = static_cast<unsigned char>(utf8[i]);
        if (c < 0x80) {
            if (c == '"' || c == '\\') out += '\\';
            out += static_cast<char>(c);
            continue;
        }
        const int n = (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : 3;
        unsigned cp = c & (0x3Fu >> n);
        for (int k = 1; k <= n && i + 1 < utf8.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[++i]) & 0x3Fu);
        char buf[16];
        std::snprintf(buf, sizeof buf, "\\u%04X", cp & 0xFFFFu);
        out += buf;
    }
    return out + "\"";
}
std::string rgb(const Color& c) {
    return "rgb <" + num(c[0]) + ", " + num(c[1]) + ", " + num(c[2]) + ">";
}
std::string identifier(const std::string& prefix, const std::string& name, std::size_t index) {
    std::string id = prefix + std::to_string(index) + "_";
    for (char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return id;
}
bool is_identity(const Mat4d& m) {
    return m == Mat4d();
}
// POV-Ray's object modifiers for the rays that do not see a shape (reference §3.4.5.5.6–8).
std::string visibility_modifiers(std::uint8_t visibility) {
    std::string out;
    if (!(visibility & k_seen_by_camera)) out += " no_image";
    if (!(visibility & k_seen_in_reflections)) out += " no_reflection";
    if (!(visibility & k_casts_shadows)) out += " no_shadow";
    return out;
}

class Exporter {
  public:
    explicit Exporter(const SceneDesc& s) : m_scene(s) {}
    PovExport run();

  private:
    void warn(const SourceLoc& loc, const std::string& what, const std::string& why) {
        m_out.warnings.push_back(loc.to_string() + ": " + what + ": " + why);
    }
    // `owner` names what the pigment belongs to in warnings ("material \"glass\"", "sky").
    // `parent` is what POV-Ray applies after it (pigment_body()).
    std::string pigment(const ParamValues& p, const std::string& key, const std::string& owner,
                        const std::string& filter_transmit, const ParamValue* varying = nullptr,
                        const Mat4d& parent = Mat4d());
    // `ft` is the filter and transmit every colour gets (" filter F transmit T"), unless `ftv`
    // is a filter_transmit value of the same pattern: then each colour gets the one at its
    // place in `ftv` (red f, green t). A `ftv` of another pattern sets m_ft_unmatched.
    std::string pigment_body(const ParamValue& v, const std::string& ft, const ParamValue* ftv,
                             const Mat4d& parent, const WarpList& parent_warps,
                             const std::string& what);
    std::string image_map(const TextureDesc& td, const ParamValues* fq, const std::string& ft);
    // The pigment of a povray material, layer or sky layer with its filter and transmit.
    std::string pigment_with_filter(const ParamValues& q, const SourceLoc& loc,
                                    const std::string& owner, const Mat4d& parent = Mat4d());
    std::string normal(const ParamValues& p, const std::string& owner,
                       const Mat4d& parent = Mat4d());
    void material(std::size_t index, const PluginDesc& m, std::ostream& os);
    void shape(const ShapeDesc& s, std::ostream& os, const std::string& indent,
               bool textured = true);
    void csg(const ShapeDesc& s, std::ostream& os, const std::string& indent, bool textured);

    const SceneDesc& m_scene;
    PovExport m_out;
    std::vector<std::string> m_material_ids;
    std::set<std::size_t> m_macro_definitions; // definitions written as #macro (textured)
    std::string m_texture_suffix;              // inside such a macro: " transform Inverse"
    int m_csg_depth = 0;                       // csg nodes being written
    // The transforms of the csg nodes being written, innermost first: POV-Ray applies them to
    // the children's textures, which glint keeps in world space.
    Mat4d m_csg_placement;
    bool m_ft_unmatched = false; // a filter_transmit texture that is not the pigment's pattern
    // While a texture_map's pattern is written: the `texture_map { … }` block its pattern
    // carries instead of a colour map (empty otherwise).
    std::string m_texture_map_block;
};

// " filter F transmit T", also of a filter_transmit colour (f in red, t in green).
std::string filter_transmit_of(double filter, double transmit) {
    return " filter " + num(filter) + " transmit " + num(transmit);
}
std::string filter_transmit_of(const Color& c) {
    return filter_transmit_of(c[0], c[1]);
}

// Whether the filter_transmit texture `f` is the pigment texture `p` with other colours: the
// same pattern, parameters and placement, and the same colour-map positions, so that POV-Ray's
// colours can carry both (it keeps filter and transmit in the pigment's colours). Slots that are
// textures are compared as they are written.
bool same_pattern(const TextureDesc& p, const TextureDesc& f) {
    if (p.type != f.type) return false;
    if (p.type == "image") {
        // An image's filter_transmit copy (POV-Ray's filter all / transmit all and the alpha
        // channel): the same file, projection and placement.
        const ParamValues &a = p.params, &b = f.params;
        return b.string("channels") == "filter_transmit" && a.string("file") == b.string("file") &&
               a.string("projection") == b.string("projection") &&
               a.boolean("once") == b.boolean("once") &&
               a.transform("transform") == b.transform("transform") &&
               a.warps("warps") == b.warps("warps");
    }
    for (const auto& [name, pv] : p.params.values()) {
        const auto it = f.params.values().find(name);
        if (it == f.params.values().end() || pv.index() != it->second.index()) return false;
        const ParamValue& fv = it->second;
        const bool same = std::visit(
            [&](const auto& a) {
                using T = std::decay_t<decltype(a)>;
                if constexpr (std::is_same_v<T, Color> || std::is_same_v<T, TextureDescPtr> ||
                              std::is_same_v<T, TexturePtr>) {
                    return true; // the colours, and slots compared as they are written
                } else if constexpr (std::is_same_v<T, ColorMap>) {
                    const ColorMap& b = std::get<ColorMap>(fv);
                    if (a.size() != b.size()) return false;
                    for (std::size_t i = 0; i < a.size(); ++i)
                        if (a[i].value != b[i].value || !a[i].desc != !b[i].desc) return false;
                    return true;
                } else {
                    return a == std::get<T>(fv);
                }
            },
            pv);
        if (!same) return false;
    }
    return true;
}

// An image texture with a POV-Ray projection as POV-Ray's image_map (reference §3.4.7.6–7), its
// filter and transmit from its filter_transmit copy `fq` or, when uniform, from `ft`.
std::string Exporter::image_map(const TextureDesc& td, const ParamValues* fq,
                                const std::string& ft) {
    const ParamValues& q = td.params;
    const std::string& file = q.string("file");
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    static const std::map<std::string, std::string> k_types = {
        {".png", "png"}, {".jpg", "jpeg"}, {".jpeg", "jpeg"}, {".tif", "tiff"}, {".tiff", "tiff"},
        {".exr", "exr"}, {".hdr", "hdr"},  {".tga", "tga"},   {".ppm", "ppm"},  {".pgm", "pgm"}};
    const auto type = k_types.find(ext);
    if (type == k_types.end()) {
        warn(td.loc, "image texture",
             "file \"" + file + "\" is no format POV-Ray's image_map names; exported as grey 0.5");
        return "rgb 0.5" + ft;
    }
    // Relative to its scene's folder in glint; POV-Ray would look in the exported file's.
    std::filesystem::path path(file);
    if (path.is_relative() && !td.loc.file.empty())
        path = std::filesystem::path(td.loc.file).parent_path() / path;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    std::string out =
        "image_map { " + type->second + " " + pov_string((ec ? path : absolute).string());
    const std::string& space = q.string("colorspace");
    if (space == "data")
        out += " gamma " + num(q.number("gamma"));
    else if (space == "srgb_encoded")
        out += " gamma srgb";
    else if (space != "auto")
        warn(td.loc, "image texture",
             "colorspace \"" + space + "\" has no image_map gamma; POV-Ray's default is used");
    const std::string& projection = q.string("projection");
    out += " map_type " + std::string(projection == "spherical"     ? "1"
                                      : projection == "cylindrical" ? "2"
                                      : projection == "torus"       ? "5"
                                                                    : "0");
    if (q.boolean("once")) out += " once";
    const std::string& filter = q.string("filter");
    if (filter == "bilinear") out += " interpolate 2";
    if (filter == "catmull_rom") out += " interpolate 3";
    if (filter == "inverse_distance") out += " interpolate 4";
    if (filter == "bicubic") {
        // OpenImageIO's bicubic is not POV-Ray's (Keys' cubic convolution: catmull_rom).
        warn(td.loc, "image texture",
             "the bicubic filter has no image_map form; exported as interpolate 3 (catmull_rom)");
        out += " interpolate 3";
    }
    if (fq) {
        out += " filter all " + num(fq->number("filter_all")) + " transmit all " +
               num(fq->number("transmit_all"));
    } else {
        // " filter F transmit T" as image_map's "filter all F transmit all T".
        std::string all = ft;
        for (const char* word : {" filter ", " transmit "})
            if (auto at = all.find(word); at != std::string::npos)
                all.insert(at + std::strlen(word), "all ");
        out += all;
    }
    return out + " }";
}

std::string Exporter::pigment(const ParamValues& p, const std::string& key,
                              const std::string& owner, const std::string& filter_transmit,
                              const ParamValue* varying, const Mat4d& parent) {
    const std::string what = owner + " " + key;
    return "pigment { " + pigment_body(p.value(key), filter_transmit, varying, parent, {}, what) +
           " }";
}

// POV-Ray keeps filter and transmit in the pigment's colours: a filter_transmit texture of the
// pigment's own pattern goes into its colours; any other has no SDL form and is warned about.
std::string Exporter::pigment_with_filter(const ParamValues& q, const SourceLoc& loc,
                                          const std::string& owner, const Mat4d& parent) {
    const std::string ft = filter_transmit_of(q.number("filter"), q.number("transmit"));
    m_ft_unmatched = false;
    std::string out =
        pigment(q, "pigment", owner, ft,
                q.given("filter_transmit") ? &q.value("filter_transmit") : nullptr, parent);
    if (m_ft_unmatched)
        warn(loc, owner,
             "filter_transmit is not the pigment's pattern; not exported, written with" + ft);
    return out;
}

// The inside of a POV-Ray pigment block for a colour or texture value. glint evaluates textures
// in world space, placed by their own `transform`; POV-Ray transforms a pigment with everything
// applied to it afterwards: `parent` is what POV-Ray will apply after this pigment's own
// transforms (the enclosing pigment's, for a checker's colours and a pigment_map's entries), so
// the pigment is written with transform·inverse(parent) and lands where glint has it.
std::string Exporter::pigment_body(const ParamValue& v, const std::string& ft,
                                   const ParamValue* ftv, const Mat4d& parent,
                                   const WarpList& parent_warps, const std::string& what) {
    // A filter_transmit of one colour (or a constant texture) is the same for every colour.
    if (ftv) {
        const auto* ft_texture = std::get_if<TextureDescPtr>(ftv);
        if (const auto* fc = std::get_if<Color>(ftv))
            return pigment_body(v, filter_transmit_of(*fc), nullptr, parent, parent_warps, what);
        if (ft_texture && (*ft_texture)->type == "constant")
            return pigment_body(v, filter_transmit_of((*ft_texture)->params.color("color")),
                                nullptr, parent, parent_warps, what);
        const auto* pt = std::get_if<TextureDescPtr>(&v);
        if (!ft_texture || !pt || !same_pattern(**pt, **ft_texture)) {
            m_ft_unmatched = true;
            ftv = nullptr;
        }
    }
    const ParamValues* fq = ftv ? &std::get<TextureDescPtr>(*ftv)->params : nullptr;
    // The filter and transmit of a colour whose filter_transmit counterpart is `sub`.
    auto ft_of = [&](const ParamValue* sub) {
        const auto* c = sub ? std::get_if<Color>(sub) : nullptr;
        return c ? filter_transmit_of(*c) : ft;
    };
    if (auto c = std::get_if<Color>(&v)) return rgb(*c) + ft;
    auto t = std::get_if<TextureDescPtr>(&v);
    if (!t) return "rgb 1" + ft;
    const TextureDesc& td = **t;
    const ParamValues& q = td.params;
    if (td.type == "constant") return rgb(q.color("color")) + ft;
    const Mat4d own = q.transform("transform") * parent.inverse();
    // Its warps (written before its own transform, in their order). POV-Ray evaluates a pigment
    // inside a pattern at the point that pattern's warps leave, so one the SDL reader wrote there
    // ends with the enclosing chain (pov_ir_textures.cpp); what precedes that is its own.
    const WarpList none;
    const WarpList& chain = q.values().count("warps") ? q.warps("warps") : none;
    std::size_t own_count = chain.size();
    if (!parent_warps.empty()) {
        if (parent_warps.size() <= chain.size() &&
            std::equal(parent_warps.rbegin(), parent_warps.rend(), chain.rbegin()))
            own_count -= parent_warps.size();
        else
            warn(td.loc, what,
                 "inside a pattern with warps, POV-Ray evaluates this texture at the point the "
                 "warps leave, which glint's texture does not follow; exported as if outside");
    }
    const std::string place =
        pov_warp_text(WarpList(chain.begin(), chain.begin() + static_cast<long>(own_count))) +
        (is_identity(own) ? "" : " " + matrix(own));
    auto slot = [&](const std::string& name, const Mat4d& inner_parent) {
        const ParamValue& sv = q.value(name);
        const ParamValue* fsv = fq ? &fq->value(name) : nullptr;
        if (std::holds_alternative<Color>(sv)) return rgb(q.color(name)) + ft_of(fsv);
        return "pigment { " + pigment_body(sv, ft, fsv, inner_parent, chain, what) + " }";
    };
    // Entry i of a colour map: its colour or pigment, with its filter_transmit counterpart.
    auto entry = [&](const ColorMap& map, std::size_t i, const Mat4d& inner_parent) {
        const ColorMapEntry& e = map[i];
        const ColorMapEntry* f = fq ? &fq->color_map("color_map")[i] : nullptr;
        if (!e.desc) return rgb(e.color) + (f ? filter_transmit_of(f->color) : ft);
        const ParamValue sub = f ? ParamValue(f->desc) : ParamValue();
        return pigment_body(TextureDescPtr(e.desc), ft, f ? &sub : nullptr, inner_parent, chain,
                            what);
    };
    if (td.type == "checker" && q.string("mapping") == "solid") {
        // POV-Ray's checker is the same solid pattern, on cells of `size`.
        const double size = q.number("size");
        const Mat4d full = scaling(Vec3d(size)) * q.transform("transform");
        return "checker " + slot("color1", full) + ", " + slot("color2", full) + " scale " +
               num(size) + place;
    }
    if (td.type == "hexagon" || td.type == "brick") {
        const Mat4d& full = q.transform("transform");
        std::string out = td.type + " " + slot("color1", full) + ", " + slot("color2", full);
        if (td.type == "hexagon") out += ", " + slot("color3", full);
        if (td.type == "brick")
            out +=
                " brick_size " + vec(q.vec3("brick_size")) + " mortar " + num(q.number("mortar"));
        return out + place;
    }
    if (td.type == "average") {
        // POV-Ray's average over a pigment_map, weights as written (§3.4.7.4.1); its
        // entries are placed within its transform, as POV-Ray places them.
        const Mat4d& full = q.transform("transform");
        std::string out = "average pigment_map {";
        const ColorMap& map = q.color_map("color_map");
        for (std::size_t i = 0; i < map.size(); ++i)
            out += " [" + num(map[i].value) + " " + entry(map, i, full) + "]";
        return out + " }" + place;
    }
    if (td.type == "image" && q.string("projection") != "uv") return image_map(td, fq, ft) + place;
    static const std::set<std::string> patterns = {
        "gradient",  "marble",      "wood",    "onion",   "leopard",  "radial",  "bozo",
        "granite",   "agate",       "ripples", "waves",   "wrinkles", "spiral1", "planar",
        "spherical", "cylindrical", "boxed",   "crackle", "dents",    "spiral2"};
    if (patterns.count(td.type)) {
        const Mat4d& full = q.transform("transform");
        const ColorMap& map = q.color_map("color_map");
        const bool pigments = std::any_of(map.begin(), map.end(),
                                          [](const ColorMapEntry& e) { return e.desc != nullptr; });
        std::string out = td.type;
        if (td.type == "gradient") out += " " + vec(q.vec3("direction"));
        if (td.type == "spiral1" || td.type == "spiral2") out += " " + num(q.number("arms"));
        if (td.type == "agate") out += " agate_turb " + num(q.number("agate_turb"));
        if (td.type == "crackle") {
            out += " form " + vec(q.vec3("form")) + " metric " + num(q.number("metric")) +
                   " offset " + num(q.number("offset"));
            if (q.boolean("solid")) out += " solid";
        }
        if (!m_texture_map_block.empty()) {
            out += " " + m_texture_map_block;
        } else {
            out += pigments ? " pigment_map {" : " color_map {";
            for (std::size_t i = 0; i < map.size(); ++i)
                out += " [" + num(map[i].value) + " " + entry(map, i, full) + "]";
            out += " }";
        }
        out += " " + q.string("wave") + "_wave";
        if (q.string("wave") == "poly") out += " " + num(q.number("exponent"));
        out += " frequency " + num(q.number("frequency")) + " phase " + num(q.number("phase"));
        const Vec3d turb = q.vec3("turbulence");
        if (turb != Vec3d(0, 0, 0))
            out += " turbulence " + vec(turb) + " octaves " + std::to_string(q.integer("octaves")) +
                   " omega " + num(q.number("omega")) + " lambda " + num(q.number("lambda"));
        if (td.type == "bozo" || td.type == "granite" ||
            (td.type == "agate" && q.number("agate_turb") != 0.0) || td.type == "wrinkles" ||
            td.type == "crackle" || td.type == "dents" || turb != Vec3d(0, 0, 0))
            warn(td.loc, what,
                 "texture \"" + td.type +
                     "\" uses glint's noise, which is not POV-Ray's "
                     "(docs/povray-compat.md \"Patterns\")");
        return out + place;
    }
    warn(td.loc, what,
         "texture \"" + td.type + "\" has no POV-Ray equivalent here; exported as grey 0.5");
    return "rgb 0.5" + ft;
}

// A material's `normal` as POV-Ray's normal { PATTERN Amount modifiers } (reference manual
// §3.4.6.2), or "" when it has none. The five specialised normals take no wave form there.
std::string Exporter::normal(const ParamValues& p, const std::string& owner, const Mat4d& parent) {
    const auto* t = std::get_if<TextureDescPtr>(&p.value("normal"));
    if (!t) return "";
    const TextureDesc& td = **t;
    const ParamValues& q = td.params;
    static const std::set<std::string> specialised = {"bumps", "dents", "wrinkles", "ripples",
                                                      "waves"};
    static const std::set<std::string> gradient_based = {
        "gradient", "marble", "wood",      "onion",       "leopard", "radial",  "bozo",   "granite",
        "spiral1",  "planar", "spherical", "cylindrical", "boxed",   "crackle", "spiral2"};
    if (!specialised.count(td.type) && !gradient_based.count(td.type)) {
        warn(td.loc, owner + " normal",
             "texture "
             " + td.type + "
             " is no normal pattern POV-Ray has here; not exported");
        return "";
    }
    std::string out = "normal { " + td.type;
    if (td.type == "gradient") out += " " + vec(q.vec3("direction"));
    if (td.type == "spiral1" || td.type == "spiral2") out += " " + num(q.number("arms"));
    out += " " + num(q.number("amount"));
    if (td.type == "crackle") {
        out += " form " + vec(q.vec3("form")) + " metric " + num(q.number("metric")) + " offset " +
               num(q.number("offset"));
        if (q.boolean("solid")) out += " solid";
    }
    if (!specialised.count(td.type)) {
        out += " " + q.string("wave") + "_wave";
        if (q.string("wave") == "poly") out += " " + num(q.number("exponent"));
        out += " accuracy " + num(q.number("accuracy"));
    }
    out += " frequency " + num(q.number("frequency")) + " phase " + num(q.number("phase"));
    const Vec3d turb = q.vec3("turbulence");
    if (turb != Vec3d(0, 0, 0))
        out += " turbulence " + vec(turb) + " octaves " + std::to_string(q.integer("octaves")) +
               " omega " + num(q.number("omega")) + " lambda " + num(q.number("lambda"));
    if ((td.type == "ripples" || td.type == "waves") && q.integer("number_of_waves") != 10)
        warn(td.loc, owner + " normal",
             "number_of_waves is global in POV-Ray (global_settings); not exported");
    if (td.type == "bumps" || td.type == "dents" || td.type == "wrinkles" || td.type == "bozo" ||
        td.type == "granite" || td.type == "crackle" || turb != Vec3d(0, 0, 0))
        warn(td.loc, owner + " normal",
             "normal \"" + td.type +
                 "\" is glint's own formula or noise, not POV-Ray's (docs/povray-compat.md "
                 "\"Normals\")");
    const Mat4d own = q.transform("transform") * parent.inverse();
    if (!is_identity(own)) out += " " + matrix(own);
    return out + " }";
}

void Exporter::material(std::size_t index, const PluginDesc& m, std::ostream& os) {
    const std::string id = identifier("M", m.name.empty() ? "default" : m.name, index);
    m_material_ids.push_back(id);
    if (m.type.empty()) return; // the default material, which no shape uses
    const ParamValues& p = m.params;
    std::string pig, finish, interior;
    std::string layers;       // texture blocks stacked on the first (a layered texture)
    std::string texture_body; // a texture_map's: the whole texture block's inside
    if (m.type == "povray") {
        // POV-Ray 3.6's opacity is chosen by the file's #version, not per texture.
        if (m.params.boolean("legacy_filter"))
            warn(m.loc, "material \"" + m.name + "\"",
                 "legacy_filter (POV-Ray 3.6's filter) has no form in a #version 3.7 file; "
                 "exported with 3.7's");
        // The pigment and finish of the material, or of one of its layers (the same names).
        const auto surface = [&](const ParamValues& q, const std::string& owner,
                                 std::string& layer_pig, const Mat4d& parent = Mat4d()) {
            layer_pig = pigment_with_filter(q, m.loc, owner, parent);
            const std::string n = normal(q, owner, parent);
            if (!n.empty()) layer_pig += " " + n;
            const bool fresnel = q.boolean("fresnel");
            const Color rmax = q.color("reflection");
            const Color rmin = q.given("reflection_min") ? q.color("reflection_min")
                               : fresnel                 ? Color(0.0f)
                                                         : rmax;
            // A layer has no exponent of its own: the material's applies to all reflections.
            return "ambient " + rgb(q.color("ambient")) + " emission " + rgb(q.color("emission")) +
                   " diffuse " + num(q.number("diffuse")) + " brilliance " +
                   num(q.number("brilliance")) + " phong " + num(q.number("phong")) +
                   " phong_size " + num(q.number("phong_size")) + " specular " +
                   num(q.number("specular")) + " roughness " + num(q.number("roughness")) +
                   " metallic " + num(q.number("metallic")) + " reflection { " + rgb(rmin) + ", " +
                   rgb(rmax) + " falloff " + num(q.number("reflection_falloff")) +
                   (fresnel ? " fresnel on" : "") + " metallic " +
                   num(q.number("reflection_metallic")) + " exponent " +
                   num(p.number("reflection_exponent")) + " }" +
                   (q.boolean("conserve_energy") ? " conserve_energy" : "");
        };
        const ColorMap& texture_map = p.color_map("texture_map");
        if (!texture_map.empty()) {
            // POV-Ray's texture_map (reference manual "Texture Maps"): the pattern with its
            // modifiers, each entry a whole texture. POV-Ray applies the pattern's transform to
            // the entries as well, so they are written relative to it (pigment_body()).
            const TextureDesc& pattern = *std::get<TextureDescPtr>(p.value("texture_pattern"));
            const ParamValues& pq = pattern.params;
            const std::string owner = "material \"" + m.name + "\" texture_map";
            // Entry i's texture items, placed relative to `parent`.
            const auto entry = [&](std::size_t i, const Mat4d& parent) {
                const ColorMapEntry& e = texture_map[i];
                if (!e.desc) return "pigment { " + rgb(e.color) + " }";
                std::string entry_pig;
                const std::string entry_finish = surface(
                    e.desc->params, owner + " entry " + std::to_string(i + 1), entry_pig, parent);
                return entry_pig + " finish { " + entry_finish + " }";
            };
            if (pattern.type == "checker" || pattern.type == "hexagon" || pattern.type == "brick") {
                // A block pattern of textures: `checker texture {…} texture {…}`, the entry
                // that holds at the value of each cell: 0 and 1 (0, ½ and 1 for a hexagon).
                Mat4d full = pq.transform("transform");
                if (pattern.type == "checker") {
                    if (pq.string("mapping") != "solid")
                        warn(pattern.loc, owner, "a uv-mapped checker is exported as a solid one");
                    full = scaling(Vec3d(pq.number("size"))) * full;
                }
                texture_body = pattern.type;
                const int cells = pattern.type == "hexagon" ? 3 : 2;
                for (int k = 0; k < cells; ++k) {
                    // The colour map rule at the cell's value v: the last entry at or below it.
                    const double v = static_cast<double>(k) / (cells - 1);
                    std::size_t at = 0;
                    while (at + 1 < texture_map.size() && texture_map[at + 1].value <= v) ++at;
                    if (at + 1 < texture_map.size() && texture_map[at].value < v)
                        warn(pattern.loc, owner,
                             "cell " + std::to_string(k) +
                                 " lies between two entries, which POV-Ray's block pattern "
                                 "cannot blend; exported as the one below");
                    texture_body +=
                        std::string(k ? "," : "") + " texture { " + entry(at, full) + " }";
                }
                if (pattern.type == "brick")
                    texture_body += " brick_size " + vec(pq.vec3("brick_size")) + " mortar " +
                                    num(pq.number("mortar"));
                if (pattern.type == "checker") texture_body += " scale " + num(pq.number("size"));
                const Mat4d& own = pq.transform("transform");
                texture_body +=
                    pov_warp_text(pq.warps("warps")) + (is_identity(own) ? "" : " " + matrix(own));
            } else {
                const Mat4d& placed = pq.transform("transform");
                std::string entries;
                for (std::size_t i = 0; i < texture_map.size(); ++i)
                    entries += " [" + num(texture_map[i].value) + " " + entry(i, placed) + "]";
                m_texture_map_block = "texture_map {" + entries + " }";
                texture_body = pigment_body(p.value("texture_pattern"), "", nullptr, Mat4d(), {},
                                            owner + " pattern");
                m_texture_map_block.clear();
            }
        } else {
            finish = surface(p, "material \"" + m.name + "\"", pig);
        }
        const ColorMap& stack = p.color_map("layers");
        for (std::size_t i = 0; i < stack.size(); ++i) {
            const ColorMapEntry& e = stack[i];
            if (!e.desc) { // a plain colour: that pigment with the default finish
                layers += " texture { pigment { " + rgb(e.color) + " } }";
                continue;
            }
            std::string layer_pig;
            const std::string layer_finish =
                surface(e.desc->params,
                        "material \"" + m.name + "\" layer " + std::to_string(i + 1), layer_pig);
            layers += " texture { " + layer_pig + " finish { " + layer_finish + " } }";
        }
        interior = "ior " + num(p.number("ior")) + " fade_distance " +
                   num(p.number("fade_distance")) + " fade_power " + num(p.number("fade_power")) +
                   " fade_color " + rgb(p.color("fade_color"));
    } else if (m.type == "hall") {
        const std::string what = "material \"" + m.name + "\"";
        const double kd = p.number("diffuse");
        const Color ks =
            std::holds_alternative<Color>(p.value("specular")) ? p.color("specular") : Color(0.5f);
        const Color kt = std::holds_alternative<Color>(p.value("transmission"))
                             ? p.color("transmission")
                             : Color(0.0f);
        const std::string fresnel = p.string("fresnel");
        const double ior = p.number("ior");
        const bool transmits = kt.max_band() > 0.0f;
        const double t = (kt[0] + kt[1] + kt[2]) / 3.0;
        pig = pigment(p, "color", "material \"" + m.name + "\"",
                      transmits ? " transmit " + num(t) : "");
        const std::string n = normal(p, what);
        if (!n.empty()) pig += " " + n;
        if (transmits && (kt[0] != kt[1] || kt[1] != kt[2]))
            warn(m.loc, what,
                 "coloured transmission exported as its mean (POV-Ray transmit is grey)");
        // Hall's ambient k_dr·F_dr·I_a is POV-Ray's α·C·k_a·ambient_light with k_a = k_dr.
        finish = "ambient " + num(kd) + " emission 0 diffuse " + num(kd) + " brilliance 1";
        if (ks.max_band() > 0.0f) {
            finish += " phong 0 specular " + num(ks.max_band()) + " roughness " +
                      num(1.0 / std::max(1e-6, p.number("exponent")));
            warn(m.loc, what, "highlights are Fresnel-weighted in glint, not in POV-Ray");
            if (fresnel == "dielectric" || fresnel == "schlick") {
                finish += " reflection { 0, " + rgb(ks) + " fresnel on }";
                if (fresnel == "schlick")
                    warn(m.loc, what, "Schlick's Fresnel exported as POV-Ray's exact Fresnel");
            } else if (fresnel == "constant") {
                finish += " reflection { " + rgb(ks * p.color("reflectance")) + " }";
            } else {
                const Color eta = p.color("eta"), k = p.color("k");
                Color r0;
                for (int b = 0; b < 3; ++b)
                    r0[b] = static_cast<float>(((eta[b] - 1) * (eta[b] - 1) + k[b] * k[b]) /
                                               ((eta[b] + 1) * (eta[b] + 1) + k[b] * k[b]));
                finish += " reflection { " + rgb(ks * r0) + ", " + rgb(ks) + " falloff 5 }";
                warn(m.loc, what,
                     "conductor Fresnel approximated by a falloff-5 reflection from R0");
            }
        } else {
            finish += " phong 0 specular 0 reflection { 0 }";
        }
        if (transmits) {
            finish += " conserve_energy";
            warn(m.loc, what, "transmitted highlights (k_st (T·L)^n') have no POV-Ray equivalent");
            warn(m.loc, what, "Fresnel-weighted transmission is approximated by conserve_energy");
        }
        interior = "ior " + num(transmits || fresnel == "dielectric" ? ior : 1.0);
        const Color tr = p.color("transmittance");
        if (transmits && tr.max_band() < 1.0f) {
            // Beer–Lambert T^d = exp(d ln T) is fade_power 1001: exp(−(1 − Cf) d / fd).
            double worst = 0.0;
            for (int b = 0; b < 3; ++b)
                worst = std::max(worst, -std::log(std::max(1e-30, double(tr[b]))));
            const double fd = 1.0 / worst;
            Color cf;
            for (int b = 0; b < 3; ++b)
                cf[b] = static_cast<float>(1.0 + fd * std::log(std::max(1e-30, double(tr[b]))));
            interior += " fade_distance " + num(fd) + " fade_power 1001 fade_color " + rgb(cf);
            warn(m.loc, what,
                 "Beer–Lambert on internal reflections is not applied by POV-Ray "
                 "(its fade acts on light refracted out only)");
        }
    } else {
        warn(m.loc, "material \"" + m.name + "\"",
             "type \"" + m.type + "\" has no POV-Ray equivalent; exported as grey diffuse");
        pig = "pigment { rgb 0.8 }";
        finish = "ambient 1 emission 0 diffuse 1 brilliance 1 phong 0 specular 0 reflection { 0 }";
    }
    if (!texture_body.empty())
        os << "#declare " << id << "_T = texture { " << texture_body << " }\n";
    else
        os << "#declare " << id << "_T = texture { " << pig << " finish { " << finish << " } }"
           << layers << "\n";
    os << "#declare " << id << "_I = interior { " << (interior.empty() ? "ior 1" : interior)
       << " }\n";
}

// A csg shape as POV-Ray CSG (reference §3.4.6): the same operations, its children inside with
// their own textures and transforms, the clipping solids untextured (they are never shown).
// The interior goes on the outermost node only: POV-Ray makes every `interior` written on a
// child a medium of its own, so a glass lens whose two spheres each carried one refracted at
// the entry only (measured: the QA scene csg_glass failed 5.6 % of its pixels that way); glint's
// csg is one medium, the first solid's material's.
void Exporter::csg(const ShapeDesc& s, std::ostream& os, const std::string& indent, bool textured) {
    const char* op = s.csg_op == CsgOp::merge          ? "merge"
                     : s.csg_op == CsgOp::intersection ? "intersection"
                     : s.csg_op == CsgOp::difference   ? "difference"
                                                       : "union";
    os << indent << op << " {\n";
    const bool outermost = m_csg_depth++ == 0;
    const Mat4d outer = m_csg_placement;
    m_csg_placement = s.transform * outer; // this node's transform, then the enclosing ones'
    for (const ShapeDesc& c : s.children) shape(c, os, indent + "  ", textured);
    m_csg_placement = outer;
    if (!s.clipped_by.empty()) {
        os << indent << "  clipped_by {\n";
        for (const ShapeDesc& c : s.clipped_by) shape(c, os, indent + "    ", false);
        os << indent << "  }\n";
    }
    if (!s.bounded_by.empty()) {
        os << indent << "  bounded_by {\n";
        for (const ShapeDesc& c : s.bounded_by) shape(c, os, indent + "    ", false);
        os << indent << "  }\n";
    }
    if (s.inverse) os << indent << "  inverse\n";
    if (s.visibility != k_seen_by_all)
        os << indent << " " << visibility_modifiers(s.visibility) << "\n";
    --m_csg_depth;
    if (outermost && textured) {
        const ShapeDesc* first = &s;
        while (first->kind == ShapeKind::csg && !first->children.empty())
            first = &first->children.front();
        os << indent << "  interior { " << m_material_ids.at(first->material) << "_I }\n";
    }
    if (!is_identity(s.transform)) os << indent << "  " << matrix(s.transform) << "\n";
    os << indent << "}\n";
}

void Exporter::shape(const ShapeDesc& s, std::ostream& os, const std::string& indent,
                     bool textured) {
    if (s.kind == ShapeKind::csg) {
        csg(s, os, indent, textured);
        return;
    }
    // The texture follows the matrix, so POV-Ray does not move it with the shape: glint's
    // textures stay where their own transform puts them in world space (issue 13 item 6). Inside
    // a definition written as a macro, the instance's inverse placement is undone the same way,
    // and inside csg nodes, whose transforms POV-Ray applies after the texture, theirs: the
    // texture sees own · inverse(I) · inverse(C) · C · I.
    const std::string csg_undo =
        is_identity(m_csg_placement) ? "" : " " + matrix(m_csg_placement.inverse());
    const std::string textured_part =
        s.kind == ShapeKind::instance || !textured
            ? ""
            : " texture { " + m_material_ids.at(s.material) + "_T" + m_texture_suffix + csg_undo +
                  " }" +
                  (m_csg_depth > 0 ? "" : " interior { " + m_material_ids.at(s.material) + "_I }");
    // no_image etc. go after the texture: `tex` ends every shape's modifiers below. A povray
    // material's double_illuminate is POV-Ray's object modifier.
    const PluginDesc* shape_material = textured && s.material < m_scene.materials.size()
                                           ? &m_scene.materials[s.material]
                                           : nullptr;
    const bool both_sides = shape_material && shape_material->type == "povray" &&
                            shape_material->params.boolean("double_illuminate");
    const std::string tex = textured_part + visibility_modifiers(s.visibility) +
                            (both_sides ? " double_illuminate" : "");
    const std::string xfm = is_identity(s.transform) ? "" : " " + matrix(s.transform);
    switch (s.kind) {
    case ShapeKind::sphere:
        if (is_sphere_array(s)) {
            // One object, as glint renders it (one objectId): a union of plain spheres, which
            // POV-Ray bounds itself (reference §3.4.6.2 "union"); its texture and transform
            // apply to all of them.
            os << indent << "union {\n";
            for (std::size_t i = 0; i < s.vertices.size(); ++i)
                os << indent << "  sphere { " << vec(s.vertices[i]) << ", " << num(s.uvs[i])
                   << " }\n";
            os << indent << " " << xfm << tex << "\n" << indent << "}\n";
            break;
        }
        os << indent << "sphere { " << vec(s.center) << ", " << num(s.radius) << xfm << tex
           << " }\n";
        break;
    case ShapeKind::plane:
        os << indent << "plane { " << vec(s.normal) << ", " << num(s.normal.dot(s.point)) << xfm
           << tex << " }\n";
        break;
    case ShapeKind::polygon:
    case ShapeKind::mesh: {
        // Polygons as the triangles glint renders, so both renderers see the same surface:
        // subdivision cages refined as glint refines them, vertex normals as smooth triangles.
        SubdividedMesh refined;
        if (s.subdivision) refined = subdivide(s.vertices, s.uvs, *s.subdivision);
        const bool sub = s.subdivision.has_value();
        const std::vector<Vec3d>& p = sub ? refined.positions : s.vertices;
        const std::vector<Vec3d>& n = sub ? refined.normals : s.normals;
        const std::vector<std::uint32_t>& index = sub ? refined.indices : s.indices;
        os << indent << "mesh {\n";
        for (std::size_t i = 0; i + 2 < index.size(); i += 3) {
            if (n.empty()) {
                os << indent << "  triangle { " << vec(p[index[i]]) << ", " << vec(p[index[i + 1]])
                   << ", " << vec(p[index[i + 2]]) << " }\n";
                continue;
            }
            os << indent << "  smooth_triangle {";
            for (int k = 0; k < 3; ++k)
                os << (k ? ", " : " ") << vec(p[index[i + k]]) << ", " << vec(n[index[i + k]]);
            os << " }\n";
        }
        // A closed mesh is a solid for POV-Ray only with an inside_vector; without it rays
        // never enter its interior and refraction differs. Polygons stay open surfaces.
        os << indent << " "
           << (s.kind == ShapeKind::mesh ? "inside_vector " + vec(s.inside_vector) : "") << xfm
           << tex << "\n"
           << indent << "}\n";
        break;
    }
    case ShapeKind::box:
        os << indent << "box { " << vec(s.solid.a) << ", " << vec(s.solid.b) << xfm << tex
           << " }\n";
        break;
    case ShapeKind::cylinder:
        os << indent << "cylinder { " << vec(s.solid.a) << ", " << vec(s.solid.b) << ", "
           << num(s.solid.r0) << (s.solid.open ? " open" : "") << xfm << tex << " }\n";
        break;
    case ShapeKind::cone:
        os << indent << "cone { " << vec(s.solid.a) << ", " << num(s.solid.r0) << ", "
           << vec(s.solid.b) << ", " << num(s.solid.r1) << (s.solid.open ? " open" : "") << xfm
           << tex << " }\n";
        break;
    case ShapeKind::disc:
        os << indent << "disc { " << vec(s.solid.a) << ", " << vec(s.solid.b) << ", "
           << num(s.solid.r0);
        if (s.solid.r1 > 0.0) os << ", " << num(s.solid.r1);
        os << xfm << tex << " }\n";
        break;
    case ShapeKind::torus:
        os << indent << "torus { " << num(s.solid.r0) << ", " << num(s.solid.r1) << xfm << tex
           << " }\n";
        break;
    case ShapeKind::superellipsoid:
        os << indent << "superellipsoid { <" << num(s.solid.r0) << ", " << num(s.solid.r1) << ">"
           << xfm << tex << " }\n";
        break;
    case ShapeKind::lathe: {
        // sturm: glint isolates every root; POV-Ray's faster solver can miss some (manual
        // §3.4.5.1.8), and the two must draw the same surface.
        const LatheProfile& l = *s.solid.lathe;
        os << indent << "lathe { " << lathe_spline_name(l.spline) << "_spline " << l.points.size();
        for (const auto& [r, y] : l.points) os << ", <" << num(r) << ", " << num(y) << ">";
        os << " sturm" << xfm << tex << " }\n";
        break;
    }
    case ShapeKind::quadric:
    case ShapeKind::poly: {
        // POV-Ray's own lists (glint/geometry/polynomial.h keeps its order); a quadric's
        // x², xy, xz, x, y², yz, y, z², z, 1 back to <A, B, C>, <D, E, F>, <G, H, I>, J.
        const std::vector<double>& c = s.solid.poly->c;
        if (s.kind == ShapeKind::quadric) {
            os << indent << "quadric { " << vec(Vec3d(c[0], c[4], c[7])) << ", "
               << vec(Vec3d(c[1], c[2], c[5])) << ", " << vec(Vec3d(c[3], c[6], c[8])) << ", "
               << num(c[9]);
        } else {
            os << indent << "poly { " << s.solid.poly->order << ", <";
            for (std::size_t i = 0; i < c.size(); ++i) os << (i ? ", " : "") << num(c[i]);
            os << ">";
        }
        os << xfm << tex << " }\n";
        break;
    }
    case ShapeKind::text: {
        // POV-Ray turns a text by 0.001° about x, y, z first (glint/io/pov_text_turn.h): undone
        // in the reverse order, so that it draws the glyphs where glint has them.
        const std::string d = num(k_pov_text_turn_degrees);
        const std::string text_unturn =
            " rotate -" + d + "*z rotate -" + d + "*y rotate -" + d + "*x";
        // The font by the path glint found, so POV-Ray reads the same file from any folder.
        os << indent << "text { ttf " << pov_string(s.text->font_path) << " "
           << pov_string(s.text->string) << " " << num(s.text->thickness) << ", "
           << vec(s.text->offset) << text_unturn << xfm << tex << " }\n";
        break;
    }
    case ShapeKind::prism: {
        // Validation put the swap of y and z in front of the prism's transform (the outline is
        // held as a glyph extruded along its z); POV-Ray's prism is in xz, swept along y, so the
        // swap comes off again (it is its own inverse). Each contour is written closed, its
        // first point repeated, as linear_spline needs.
        const Mat4d own = prism_frame() * s.transform;
        const GlyphOutline& g = *s.solid.glyph;
        if (std::any_of(g.segments.begin(), g.segments.end(),
                        [](const GlyphSegment& seg) { return seg.cubic; })) {
            // Curved splines as the cubic Béziers glint holds, four points a segment (a straight
            // one with its control points at the thirds: the same line).
            os << indent << "prism { bezier_spline " << (g.conic ? "conic_sweep " : "linear_sweep ")
               << num(g.z0) << ", " << num(g.z1) << ", " << 4 * g.segments.size();
            for (const GlyphSegment& seg : g.segments) {
                const double x3 = seg.end_x(), y3 = seg.end_y();
                const double x1 = seg.cubic ? seg.x1 : seg.x0 + (x3 - seg.x0) / 3.0;
                const double y1 = seg.cubic ? seg.y1 : seg.y0 + (y3 - seg.y0) / 3.0;
                const double x2 = seg.cubic ? seg.x2 : x3 - (x3 - seg.x0) / 3.0;
                const double y2 = seg.cubic ? seg.y2 : y3 - (y3 - seg.y0) / 3.0;
                for (const auto& [x, z] : {std::pair{seg.x0, seg.y0}, std::pair{x1, y1},
                                           std::pair{x2, y2}, std::pair{x3, y3}})
                    os << ", <" << num(x) << ", " << num(z) << ">";
            }
            os << (is_identity(own) ? "" : " " + matrix(own)) << tex << " }\n";
            break;
        }
        std::vector<std::pair<double, double>> points;
        bool open_contour = false;
        double sx = 0.0, sy = 0.0;
        for (const GlyphSegment& seg : g.segments) {
            if (!open_contour) {
                points.emplace_back(seg.x0, seg.y0);
                sx = seg.x0;
                sy = seg.y0;
                open_contour = true;
            }
            points.emplace_back(seg.end_x(), seg.end_y());
            if (seg.end_x() == sx && seg.end_y() == sy) open_contour = false;
        }
        os << indent << "prism { linear_spline " << (g.conic ? "conic_sweep " : "linear_sweep ")
           << num(g.z0) << ", " << num(g.z1) << ", " << points.size();
        for (const auto& [x, z] : points) os << ", <" << num(x) << ", " << num(z) << ">";
        os << (is_identity(own) ? "" : " " + matrix(own)) << tex << " }\n";
        break;
    }
    case ShapeKind::instance:
        if (s.material_given) {
            // The instance's material fills the definition's shapes that name none (as a
            // POV-Ray object's texture fills its untextured parts): written out as those shapes,
            // placed, so each carries the texture glint gives it.
            os << indent << "union {\n";
            for (ShapeDesc part : m_scene.definitions.at(s.definition).shapes) {
                inherit_material(part, s.material);
                part.transform = part.transform * s.transform;
                part.visibility &= s.visibility;
                shape(part, os, indent + "  ", textured);
            }
            os << indent << "}\n";
        } else if (m_macro_definitions.count(s.definition))
            os << indent << "object { D" << s.definition << "(transform { "
               << matrix(s.transform.inverse()) << " })" << xfm << tex << " }\n";
        else
            os << indent << "object { D" << s.definition << xfm << tex << " }\n";
        break;
    case ShapeKind::csg:
        break; // written above
    }
}

PovExport Exporter::run() {
    std::ostringstream os;
    const PluginDesc& integ = m_scene.integrator;
    int max_depth = 5;
    double bailout = 1.0 / 255.0;
    Color ambient(0.0f);
    if (integ.type == "whitted") {
        max_depth = static_cast<int>(integ.params.integer("max_depth"));
        bailout = integ.params.number("adc_bailout");
        ambient = integ.params.color("ambient");
    } else {
        m_out.warnings.push_back(integ.loc.to_string() + ": integrator \"" + integ.type +
                                 "\": exported as POV-Ray's recursive tracer");
    }
    // The hint writes +FE (OpenEXR, half floats): radiance above 1 survives it, where the 16-bit
    // PNG of +FN16 clamps, and a scene's radiance is not known before it is rendered.
    os << "// Exported by glint " GLINT_VERSION_STRING " from " << m_scene.file << "\n"
       << "// Render: povray +I<this> +W" << m_scene.image.width << " +H" << m_scene.image.height
       << " -D -A -GA +FE\n";
    if (!m_scene.image.aovs.empty()) {
        // AOVs are outputs, not part of the picture: POV-Ray has none of them (its +UA alpha
        // is the nearest thing), so they are named for the reader and the picture is unchanged.
        os << "// glint image.aovs:";
        for (Aov a : m_scene.image.aovs) os << " " << aov_name(a);
        os << " (no POV-Ray counterpart; +UA writes an alpha channel)\n";
    }
    os << "#version 3.7;\n"
       << "global_settings { assumed_gamma 1.0 max_trace_level " << max_depth + 1 << " adc_bailout "
       << num(bailout) << " ambient_light " << rgb(ambient) << " }\n"
       << "background { " << rgb(m_scene.background) << " }\n";
    if (m_scene.sky && m_scene.sky->type == "sky_layers") {
        // Layers are the sky_sphere's pigments, bottom first; POV-Ray composites them over the
        // scene's background, which takes the place of the texture's own.
        const ParamValues& q = m_scene.sky->params;
        if (q.color("background") != m_scene.background)
            warn(m_scene.sky->loc, "sky",
                 "sky_layers background differs from the scene's; POV-Ray uses the scene's");
        os << "sky_sphere {";
        for (const ColorMapEntry& e : q.color_map("layers")) {
            if (!e.desc) {
                os << " pigment { " << rgb(e.color) << " }";
                continue;
            }
            const ParamValues& l = e.desc->params;
            os << " " << pigment_with_filter(l, e.desc->loc, "sky layer");
        }
        os << " }\n";
    } else if (m_scene.sky) {
        // The sky texture, looked up at the ray direction, is POV-Ray's sky_sphere pigment.
        auto desc = std::make_shared<TextureDesc>();
        desc->type = m_scene.sky->type;
        desc->params = m_scene.sky->params;
        desc->loc = m_scene.sky->loc;
        ParamValues holder;
        holder.set("texture", TextureDescPtr(std::move(desc)));
        os << "sky_sphere { " << pigment(holder, "texture", "sky", "") << " }\n";
    }
    if (m_scene.fog) {
        const Fog& f = *m_scene.fog;
        os << "fog { fog_type " << (f.ground ? 2 : 1) << " distance " << num(f.distance)
           << " color rgbft <" << num(f.color[0]) << ", " << num(f.color[1]) << ", "
           << num(f.color[2]) << ", " << num(f.filter) << ", " << num(f.transmit) << ">";
        if (f.ground)
            os << " fog_offset " << num(f.offset) << " fog_alt " << num(f.altitude) << " up "
               << vec(f.up);
        os << " }\n";
    }

    // Camera: explicit vectors (povray-3.7.md §1, option A).
    const CameraDesc& c = m_scene.camera;
    const double aspect = c.aspect.value_or(double(m_scene.image.width) / m_scene.image.height);
    const Vec3d f = (c.look_at - c.position).normalized();
    const Vec3d r = f.cross(c.up).normalized();
    const Vec3d u = r.cross(f);
    if (c.vectors && c.type == CameraType::cylinder) {
        os << "camera { cylinder " << c.cylinder << " angle " << num(c.angle_degrees)
           << " location " << vec(c.position) << " direction " << vec(c.vectors->direction)
           << " right " << vec(c.vectors->right) << " up " << vec(c.vectors->up) << " }\n";
    } else if (c.vectors && is_angular(c.type)) {
        os << "camera { " << camera_type_name(c.type);
        if (c.type == CameraType::spherical)
            os << " angle " << num(c.angle_degrees) << ", " << num(c.vertical_angle_degrees);
        else if (c.type != CameraType::panoramic)
            os << " angle " << num(c.angle_degrees);
        os << " location " << vec(c.position) << " direction " << vec(c.vectors->direction)
           << " right " << vec(c.vectors->right) << " up " << vec(c.vectors->up) << " }\n";
    } else if (c.vectors) {
        os << "camera { " << (c.type == CameraType::perspective ? "perspective" : "orthographic")
           << " location " << vec(c.position) << " direction " << vec(c.vectors->direction)
           << " right " << vec(c.vectors->right) << " up " << vec(c.vectors->up) << " }\n";
    } else if (c.type == CameraType::perspective) {
        const double h = 2.0 * std::tan(radians(c.fov_degrees) / 2.0);
        os << "camera { perspective location " << vec(c.position) << " direction " << vec(f)
           << " right " << vec(r * (h * aspect)) << " up " << vec(u * h) << " }\n";
    } else {
        os << "camera { orthographic location " << vec(c.position) << " direction " << vec(f)
           << " right " << vec(r * (c.height * aspect)) << " up " << vec(u * c.height) << " }\n";
    }

    for (const PluginDesc& l : m_scene.lights) {
        const ParamValues& p = l.params;
        const std::string what = "light \"" + l.type + "\"";
        if (l.type == "point") {
            os << "light_source { " << vec(p.vec3("position")) << " color "
               << rgb(p.color("intensity"));
            const std::string& falloff = p.string("falloff");
            if (falloff == "pov")
                os << " fade_distance " << num(p.number("fade_distance")) << " fade_power "
                   << num(p.number("fade_power"));
            else if (falloff == "inverse_square")
                warn(l.loc, what, "1/d² falloff has no POV-Ray equivalent; exported without fade");
        } else if (l.type == "spot") {
            os << "light_source { " << vec(p.vec3("position")) << " color "
               << rgb(p.color("intensity")) << " spotlight point_at " << vec(p.vec3("point_at"))
               << " radius " << num(p.number("radius")) << " falloff "
               << num(std::max(p.number("radius"), p.number("falloff"))) << " tightness "
               << num(p.number("tightness"));
            if (p.boolean("inverse_square"))
                warn(l.loc, what, "1/d² falloff has no POV-Ray equivalent; exported without fade");
            else if (p.boolean("fade"))
                os << " fade_distance " << num(p.number("fade_distance")) << " fade_power "
                   << num(p.number("fade_power"));
            if (p.string("profile") != "povray")
                warn(l.loc, what, "the glTF cone profile is exported as POV-Ray's smoothstep");
        } else if (l.type == "directional") {
            const Vec3d d = p.vec3("direction").normalized();
            os << "light_source { " << vec(d * -1e6) << " color " << rgb(p.color("intensity"))
               << " parallel point_at <0, 0, 0>";
            warn(l.loc, what,
                 "POV-Ray's parallel light stops shadow rays 1e6 away (glint: unbounded)");
        } else {
            warn(l.loc, what, "no POV-Ray equivalent; left out");
            continue;
        }
        os << (p.boolean("shadowless") ? " shadowless }\n" : " }\n");
    }

    for (std::size_t i = 0; i < m_scene.materials.size(); ++i)
        material(i, m_scene.materials[i], os);
    for (std::size_t i = 0; i < m_scene.definitions.size(); ++i) {
        const std::vector<ShapeDesc>& shapes = m_scene.definitions[i].shapes;
        const bool textured = std::any_of(shapes.begin(), shapes.end(), [&](const ShapeDesc& s) {
            const auto& values = m_scene.materials.at(s.material).params.values();
            return std::any_of(values.begin(), values.end(), [](const auto& kv) {
                return std::holds_alternative<TextureDescPtr>(kv.second);
            });
        });
        if (textured) {
            // POV-Ray would move the textures with each instance; a macro takes the instance's
            // inverse placement and applies it to them first, so they stay in world space.
            m_macro_definitions.insert(i);
            m_texture_suffix = " transform Inverse";
            os << "#macro D" << i << "(Inverse) union {\n";
            for (const ShapeDesc& s : shapes) shape(s, os, "  ");
            os << "} #end\n";
            m_texture_suffix.clear();
            continue;
        }
        os << "#declare D" << i << " = union {\n";
        for (const ShapeDesc& s : shapes) shape(s, os, "  ");
        os << "}\n";
    }
    for (const ShapeDesc& s : m_scene.shapes) shape(s, os, "");
    m_out.sdl = os.str();
    return m_out;
}

} // namespace

PovExport export_pov(const SceneDesc& scene) {
    return Exporter(scene).run();
}

} // namespace glint
