#pragma once
// The SDL scene's mapping onto glint's scene IR, in three files: pov_to_ir.cpp (the document,
// cameras, lights, globals, the object walk), pov_ir_textures.cpp (pigments, finishes, media,
// materials) and pov_ir_shapes.cpp (one object as a shape or a csg). docs/povray-import.md
// "Mapping" says what maps to what.
#include "glint/scene/ir.h"
#include "pov_degenerate.h"
#include "pov_reader.h"

#include <map>
#include <optional>
#include <string>

namespace glint::pov {

// Shortest text that reads back as the same double ("%.17g"), -0 written as 0.
std::string number_text(double v);

class IrBuilder {
  public:
    IrBuilder(const PovScene& scene, const PovOptions& options, Logger* log)
        : m_scene(scene), m_options(options), m_log(log) {}
    ir::NodePtr run(const std::string& path);
    const Uses& found() const { return m_extra; }

  private:
    ir::NodePtr node(ir::NodeKind kind, const SourceLoc& loc) {
        auto n = std::make_shared<ir::Node>();
        n->kind = kind;
        n->loc = loc;
        return n;
    }
    ir::NodePtr num(double v, const SourceLoc& loc) {
        auto n = node(ir::NodeKind::scalar, loc);
        n->scalar = number_text(v);
        return n;
    }
    ir::NodePtr text(const std::string& s, const SourceLoc& loc) {
        auto n = node(ir::NodeKind::scalar, loc);
        n->scalar = s;
        n->quoted = true;
        return n;
    }
    // docs/scene-format.md "visibility": the classes that do not see the shape, written false.
    ir::NodePtr visibility_map(std::uint8_t visibility, const SourceLoc& loc) {
        auto m = node(ir::NodeKind::map, loc);
        if (!(visibility & k_seen_by_camera)) put(*m, "camera", word("false", loc));
        if (!(visibility & k_seen_in_reflections)) put(*m, "reflections", word("false", loc));
        if (!(visibility & k_casts_shadows)) put(*m, "shadows", word("false", loc));
        return m;
    }
    ir::NodePtr word(const std::string& s, const SourceLoc& loc) {
        auto n = node(ir::NodeKind::scalar, loc);
        n->scalar = s;
        return n;
    }
    ir::NodePtr vec(const Vec3d& v, const SourceLoc& loc) {
        auto n = node(ir::NodeKind::sequence, loc);
        for (int i = 0; i < 3; ++i) n->items.push_back(num(v[i], loc));
        return n;
    }
    // [a, b]: a prism's heights or outline point, a superellipsoid's exponents.
    ir::NodePtr pair(double a, double b, const SourceLoc& loc) {
        auto n = node(ir::NodeKind::sequence, loc);
        n->items.push_back(num(a, loc));
        n->items.push_back(num(b, loc));
        return n;
    }
    ir::NodePtr rgb(const Vector& c, const SourceLoc& loc) {
        return vec(Vec3d(c.c[0], c.c[1], c.c[2]), loc);
    }
    static void put(ir::Node& map, const std::string& key, ir::NodePtr value) {
        map.entries.push_back({key, value->loc, std::move(value)});
    }

    void flatten(const Object& o, const Texture* inherited, const std::optional<Interior>& interior,
                 const Texture& default_texture, ir::Node& shapes,
                 std::uint8_t visibility = k_seen_by_all);
    // `shown_alone`: not part of a csg, so a flat box may become a polygon (not a solid).
    ir::NodePtr leaf(const Object& o, const Texture* tex, const std::optional<Interior>& in,
                     const Texture& default_texture, bool with_material, bool shown_alone = false);
    ir::NodePtr solid(const Object& o, const Texture* inherited,
                      const std::optional<Interior>& interior, const Texture& default_texture,
                      bool with_material, bool top = false);
    std::string material(const Texture& t, const std::optional<Interior>& in, const SourceLoc& loc);
    void surface(ir::Node& m, const Texture& t, const SourceLoc& loc, bool with_exponent);
    void texture_map(ir::Node& m, const TextureMap& map, const SourceLoc& loc);
    ir::NodePtr pigment(const Pigment& p, const SourceLoc& loc, const Mat4d& outer = Mat4d(),
                        const WarpList& outer_warps = {});
    ir::NodePtr average(const Pigment& p, const SourceLoc& loc, const Mat4d& m,
                        const WarpList& chain);
    ir::NodePtr sky();
    static bool uniform_filter_transmit(const Pigment& p, Vector& ft);
    static Pigment filter_transmit_pigment(const Pigment& p);
    void image_map(ir::Node& t, const ImageMap& im, const SourceLoc& loc);
    // How many enclosing objects (the current one included) have double_illuminate: their
    // materials get the povray material's double_illuminate.
    int m_double_illuminate = 0;
    struct DoubleIlluminate {
        DoubleIlluminate(int& depth, bool on) : m_depth(depth), m_on(on) { m_depth += m_on; }
        ~DoubleIlluminate() { m_depth -= m_on; }
        DoubleIlluminate(const DoubleIlluminate&) = delete;
        DoubleIlluminate& operator=(const DoubleIlluminate&) = delete;
        int& m_depth;
        int m_on;
    };
    ir::NodePtr transform(const Mat4d& m, const SourceLoc& loc);
    ir::NodePtr warps(const WarpList& warps, const SourceLoc& loc);
    void unsupported(const std::string& feature, const SourceLoc& loc) {
        m_extra.push_back(Use{feature, loc, ~std::uint64_t(0)});
    }

    // True (and warns) when POV-Ray shows nothing of `o` (pov_degenerate.h), so it is left out.
    bool left_out(const Object& o) {
        const std::string why = invisible_reason(o);
        if (why.empty()) return false;
        if (m_log)
            m_log->warn(o.loc.to_string() + ": " + why +
                        ": left out (POV-Ray 3.7 renders nothing of it)");
        return true;
    }

    const PovScene& m_scene;
    const PovOptions& m_options;
    Logger* m_log;
    ir::NodePtr m_materials;
    std::map<std::string, std::string> m_material_names; // parameters -> name
    Uses m_extra;                                        // found while mapping
};

} // namespace glint::pov
