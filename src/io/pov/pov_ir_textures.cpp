// Pigments, finishes, interiors and materials of the SDL scene as glint's IR (pov_ir_builder.h).
#include "pov_default_maps.h"
#include "pov_ir_builder.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace glint::pov {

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
        if (p.pattern == "spiral1" || p.pattern == "spiral2") put(*t, "arms", num(p.arms, loc));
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

namespace {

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

} // namespace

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

// A texture_map as the povray material's texture_pattern (the pattern with its modifiers; its
// colour map is unused) and texture_map (the entries as povray_layer textures, each a whole
// texture). The reflection exponent is the material's, so the entries must share it.
void IrBuilder::texture_map(ir::Node& m, const TextureMap& map, const SourceLoc& loc) {
    put(m, "texture_pattern", pigment(map.pattern, loc));
    auto list = node(ir::NodeKind::sequence, loc);
    const double exponent = map.entries.front().second.finish.reflection_exponent;
    for (const auto& [value, entry] : map.entries) {
        auto l = node(ir::NodeKind::map, loc);
        put(*l, "type", word("povray_layer", loc));
        surface(*l, entry, loc, false);
        if (entry.finish.reflection_exponent != exponent)
            unsupported("reflection_exponent differing between texture_map entries", loc);
        auto item = node(ir::NodeKind::sequence, loc);
        item->items.push_back(num(value, loc));
        item->items.push_back(l);
        list->items.push_back(item);
    }
    put(m, "texture_map", list);
    put(m, "reflection_exponent", num(exponent, loc));
}

std::string IrBuilder::material(const Texture& t, const std::optional<Interior>& in,
                                const SourceLoc& loc) {
    auto m = node(ir::NodeKind::map, loc);
    put(*m, "type", word("povray", loc));
    if (t.map || std::any_of(t.layers.begin(), t.layers.end(),
                             [](const Texture& l) { return l.map != nullptr; })) {
        if (!t.layers.empty()) unsupported("a texture_map in a layered texture", loc);
        if (t.map) texture_map(*m, *t.map, loc);
    } else {
        surface(*m, t, loc, true);
    }
    if (!t.map && !t.layers.empty()) {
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

} // namespace glint::pov
