// The read SDL scene as glint's scene IR (docs/povray-import.md "Mapping"): the same tree the
// YAML loader builds, with every node located in the .pov file it came from, so validation
// reports positions in the user's own file.
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/transform.h"
#include "pov_default_maps.h"
#include "pov_degenerate.h"
#include "pov_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

namespace glint {

namespace {

using namespace pov;

std::string number_text(double v) {
    if (v == 0.0) v = 0.0;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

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

ir::NodePtr IrBuilder::transform(const Mat4d& m, const SourceLoc& loc) {
    // glint writes matrices in the column-vector convention (docs/scene-format.md).
    auto list = node(ir::NodeKind::sequence, loc);
    auto op = node(ir::NodeKind::map, loc);
    auto rows = node(ir::NodeKind::sequence, loc);
    for (int r = 0; r < 4; ++r) {
        auto row = node(ir::NodeKind::sequence, loc);
        for (int c = 0; c < 4; ++c)
            row->items.push_back(num(r == 3 ? (c == 3 ? 1.0 : 0.0) : m[c][r], loc));
        rows->items.push_back(row);
    }
    put(*op, "matrix", rows);
    list->items.push_back(op);
    return list;
}

// POV-Ray's `average` (§3.4.7.4.1): Σ wᵢ·Cᵢ / Σ wᵢ, glint's texture `average`. Only the ratios of
// the weights count, so they are divided by the largest (into glint's map range [0, 1]) and the
// entries sorted by weight (glint's maps are non-decreasing); the sum is the same. Every
// transform of the average is its entries' (it has no space of its own). The reader reported
// negative weights and a zero total.
// A pigment's warps as the IR's `warps` list (docs/scene-format.md "Warps"), in the order written.
ir::NodePtr IrBuilder::warps(const WarpList& list, const SourceLoc& loc) {
    auto out = node(ir::NodeKind::sequence, loc);
    for (const WarpStep& s : list) {
        auto e = node(ir::NodeKind::map, loc);
        switch (s.kind) {
        case WarpStep::Kind::transform:
            put(*e, "type", word("transform", loc));
            put(*e, "transform", transform(s.transform, loc));
            break;
        case WarpStep::Kind::repeat:
            put(*e, "type", word("repeat", loc));
            put(*e, "direction", vec(s.vector, loc));
            if (s.offset != Vec3d(0, 0, 0)) put(*e, "offset", vec(s.offset, loc));
            if (s.flip != Vec3d(0, 0, 0)) put(*e, "flip", vec(s.flip, loc));
            break;
        case WarpStep::Kind::black_hole:
            put(*e, "type", word("black_hole", loc));
            put(*e, "center", vec(s.vector, loc));
            put(*e, "radius", num(s.radius, loc));
            if (s.strength != 1.0) put(*e, "strength", num(s.strength, loc));
            if (s.falloff != 2.0) put(*e, "falloff", num(s.falloff, loc));
            if (s.inverse_hole) put(*e, "inverse", word("true", loc));
            if (s.offset != Vec3d(0, 0, 0)) put(*e, "repeat", vec(s.offset, loc));
            break;
        case WarpStep::Kind::turbulence:
            put(*e, "type", word("turbulence", loc));
            put(*e, "amount", vec(s.vector, loc));
            put(*e, "octaves", num(s.octaves, loc));
            put(*e, "omega", num(s.omega, loc));
            put(*e, "lambda", num(s.lambda, loc));
            break;
        case WarpStep::Kind::planar:
            put(*e, "type", word("planar", loc));
            put(*e, "normal", vec(s.vector, loc));
            if (s.distance != 0.0) put(*e, "distance", num(s.distance, loc));
            break;
        case WarpStep::Kind::spherical:
        case WarpStep::Kind::cylindrical:
        case WarpStep::Kind::toroidal:
            put(*e, "type",
                word(s.kind == WarpStep::Kind::spherical     ? "spherical"
                     : s.kind == WarpStep::Kind::cylindrical ? "cylindrical"
                                                             : "toroidal",
                     loc));
            put(*e, "orientation", vec(s.vector, loc));
            if (s.dist_exp != 0.0) put(*e, "dist_exp", num(s.dist_exp, loc));
            if (s.kind == WarpStep::Kind::toroidal && s.major_radius != 1.0)
                put(*e, "major_radius", num(s.major_radius, loc));
            break;
        case WarpStep::Kind::cubic:
            put(*e, "type", word("cubic", loc));
            break;
        }
        out->items.push_back(e);
    }
    return out;
}

ir::NodePtr IrBuilder::average(const Pigment& p, const SourceLoc& loc, const Mat4d& m,
                               const WarpList& chain) {
    auto t = node(ir::NodeKind::map, loc);
    put(*t, "type", word("average", loc));
    if (!p.map_given) return t; // POV-Ray requires the map; the reader let it be reported
    std::vector<const MapEntry*> entries;
    double largest = 0.0;
    for (const MapEntry& e : p.map) {
        entries.push_back(&e);
        largest = std::max(largest, e.value);
    }
    if (largest <= 0.0) return t;
    std::stable_sort(entries.begin(), entries.end(),
                     [](const MapEntry* a, const MapEntry* b) { return a->value < b->value; });
    auto map = node(ir::NodeKind::sequence, loc);
    for (const MapEntry* e : entries) {
        auto entry = node(ir::NodeKind::sequence, loc);
        entry->items.push_back(num(std::clamp(e->value / largest, 0.0, 1.0), loc));
        if (e->pigment) {
            m_extra.insert(m_extra.end(), e->pigment->uses.begin(), e->pigment->uses.end());
            entry->items.push_back(pigment(*e->pigment, loc, m, chain));
        } else {
            entry->items.push_back(rgb(e->color, loc));
        }
        map->items.push_back(entry);
    }
    put(*t, "color_map", map);
    return t;
}

ir::NodePtr IrBuilder::pigment(const Pigment& p, const SourceLoc& loc, const Mat4d& outer,
                               const WarpList& outer_warps) {
    if (p.kind == Pigment::Kind::color) return rgb(p.color, loc);
    // POV-Ray transforms a pattern with every transform applied to it or, later, to its texture
    // and object (pov_items.cpp, apply_transform); p.transform holds them all, and a pigment
    // inside another (a checker's, a pigment_map's) also follows the outer one's. glint's
    // textures are placed in world space by their own `transform`, so that is what it gets.
    // The pigments inside a pattern (a checker's, a pigment_map's) are evaluated at the point
    // the pattern is, after its transforms and warps: measured, the inner pigment of
    // `gradient y pigment_map { … } scale 2 warp { repeat 0.4*y } translate x` sees <1.3, 2.2, 3>
    // at <0.15, 0.1, 1.5>. So this pattern's chain is its own warps then, below an outer pattern
    // with warps, its transform as a step and the outer chain; `m` is what is left for the
    // texture's `transform`.
    WarpList chain = p.warps;
    Mat4d m = p.transform * outer;
    if (!outer_warps.empty()) {
        if (p.transform != Mat4d()) {
            WarpStep own;
            own.kind = WarpStep::Kind::transform;
            own.transform = p.transform;
            own.inverse = p.transform.inverse();
            chain.push_back(own);
        }
        chain.insert(chain.end(), outer_warps.begin(), outer_warps.end());
        m = outer;
    }
    auto t = node(ir::NodeKind::map, loc);
    auto slot = [&](const Vector& c, const std::shared_ptr<const Pigment>& sub) {
        if (!sub) return rgb(c, loc);
        m_extra.insert(m_extra.end(), sub->uses.begin(), sub->uses.end());
        return pigment(*sub, loc, m, chain);
    };
    switch (p.kind) {
    case Pigment::Kind::checker:
        put(*t, "type", word("checker", loc));
        // POV-Ray 3.7 samples a pigment at the intersection point only (its anti-aliasing is
        // supersampling), and QA compares pixel for pixel: no footprint filtering.
        put(*t, "filter", word("point", loc));
        put(*t, "color1", slot(p.color1, p.slots[0]));
        put(*t, "color2", slot(p.color2, p.slots[1]));
        break;
    case Pigment::Kind::hexagon:
        put(*t, "type", word("hexagon", loc));
        put(*t, "color1", slot(p.color1, p.slots[0]));
        put(*t, "color2", slot(p.color2, p.slots[1]));
        put(*t, "color3", slot(p.color3, p.slots[2]));
        break;
    case Pigment::Kind::brick:
        put(*t, "type", word("brick", loc));
        put(*t, "color1", slot(p.color1, p.slots[0]));
        put(*t, "color2", slot(p.color2, p.slots[1]));
        put(*t, "brick_size", vec(p.brick_size, loc));
        put(*t, "mortar", num(p.mortar, loc));
        break;
    case Pigment::Kind::pattern: {
        if (p.pattern == "average") return average(p, loc, m, chain);
        put(*t, "type", word(p.pattern, loc));
        if (p.pattern == "gradient") put(*t, "direction", vec(p.direction, loc));
        if (p.pattern == "spiral1") put(*t, "arms", num(p.arms, loc));
        if (p.pattern == "agate" && p.agate_turb != 1.0)
            put(*t, "agate_turb", num(p.agate_turb, loc));
        if (p.pattern == "crackle") {
            put(*t, "form", vec(p.crackle_form, loc));
            put(*t, "metric", num(p.metric, loc));
            put(*t, "offset", num(p.offset, loc));
            put(*t, "solid", word(p.solid ? "true" : "false", loc));
        }
        // Without a map, POV-Ray's built-in one for the patterns that have one (measured,
        // pov_default_maps.cpp); the others map to black → white, glint's default map.
        const std::vector<MapEntry>* entries = p.map_given ? &p.map : nullptr;
        if (!entries && !p.is_normal) entries = default_color_map(p.keyword);
        if (entries) {
            auto map = node(ir::NodeKind::sequence, loc);
            for (const MapEntry& e : *entries) {
                auto entry = node(ir::NodeKind::sequence, loc);
                entry->items.push_back(num(std::clamp(e.value, 0.0, 1.0), loc));
                entry->items.push_back(slot(e.color, e.pigment));
                map->items.push_back(entry);
            }
            // POV-Ray sorts nothing; glint requires non-decreasing values (as POV-Ray's
            // manual writes them), so an out-of-order map is reported by validation.
            put(*t, "color_map", map);
        }
        if (!p.wave.empty()) put(*t, "wave", word(p.wave, loc));
        if (p.wave == "poly") put(*t, "exponent", num(p.exponent, loc));
        if (p.frequency != 1.0) put(*t, "frequency", num(p.frequency, loc));
        if (p.phase != 0.0) put(*t, "phase", num(p.phase, loc));
        if (p.is_normal) {
            put(*t, "amount", num(p.amount, loc));
            if (p.accuracy != 0.02) put(*t, "accuracy", num(p.accuracy, loc));
        }
        if (p.turbulence != Vec3d(0, 0, 0)) {
            put(*t, "turbulence", vec(p.turbulence, loc));
            put(*t, "octaves", num(std::clamp(p.octaves, 1, 9), loc));
            put(*t, "omega", num(p.omega, loc));
            put(*t, "lambda", num(p.lambda, loc));
            // Approximate, like every noise of glint (docs/povray-compat.md "Patterns"); the
            // manual says marble and wood treat classic turbulence "slightly differently".
        }
        break;
    }
    case Pigment::Kind::image:
        image_map(*t, p.image, loc);
        break;
    case Pigment::Kind::color:
        break;
    }
    if (!chain.empty()) put(*t, "warps", warps(chain, loc));
    if (m != Mat4d()) put(*t, "transform", transform(m, loc));
    return t;
}

// An image_map as the image texture with POV-Ray's projection (plugins/texture/image.cpp), its
// file decoded by POV-Ray 3.7's rules for image_map input (tutorial §2.3.4.6 "Gamma in Input
// Images"): `gamma G` as the power law, `gamma srgb` as sRGB; otherwise OpenEXR and Radiance HDR
// are linear, PPM and PGM taken as they are, every other format sRGB-encoded (a PNG's gAMA or
// sRGB chunk is not read: docs/povray-compat.md "Image maps").
void IrBuilder::image_map(ir::Node& t, const ImageMap& im, const SourceLoc& loc) {
    if (m_scene.version < 3.7) unsupported("image_map under #version 3.6 gamma rules", loc);
    put(t, "type", word("image", loc));
    put(t, "file", text(im.file, loc));
    put(t, "projection",
        word(im.map_type == 1   ? "spherical"
             : im.map_type == 2 ? "cylindrical"
             : im.map_type == 5 ? "torus"
                                : "planar",
             loc));
    if (im.once) put(t, "once", word("true", loc));
    // Measured kernels (docs/povray-compat.md "Image maps"): 3 is Keys' cubic convolution, 4
    // the inverse squared distance over the 2 x 2 pixels around the point.
    put(t, "filter",
        word(im.interpolate == 2   ? "bilinear"
             : im.interpolate == 3 ? "catmull_rom"
             : im.interpolate == 4 ? "inverse_distance"
                                   : "closest",
             loc));
    // POV-Ray samples the image at the point: no footprint filtering.
    put(t, "mipmap", word("none", loc));
    if (im.gamma_srgb) {
        put(t, "colorspace", word("srgb_encoded", loc));
    } else if (im.gamma) {
        put(t, "colorspace", word("data", loc));
        put(t, "gamma", num(*im.gamma, loc));
    } else if (im.format == "exr" || im.format == "hdr") {
        put(t, "colorspace", word("auto", loc));
    } else if (im.format == "ppm" || im.format == "pgm") {
        put(t, "colorspace", word("data", loc));
    } else {
        put(t, "colorspace", word("srgb_encoded", loc));
    }
    if (im.filter_transmit) {
        put(t, "channels", word("filter_transmit", loc));
        put(t, "filter_all", num(im.filter_all, loc));
        put(t, "transmit_all", num(im.transmit_all, loc));
    }
}

// The sky_sphere's pigments as the sky texture: one opaque pigment as it is, otherwise the
// `sky_layers` texture compositing them bottom first over the background by their filter and
// transmit (plugins/texture/sky_layers.cpp has the measured rule).
ir::NodePtr IrBuilder::sky() {
    const SourceLoc& at = m_scene.sky_loc;
    Vector ft;
    const Pigment& first = m_scene.sky.front();
    if (m_scene.sky.size() == 1 && uniform_filter_transmit(first, ft) && ft.c[3] == 0.0 &&
        ft.c[4] == 0.0) {
        ir::NodePtr one = pigment(first, at);
        if (one->kind == ir::NodeKind::map) return one;
        auto constant = node(ir::NodeKind::map, at); // a plain colour: the constant texture
        put(*constant, "type", word("constant", at));
        put(*constant, "color", one);
        return constant;
    }
    auto layers = node(ir::NodeKind::sequence, at);
    for (std::size_t i = 0; i < m_scene.sky.size(); ++i) {
        const Pigment& p = m_scene.sky[i];
        auto l = node(ir::NodeKind::map, at);
        put(*l, "type", word("povray_layer", at));
        put(*l, "pigment", pigment(p, at));
        ft = Vector{}; // a pattern with a built-in map has no colours of its own to visit
        const bool uniform = uniform_filter_transmit(p, ft);
        double filter = uniform ? ft.c[3] : 0.0, transmit = uniform ? ft.c[4] : 0.0;
        // Measured: under #version 3.6 rules POV-Ray 3.7 lets a layer above the first transmit
        // where it filters (f 0.5, and f 0.3 t 0.2, gave transmit 0.5, f 1 transmit 1); the
        // bottom layer still filters the background.
        if (i > 0 && m_scene.version < 3.7) {
            if (!uniform) unsupported("sky_sphere filter along a pattern under #version 3.6", at);
            transmit += filter;
            filter = 0.0;
        }
        if (!uniform) put(*l, "filter_transmit", pigment(filter_transmit_pigment(p), at));
        put(*l, "filter", num(filter, at));
        put(*l, "transmit", num(transmit, at));
        auto entry = node(ir::NodeKind::sequence, at);
        entry->items.push_back(num(0.0, at));
        entry->items.push_back(l);
        layers->items.push_back(entry);
    }
    auto t = node(ir::NodeKind::map, at);
    put(*t, "type", word("sky_layers", at));
    put(*t, "background", rgb(m_scene.background, at));
    put(*t, "layers", layers);
    return t;
}

// Every colour a pigment can take: its own, or those of its pattern's entries and slots, down
// through nested pigments.
void for_each_colour(const Pigment& q, const std::function<void(const Vector&)>& take) {
    auto slot = [&](const Vector& c, const std::shared_ptr<const Pigment>& sub) {
        if (sub)
            for_each_colour(*sub, take);
        else
            take(c);
    };
    switch (q.kind) {
    case Pigment::Kind::color:
        take(q.color);
        break;
    case Pigment::Kind::hexagon:
        slot(q.color3, q.slots[2]);
        [[fallthrough]];
    case Pigment::Kind::checker:
    case Pigment::Kind::brick:
        slot(q.color1, q.slots[0]);
        slot(q.color2, q.slots[1]);
        break;
    case Pigment::Kind::pattern:
        for (const MapEntry& e : q.map) slot(e.color, e.pigment);
        break;
    case Pigment::Kind::image: {
        // Its filter and transmit vary with the file's alpha channel and `once`, which only the
        // texture sees: two different ones, so that the image's filter_transmit copy is used.
        Vector c{{1.0, 1.0, 1.0, q.image.filter_all, q.image.transmit_all}, 5, true};
        take(c);
        c.c[4] += 1.0;
        take(c);
        break;
    }
    }
}

// The filter and transmit of a pigment, when every colour it can take has the same ones (glint's
// povray material has one filter and one transmit for the whole surface).
bool IrBuilder::uniform_filter_transmit(const Pigment& p, Vector& ft) {
    bool first = true, same = true;
    for_each_colour(p, [&](const Vector& c) {
        if (first) {
            ft = c;
            first = false;
        } else if (c.c[3] != ft.c[3] || c.c[4] != ft.c[4]) {
            same = false;
        }
    });
    return same;
}

// A texture's pigment (with its filter and transmit), normal and finish as parameters of the
// povray material or of a povray_layer (the same names; a layer has no reflection_exponent).
void IrBuilder::surface(ir::Node& m, const Texture& t, const SourceLoc& loc, bool with_exponent) {
    const Finish& f = t.finish;
    put(m, "pigment", pigment(t.pigment, loc));
    // A normal is a pattern texture with its amount (§3.4.6.2), placed like a pigment.
    if (t.normal && t.normal->kind == Pigment::Kind::pattern)
        put(m, "normal", pigment(*t.normal, loc));
    Vector ft = t.pigment.color;
    if (!uniform_filter_transmit(t.pigment, ft)) {
        // The same pattern with (filter, transmit, 0) for colours gives them at every point: the
        // material's filter_transmit (colour maps interpolate all five components alike).
        put(m, "filter_transmit", pigment(filter_transmit_pigment(t.pigment), loc));
        ft.c[3] = ft.c[4] = 0.0;
    }
    // Any colour with filter, also one entry of a pattern (`checker rgb 0.8 filter 0.5, ...`
    // rendered with 3.7's rule before: 50 % of a plane's pixels off by up to 0.05).
    bool any_filter = false;
    for_each_colour(t.pigment, [&](const Vector& c) { any_filter |= c.c[3] != 0.0; });
    // Under #version 3.6 rules the opacity is 1 − t − f·max(C) (the povray material's
    // legacy_filter, measured); for layers it was not measured.
    if (any_filter && m_scene.version < 3.7) {
        if (with_exponent && t.layers.empty())
            put(m, "legacy_filter", word("true", loc));
        else
            unsupported("filter under #version 3.6 rules in a layered texture", loc);
    }
    put(m, "filter", num(ft.c[3], loc));
    put(m, "transmit", num(ft.c[4], loc));
    put(m, "ambient", rgb(f.ambient, loc));
    put(m, "emission", rgb(f.emission, loc));
    put(m, "diffuse", num(f.diffuse, loc));
    put(m, "brilliance", num(f.brilliance, loc));
    put(m, "phong", num(f.phong, loc));
    put(m, "phong_size", num(f.phong_size, loc));
    put(m, "specular", num(f.specular, loc));
    put(m, "roughness", num(f.roughness, loc));
    put(m, "metallic", num(f.metallic, loc));
    put(m, "reflection", rgb(f.reflection, loc));
    if (f.reflection_min) put(m, "reflection_min", rgb(*f.reflection_min, loc));
    put(m, "reflection_falloff", num(f.reflection_falloff, loc));
    put(m, "fresnel", word(f.fresnel ? "true" : "false", loc));
    put(m, "reflection_metallic", num(f.reflection_metallic, loc));
    if (with_exponent) put(m, "reflection_exponent", num(f.reflection_exponent, loc));
    put(m, "conserve_energy", word(f.conserve_energy ? "true" : "false", loc));
}

// `p` with every colour <r, g, b, f, t> replaced by <f, t, 0>: where a pattern's colours differ
// in filter or transmit, this pigment gives them at each point.
Pigment IrBuilder::filter_transmit_pigment(const Pigment& p) {
    const auto ft = [](const Vector& c) {
        Vector v = c;
        v.c = {c.c[3], c.c[4], 0.0, 0.0, 0.0};
        return v;
    };
    Pigment q = p;
    q.image.filter_transmit = p.kind == Pigment::Kind::image;
    q.color = ft(p.color);
    q.color1 = ft(p.color1);
    q.color2 = ft(p.color2);
    q.color3 = ft(p.color3);
    for (auto& s : q.slots)
        if (s) s = std::make_shared<const Pigment>(filter_transmit_pigment(*s));
    for (MapEntry& e : q.map) {
        e.color = ft(e.color);
        if (e.pigment)
            e.pigment = std::make_shared<const Pigment>(filter_transmit_pigment(*e.pigment));
    }
    return q;
}

std::string IrBuilder::material(const Texture& t, const std::optional<Interior>& in,
                                const SourceLoc& loc) {
    auto m = node(ir::NodeKind::map, loc);
    put(*m, "type", word("povray", loc));
    surface(*m, t, loc, true);
    if (!t.layers.empty()) {
        // Layered texture: entries [0, {type: povray_layer, …}], bottom first (the value is
        // unused; docs/scene-format.md).
        auto list = node(ir::NodeKind::sequence, loc);
        for (const Texture& layer : t.layers) {
            auto l = node(ir::NodeKind::map, loc);
            put(*l, "type", word("povray_layer", loc));
            surface(*l, layer, loc, false);
            if (layer.finish.reflection_exponent != t.finish.reflection_exponent)
                unsupported("reflection_exponent differing between texture layers", loc);
            auto entry = node(ir::NodeKind::sequence, loc);
            entry->items.push_back(num(0.0, loc));
            entry->items.push_back(l);
            list->items.push_back(entry);
        }
        put(*m, "layers", list);
    }
    const Interior i = in.value_or(Interior{});
    put(*m, "ior", num(in ? i.ior : t.finish.ior.value_or(1.0), loc));
    put(*m, "fade_distance", num(i.fade_distance, loc));
    put(*m, "fade_power", num(i.fade_power, loc));
    put(*m, "fade_color", rgb(i.fade_color, loc));
    if (m_double_illuminate > 0) put(*m, "double_illuminate", word("true", loc));
    // One material per distinct set of parameters.
    std::ostringstream key;
    std::function<void(const ir::Node&)> dump = [&](const ir::Node& n) {
        key << n.scalar << '[';
        for (const auto& it : n.items) dump(*it);
        for (const auto& e : n.entries) {
            key << e.key << ':';
            dump(*e.value);
        }
        key << ']';
    };
    dump(*m);
    auto [it, fresh] = m_material_names.try_emplace(key.str(), "");
    if (fresh) {
        it->second = "m" + std::to_string(m_material_names.size() - 1);
        put(*m_materials, it->second, m);
        m_materials->entries.back().key_loc = loc;
    }
    return it->second;
}

void IrBuilder::flatten(const Object& o, const Texture* inherited,
                        const std::optional<Interior>& interior, const Texture& default_texture,
                        ir::Node& shapes, std::uint8_t visibility) {
    visibility &= o.visibility; // a union's no_shadow (etc.) holds for all its parts
    if (left_out(o)) return;
    const DoubleIlluminate both_sides(m_double_illuminate, o.double_illuminate);
    const auto shown = [&](ir::NodePtr n) {
        if (visibility != k_seen_by_all) put(*n, "visibility", visibility_map(visibility, o.loc));
        shapes.items.push_back(n);
    };
    if (o.kind == Object::Kind::csg || o.inverse || !o.clip.empty() || !o.bound.empty()) {
        // A csg, or a solid made one by inverse, clipped_by or bounded_by: one shape.
        if (auto n = solid(o, inherited, interior, default_texture, true, true)) shown(n);
        return;
    }
    m_extra.insert(m_extra.end(), o.uses.begin(), o.uses.end());
    const Texture* tex = o.texture ? &*o.texture : inherited;
    const std::optional<Interior> in = o.interior ? o.interior : interior;
    if (o.kind == Object::Kind::group) {
        for (const auto& child : o.children)
            flatten(*child, tex, in, default_texture, shapes, visibility);
        return;
    }
    shown(leaf(o, tex, in, default_texture, true, true));
}

ir::NodePtr IrBuilder::leaf(const Object& o, const Texture* tex, const std::optional<Interior>& in,
                            const Texture& default_texture, bool with_material, bool shown_alone) {
    const Texture& t = tex ? *tex : default_texture;
    if (with_material) { // a clipping solid is never shown: its texture does not matter
        for (const Uses* u : {&t.uses, &t.pigment.uses, &t.finish.uses})
            m_extra.insert(m_extra.end(), u->begin(), u->end());
        if (t.normal) m_extra.insert(m_extra.end(), t.normal->uses.begin(), t.normal->uses.end());
        for (const Texture& l : t.layers) {
            for (const Uses* u : {&l.uses, &l.pigment.uses, &l.finish.uses})
                m_extra.insert(m_extra.end(), u->begin(), u->end());
            if (l.normal)
                m_extra.insert(m_extra.end(), l.normal->uses.begin(), l.normal->uses.end());
        }
        if (in) m_extra.insert(m_extra.end(), in->uses.begin(), in->uses.end());
    }
    const SourceLoc& loc = o.loc;
    auto s = node(ir::NodeKind::map, loc);
    switch (o.kind) {
    case Object::Kind::sphere:
        put(*s, "type", word("sphere", loc));
        put(*s, "center", vec(o.a, loc));
        put(*s, "radius", num(o.number, loc));
        // POV-Ray 3.7 misses a sphere when the squared half-chord is at most 1e-10 (measured,
        // docs/povray-compat.md "Grazing rays miss spheres").
        put(*s, "graze_tolerance", num(1e-10, loc));
        break;
    case Object::Kind::plane: {
        put(*s, "type", word("plane", loc));
        const double len = o.a.length();
        put(*s, "normal", vec(o.a, loc));
        put(*s, "point", vec(len > 0.0 ? o.a / len * o.number : Vec3d(0.0), loc));
        break;
    }
    case Object::Kind::box:
        if (const auto flat = flat_box_rectangle(o.a, o.b); flat && shown_alone) {
            // POV-Ray renders a box flat in one axis as its rectangle (pov_flat_box.h).
            put(*s, "type", word("polygon", loc));
            auto vertices = node(ir::NodeKind::sequence, loc);
            for (const Vec3d& p : *flat) vertices->items.push_back(vec(p, loc));
            put(*s, "vertices", vertices);
            break;
        }
        // POV-Ray 3.7 manual §3.4.1.1: either pair of opposite corners, in any order.
        put(*s, "type", word("box", loc));
        put(*s, "corner1", vec(o.a, loc));
        put(*s, "corner2", vec(o.b, loc));
        break;
    case Object::Kind::cylinder:
        put(*s, "type", word("cylinder", loc));
        put(*s, "base", vec(o.a, loc));
        put(*s, "cap", vec(o.b, loc));
        put(*s, "radius", num(o.number, loc));
        if (o.open) put(*s, "open", word("true", loc));
        break;
    case Object::Kind::cone:
        put(*s, "type", word("cone", loc));
        put(*s, "base", vec(o.a, loc));
        put(*s, "base_radius", num(o.number, loc));
        put(*s, "cap", vec(o.b, loc));
        put(*s, "cap_radius", num(o.number2, loc));
        if (o.open) put(*s, "open", word("true", loc));
        break;
    case Object::Kind::disc:
        put(*s, "type", word("disc", loc));
        put(*s, "center", vec(o.a, loc));
        put(*s, "normal", vec(o.b, loc));
        put(*s, "radius", num(o.number, loc));
        if (o.number2 != 0.0) put(*s, "hole_radius", num(o.number2, loc));
        break;
    case Object::Kind::prism: {
        put(*s, "type", word("prism", loc));
        if (o.lathe_spline != LatheSpline::linear)
            put(*s, "spline", word(lathe_spline_name(o.lathe_spline), loc));
        if (o.conic) put(*s, "sweep", word("conic", loc));
        put(*s, "heights", pair(o.number, o.number2, loc));
        auto contours = node(ir::NodeKind::sequence, loc);
        for (const auto& contour : o.contours) {
            auto points = node(ir::NodeKind::sequence, loc);
            for (const auto& p : contour) points->items.push_back(pair(p[0], p[1], loc));
            contours->items.push_back(points);
        }
        put(*s, "contours", contours);
        break;
    }
    case Object::Kind::lathe: {
        put(*s, "type", word("lathe", loc));
        put(*s, "spline", word(lathe_spline_name(o.lathe_spline), loc));
        auto points = node(ir::NodeKind::sequence, loc);
        for (const auto& p : o.lathe_points) points->items.push_back(pair(p[0], p[1], loc));
        put(*s, "points", points);
        break;
    }
    case Object::Kind::superellipsoid: {
        put(*s, "type", word("superellipsoid", loc));
        put(*s, "exponents", pair(o.number, o.number2, loc));
        break;
    }
    case Object::Kind::torus:
        put(*s, "type", word("torus", loc));
        put(*s, "major_radius", num(o.number, loc));
        put(*s, "minor_radius", num(o.number2, loc));
        break;
    case Object::Kind::poly: {
        // An order-2 poly as glint's quadric with its A … J (the reader's inverse).
        const std::vector<double>& c = o.coefficients;
        const bool quadric = o.number == 2.0;
        put(*s, "type", word(quadric ? "quadric" : "poly", loc));
        if (!quadric) put(*s, "order", num(o.number, loc));
        auto list = node(ir::NodeKind::sequence, loc);
        const std::vector<double> abc = quadric ? std::vector<double>{c[0], c[4], c[7], c[1], c[2],
                                                                      c[5], c[3], c[6], c[8], c[9]}
                                                : c;
        for (const double v : abc) list->items.push_back(num(v, loc));
        put(*s, "coefficients", list);
        break;
    }
    case Object::Kind::text:
        put(*s, "type", word("text", loc));
        put(*s, "font", text(o.font, loc));
        put(*s, "string", text(o.text, loc));
        put(*s, "thickness", num(o.number, loc));
        put(*s, "offset", vec(o.a, loc));
        break;
    case Object::Kind::polygon: {
        // One outline: glint's polygon with its holes; several (islands, or separate
        // sub-polygons): one mesh of their triangles, as glint triangulates them.
        auto points = [&](const std::vector<Vec3d>& loop) {
            auto list = node(ir::NodeKind::sequence, loc);
            for (const Vec3d& p : loop) list->items.push_back(vec(p, loc));
            return list;
        };
        if (o.regions.size() == 1) {
            put(*s, "type", word("polygon", loc));
            put(*s, "vertices", points(o.regions[0].outline));
            if (!o.regions[0].holes.empty()) {
                auto holes = node(ir::NodeKind::sequence, loc);
                for (const auto& h : o.regions[0].holes) holes->items.push_back(points(h));
                put(*s, "holes", holes);
            }
            break;
        }
        put(*s, "type", word("mesh", loc));
        auto vertices = node(ir::NodeKind::sequence, loc);
        auto triangles = node(ir::NodeKind::sequence, loc);
        std::size_t base = 0;
        for (const PolygonRegion& r : o.regions) {
            const Triangulation tri =
                triangulate_polygon(r.outline, r.holes); // checked by the reader
            std::size_t count = r.outline.size();
            for (const Vec3d& p : r.outline) vertices->items.push_back(vec(p, loc));
            for (const auto& h : r.holes) {
                count += h.size();
                for (const Vec3d& p : h) vertices->items.push_back(vec(p, loc));
            }
            for (std::size_t i = 0; i + 2 < tri.indices.size(); i += 3) {
                auto t3 = node(ir::NodeKind::sequence, loc);
                for (int k = 0; k < 3; ++k)
                    t3->items.push_back(num(double(base + tri.indices[i + k]), loc));
                triangles->items.push_back(t3);
            }
            base += count;
        }
        put(*s, "vertices", vertices);
        put(*s, "triangles", triangles);
        break;
    }
    case Object::Kind::mesh: {
        put(*s, "type", word("mesh", loc));
        auto vertices = node(ir::NodeKind::sequence, loc);
        auto triangles = node(ir::NodeKind::sequence, loc);
        auto normals = node(ir::NodeKind::sequence, loc);
        auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
            auto t3 = node(ir::NodeKind::sequence, loc);
            for (std::size_t i : {a, b, c}) t3->items.push_back(num(double(i), loc));
            triangles->items.push_back(t3);
        };
        {
            bool smooth = false;
            for (const Triangle& tr : o.triangles) smooth |= tr.n.has_value();
            std::size_t i = 0;
            for (const Triangle& tr : o.triangles) {
                const Vec3d face = (tr.p[1] - tr.p[0]).cross(tr.p[2] - tr.p[0]);
                for (int k = 0; k < 3; ++k) {
                    vertices->items.push_back(vec(tr.p[k], loc));
                    if (smooth) {
                        Vec3d n = tr.n ? (*tr.n)[k] : face;
                        if (n.length() == 0.0) n = face.length() > 0.0 ? face : Vec3d(0, 1, 0);
                        normals->items.push_back(vec(n, loc));
                    }
                }
                tri(i, i + 1, i + 2);
                i += 3;
            }
        }
        put(*s, "vertices", vertices);
        put(*s, "triangles", triangles);
        if (!normals->items.empty()) put(*s, "normals", normals);
        // In CSG only (solid()): the mesh is a solid, its inside by POV-Ray's parity rule.
        if (o.inside_vector && !shown_alone) put(*s, "inside_vector", vec(*o.inside_vector, loc));
        break;
    }
    case Object::Kind::group:
    case Object::Kind::csg:
        break;
    }
    if (with_material) put(*s, "material", text(material(t, in, loc), loc));
    if (o.transform != Mat4d()) put(*s, "transform", transform(o.transform, loc));
    return s;
}

// A csg node (docs/scene-format.md "csg"), or a leaf solid of one; nothing for what glint cannot
// place in a csg (reported) or what is empty. POV-Ray's texture inheritance: a child without a
// texture (or interior) takes its parent's. `with_material`: false below clipped_by, whose
// solids are never shown.
ir::NodePtr IrBuilder::solid(const Object& o, const Texture* inherited,
                             const std::optional<Interior>& interior,
                             const Texture& default_texture, bool with_material, bool top) {
    m_extra.insert(m_extra.end(), o.uses.begin(), o.uses.end());
    const DoubleIlluminate both_sides(m_double_illuminate, o.double_illuminate);
    const Texture* tex = o.texture ? &*o.texture : inherited;
    const std::optional<Interior> in = o.interior ? o.interior : interior;
    const SourceLoc& loc = o.loc;
    ir::NodePtr child;
    if (o.kind == Object::Kind::mesh && !o.inside_vector) {
        // Without inside_vector POV-Ray 3.7 warns "Patch objects not allowed in intersection"
        // and renders a difference with such a mesh as the intersection (measured): not the
        // solid glint's mesh leaf is.
        unsupported("mesh without inside_vector inside CSG", loc);
        return nullptr;
    }
    if (o.kind == Object::Kind::mesh &&
        std::any_of(o.triangles.begin(), o.triangles.end(),
                    [](const Triangle& t) { return t.n.has_value(); })) {
        // glint's csg hit has the triangle's own normal only (validate.cpp, check_mesh_solid).
        unsupported("smooth_triangle inside CSG", loc);
        return nullptr;
    }
    if (o.kind == Object::Kind::mesh) {
        // POV-Ray renders an open mesh in CSG by its parity rule too, but its inside then
        // depends on the line; glint's mesh solid is closed (glint/geometry/mesh_solid.h).
        std::vector<Vec3d> corners;
        std::vector<std::uint32_t> indices;
        for (const Triangle& t : o.triangles)
            for (int k = 0; k < 3; ++k) {
                indices.push_back(static_cast<std::uint32_t>(corners.size()));
                corners.push_back(t.p[k]);
            }
        if (find_open_edge(corners, indices)) {
            unsupported("open mesh inside CSG", loc);
            return nullptr;
        }
    }
    if (o.kind == Object::Kind::polygon) {
        // A polygon is no solid; what POV-Ray's CSG makes of its inside is not measured.
        unsupported("polygon inside CSG", loc);
        return nullptr;
    }
    if (o.kind != Object::Kind::group && o.kind != Object::Kind::csg) {
        child = leaf(o, tex, in, default_texture, with_material);
        if (!o.inverse && o.clip.empty() && o.bound.empty()) return child;
    }
    auto s = node(ir::NodeKind::map, loc);
    put(*s, "type", word("csg", loc));
    const char* op = "union";
    if (o.kind == Object::Kind::csg)
        op = o.csg == Object::Csg::intersection ? "intersection"
             : o.csg == Object::Csg::difference ? "difference"
                                                : "merge";
    put(*s, "operation", word(op, loc));
    auto children = node(ir::NodeKind::sequence, loc);
    if (child) {
        children->items.push_back(child);
    } else {
        for (std::size_t i = 0; i < o.children.size(); ++i) {
            // glint sees a csg as one object: its parts cannot hide from rays on their own.
            if (o.children[i]->visibility != k_seen_by_all)
                unsupported("no_image, no_reflection or no_shadow inside CSG", o.children[i]->loc);
            // Nothing of a child shows in a union or merge: leaving it out changes nothing (an
            // intersection or difference keeps it, and glint reports what it cannot build).
            const bool joins = o.kind == Object::Kind::group || o.csg == Object::Csg::merge;
            if (joins && left_out(*o.children[i])) continue;
            auto c = solid(*o.children[i], tex, in, default_texture, with_material);
            // A difference without its first child is nothing at all.
            if (!c && i == 0 && o.kind == Object::Kind::csg && o.csg == Object::Csg::difference)
                return nullptr;
            if (c) children->items.push_back(c);
        }
    }
    if (children->items.empty()) return nullptr;
    put(*s, "children", children);
    if (o.inverse) put(*s, "inverse", word("true", loc));
    // glint keeps POV-Ray's rule for a bound (csg.h) on a top-level object only; below a csg
    // the bound is read as a clip, which agrees wherever the surface lies inside the bound
    // (docs/povray-compat.md).
    auto solids = [&](const std::vector<std::shared_ptr<const Object>>& list, const char* key) {
        auto seq = node(ir::NodeKind::sequence, loc);
        for (const auto& c : list)
            if (auto n = solid(*c, tex, in, default_texture, false)) seq->items.push_back(n);
        if (!seq->items.empty()) put(*s, key, seq);
    };
    std::vector<std::shared_ptr<const Object>> clip = o.clip;
    if (!top) clip.insert(clip.end(), o.bound.begin(), o.bound.end());
    solids(clip, "clipped_by");
    if (top) solids(o.bound, "bounded_by");
    return s;
}

ir::NodePtr IrBuilder::run(const std::string& path) {
    const SourceLoc top{path, 1, 1};
    auto doc = node(ir::NodeKind::map, top);
    put(*doc, "glint", num(1, top));
    auto image = node(ir::NodeKind::map, top);
    auto resolution = node(ir::NodeKind::sequence, top);
    resolution->items.push_back(num(m_options.width, top));
    resolution->items.push_back(num(m_options.height, top));
    put(*image, "resolution", resolution);
    put(*doc, "image", image);

    const Camera cam = m_scene.camera.value_or(Camera{});
    const SourceLoc cl = m_scene.camera ? cam.loc : top;
    auto c = node(ir::NodeKind::map, cl);
    put(*c, "type",
        word(!cam.angular.empty() ? cam.angular
             : cam.cylinder       ? "cylinder"
             : cam.orthographic   ? "orthographic"
                                  : "perspective",
             cl));
    if (cam.cylinder) {
        put(*c, "cylinder", num(cam.cylinder, cl));
        put(*c, "angle", num(cam.cylinder_angle, cl));
    }
    if (!cam.angular.empty() && cam.angular != "panoramic") {
        // POV-Ray's defaults (measured; glint/render/camera_angular.h).
        const bool spherical = cam.angular == "spherical";
        const double angle = cam.angular_angle.value_or(spherical ? 360.0 : 90.0);
        put(*c, "angle", num(angle, cl));
        if (spherical) put(*c, "vertical_angle", num(cam.vertical_angle.value_or(angle / 2.0), cl));
    }
    put(*c, "position", vec(cam.location, cl));
    put(*c, "direction", vec(cam.direction, cl));
    put(*c, "right", vec(cam.right, cl));
    put(*c, "up", vec(cam.up, cl));
    put(*doc, "camera", c);

    put(*doc, "background", rgb(m_scene.background, top));
    if (!m_scene.sky.empty()) put(*doc, "sky", sky());
    if (m_scene.fog) {
        const Fog& f = *m_scene.fog;
        auto fog = node(ir::NodeKind::map, f.loc);
        put(*fog, "type", word(f.type == 2 ? "ground" : "constant", f.loc));
        put(*fog, "distance", num(f.distance, f.loc));
        put(*fog, "color", rgb(f.color, f.loc));
        put(*fog, "filter", num(f.color.c[3], f.loc));
        put(*fog, "transmit", num(f.color.c[4], f.loc));
        if (f.type == 2) {
            put(*fog, "offset", num(f.offset, f.loc));
            put(*fog, "altitude", num(f.altitude, f.loc));
            put(*fog, "up", vec(f.up, f.loc));
        }
        put(*doc, "fog", fog);
    }
    auto integ = node(ir::NodeKind::map, top);
    put(*integ, "type", word("whitted", top));
    // POV-Ray counts the camera ray as level 1 (povray-3.7.md §4.5).
    put(*integ, "max_depth", num(m_scene.max_trace_level - 1, top));
    put(*integ, "adc_bailout", num(m_scene.adc_bailout, top));
    put(*integ, "ambient", rgb(m_scene.ambient_light, top));
    put(*doc, "integrator", integ);

    m_materials = node(ir::NodeKind::map, top);
    auto shapes = node(ir::NodeKind::sequence, top);
    for (const PovScene::Placed& p : m_scene.objects)
        flatten(*p.object, nullptr, std::nullopt, p.default_texture, *shapes);

    auto lights = node(ir::NodeKind::sequence, top);
    for (const Light& l : m_scene.lights) {
        const SourceLoc& loc = l.loc;
        auto n = node(ir::NodeKind::map, loc);
        const bool fade = l.fade_power > 0.0 && std::abs(l.fade_distance) > 1e-10;
        if (l.kind == Light::Kind::parallel) {
            // POV-Ray's parallel light stops shadow rays at the plane through its position;
            // glint's directional light does not (docs/povray-import.md).
            put(*n, "type", word("directional", loc));
            put(*n, "direction", vec(l.point_at - l.position, loc));
            put(*n, "intensity", rgb(l.color, loc));
            if (fade) unsupported("fade on a parallel light", loc);
        } else if (l.kind == Light::Kind::spot) {
            put(*n, "type", word("spot", loc));
            put(*n, "position", vec(l.position, loc));
            put(*n, "point_at", vec(l.point_at, loc));
            put(*n, "intensity", rgb(l.color, loc));
            put(*n, "radius", num(l.radius, loc));
            put(*n, "falloff", num(std::max(l.radius, l.falloff), loc));
            put(*n, "tightness", num(l.tightness, loc));
            if (fade) {
                put(*n, "fade", word("true", loc));
                put(*n, "fade_distance", num(l.fade_distance, loc));
                put(*n, "fade_power", num(l.fade_power, loc));
            }
        } else {
            put(*n, "type", word("point", loc));
            put(*n, "position", vec(l.position, loc));
            put(*n, "intensity", rgb(l.color, loc));
            if (fade) {
                put(*n, "falloff", word("pov", loc));
                put(*n, "fade_distance", num(l.fade_distance, loc));
                put(*n, "fade_power", num(l.fade_power, loc));
            }
        }
        if (l.shadowless) put(*n, "shadowless", word("true", loc));
        // glint's fog does not dim the light on its way to a surface: with fog, such a light
        // would arrive too bright (interior/media/hollow1.pov's light of 40000 came out as is).
        if (l.media_attenuation && m_scene.fog)
            unsupported("light_source media_attenuation with fog", *l.media_attenuation);
        lights->items.push_back(n);
    }
    if (!m_materials->entries.empty()) put(*doc, "materials", m_materials);
    put(*doc, "shapes", shapes);
    put(*doc, "lights", lights);

    // Gamma (povray-3.7.md §5): both renderers compute on the numbers as written; POV-Ray's
    // `assumed_gamma G` then writes v^G to linear files, and a scene with neither `#version 3.7`
    // nor `assumed_gamma` writes sRGB-decoded values. The image's working space says so.
    if (m_scene.assumed_gamma && std::abs(*m_scene.assumed_gamma - 1.0) > 1e-9) {
        auto g = node(ir::NodeKind::map, top);
        put(*g, "gamma", num(*m_scene.assumed_gamma, top));
        put(*image, "working_space", g);
    } else if (!m_scene.assumed_gamma && m_scene.version < 3.7) {
        put(*image, "working_space", word("srgb", top));
    }
    return doc;
}

} // namespace

bool is_pov_file(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return ext == ".pov";
}

ir::NodePtr load_pov_file(const std::string& path, const PovOptions& options, Logger* log,
                          bool* animated, std::vector<std::string>* files) {
    pov::Reader reader(options, log);
    PovScene scene = reader.read(path);
    if (files)
        for (const std::string& f : reader.files()) {
            std::error_code ec;
            files->push_back(std::filesystem::weakly_canonical(f, ec).string());
        }
    IrBuilder builder(scene, options, log);
    ir::NodePtr doc = builder.run(path);
    if (animated) *animated = scene.uses_clock;
    // Every unsupported feature once, in order of first use, with how often it is used.
    std::vector<PovScene::Feature> features = scene.unsupported;
    for (const Use& u : builder.found()) {
        auto it = std::find_if(features.begin(), features.end(),
                               [&](const PovScene::Feature& f) { return f.name == u.feature; });
        if (it == features.end()) {
            features.push_back({u.feature, u.loc, 1, u.order});
        } else {
            ++it->count;
            if (u.order < it->order) {
                it->order = u.order;
                it->first = u.loc;
            }
        }
    }
    std::stable_sort(
        features.begin(), features.end(),
        [](const PovScene::Feature& a, const PovScene::Feature& b) { return a.order < b.order; });
    if (features.empty()) return doc;
    auto describe = [](const PovScene::Feature& f) {
        return "unsupported POV-Ray feature '" + f.name + "' (" + std::to_string(f.count) +
               (f.count == 1 ? " use" : " uses") + ", first here)";
    };
    if (options.lenient) {
        if (log)
            for (const PovScene::Feature& f : features)
                log->warn(f.first.to_string() + ": " + describe(f) + ": left out (--lenient)");
        return doc;
    }
    std::vector<Diagnostic> list;
    for (const PovScene::Feature& f : features) list.push_back({f.first, describe(f)});
    list.push_back(
        {SourceLoc{path, 0, 0}, std::to_string(features.size()) + " unsupported feature" +
                                    (features.size() == 1 ? "" : "s") +
                                    " (--lenient renders without them, with a warning for each)"});
    throw Error(ErrorKind::scene, std::move(list));
}

} // namespace glint
