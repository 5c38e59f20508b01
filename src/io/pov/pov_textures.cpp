// Textures: pigment, finish, interior, texture and material blocks (the reference manual's
// "Textures", "Interior" and "Material" sections), parsed into the structures of pov_value.h. A
// pattern glint cannot express is recorded with unsupported() and the rest of its block skipped.
#include "pov_map_order.h"
#include "pov_reader.h"

#include <map>
#include <set>

namespace glint::pov {

namespace {

// Pigment patterns and modifiers other than a plain colour and checker.
const std::set<std::string> k_unsupported_patterns = {"aoi",
                                                      "average",
                                                      "cells",
                                                      "cubic",
                                                      "density_file",
                                                      "facets",
                                                      "function",
                                                      "image_pattern",
                                                      "julia",
                                                      "magnet",
                                                      "mandel",
                                                      "object",
                                                      "pavement",
                                                      "quilted",
                                                      "slope",
                                                      "square",
                                                      "tiling",
                                                      "triangular",

                                                      "pigment_pattern",
                                                      "uv_mapping"};

// SDL pattern keyword -> glint texture plugin (docs/povray-import.md "Patterns").
const std::map<std::string, std::string> k_patterns = {
    {"gradient", "gradient"},   {"marble", "marble"},
    {"wood", "wood"},           {"onion", "onion"},
    {"leopard", "leopard"},     {"radial", "radial"},
    {"bozo", "bozo"},           {"spotted", "bozo"},
    {"bumps", "bozo"},          {"granite", "granite"},
    {"spiral1", "spiral1"},     {"planar", "planar"},
    {"spherical", "spherical"}, {"cylindrical", "cylindrical"},
    {"boxed", "boxed"},         {"agate", "agate"},
    {"wrinkles", "wrinkles"},   {"crackle", "crackle"},
    {"ripples", "ripples"},     {"waves", "waves"},
    {"dents", "dents"},         {"spiral2", "spiral2"}};

// Normal patterns with a perturbation of their own (§3.4.6.2: "specialized normals"), each its
// own plugin.
const std::set<std::string> k_normal_patterns = {"bumps", "dents", "wrinkles", "ripples", "waves"};

} // namespace

void apply_transform(Texture& t, const Mat4d& m) {
    t.pigment.transform = t.pigment.transform * m;
    if (t.normal) t.normal->transform = t.normal->transform * m;
    for (Texture& layer : t.layers) apply_transform(layer, m);
    if (t.map) {
        // A texture_map moves with its entries (copied: a declared texture may share it).
        auto moved = std::make_shared<TextureMap>(*t.map);
        moved->pattern.transform = moved->pattern.transform * m;
        for (auto& entry : moved->entries) apply_transform(entry.second, m);
        t.map = std::move(moved);
    }
}

void add_layer(Texture& below, Texture top) {
    std::vector<Texture> above = std::move(top.layers);
    top.layers.clear();
    below.uses.insert(below.uses.end(), top.uses.begin(), top.uses.end());
    top.uses.clear();
    below.layers.push_back(std::move(top));
    for (Texture& layer : above) below.layers.push_back(std::move(layer));
}

Pigment Reader::normal_block(const Pigment& base) {
    const Nesting guard(*this, peek().loc);
    expect("{", "after normal");
    Pigment p = base;
    p.is_normal = true;
    p.given = true;
    begin_item();
    pigment_body(p, "}");
    Uses mine = end_item();
    p.uses.insert(p.uses.end(), mine.begin(), mine.end());
    return p;
}

Material Reader::material_block(const Material& base) {
    expect("{", "after material");
    Material m = base;
    bool written = false; // a texture block was written in this material
    for (;;) {
        const Token k = next();
        if (k.is("}")) break;
        if (k.is_word("texture")) {
            // A second texture written here is a layer on the first (reference manual "Layered
            // Textures").
            if (written)
                add_layer(*m.texture, texture_block(m_default_texture));
            else
                m.texture = texture_block(m.texture.value_or(m_default_texture));
            written = true;
        } else if (k.is_word("interior")) {
            m.interior = interior_block(m.interior.value_or(Interior{}));
        } else if (Mat4d mm; transform_modifier(k, mm)) {
            if (m.texture) apply_transform(*m.texture, mm);
        } else if (Symbol* s = k.kind == TokenKind::identifier ? find(k.text) : nullptr) {
            const Value v = postfix(s->value);
            auto q = std::get_if<std::shared_ptr<const Material>>(&v);
            if (!q) fail(k.loc, "'" + k.text + "' is " + type_name(v) + ", not a material");
            m = **q;
        } else {
            fail(k.loc, "expected texture, interior or '}' in material, got " + k.describe());
        }
    }
    return m;
}

Pigment Reader::pigment_block(const Pigment& base) {
    const Nesting guard(*this, peek().loc);
    expect("{", "after pigment");
    Pigment p = base;
    p.given = true;
    begin_item();
    pigment_body(p);
    Uses mine = end_item();
    p.uses.insert(p.uses.end(), mine.begin(), mine.end());
    return p;
}

void Reader::skip_past(const char* close, const Token& from) {
    int depth = 0;
    for (;;) {
        const Token t = next();
        if (t.kind == TokenKind::end)
            fail(from.loc,
                 "the block of '" + from.text + "' is not closed (expected '" + close + "')");
        if (depth == 0 && t.is(close)) return;
        if (t.is("{") || t.is("[")) ++depth;
        if (t.is("}") || t.is("]")) --depth;
    }
}

std::vector<MapEntry> Reader::map_block(const Token& keyword, bool pigments, bool weights) {
    const Nesting guard(*this, keyword.loc);
    expect("{", pigments ? "after pigment_map" : "after color_map");
    std::vector<MapEntry> map;
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (t.kind == TokenKind::end) fail(keyword.loc, "the map is not closed (expected '}')");
        if (Symbol* s = t.kind == TokenKind::identifier ? find(t.text) : nullptr) {
            // A declared map (kept as a pigment marked is_map, see any_value).
            auto q = std::get_if<std::shared_ptr<const Pigment>>(&s->value);
            if (!q || !(*q)->is_map)
                fail(t.loc, "'" + t.text + "' is " + type_name(s->value) + ", not a " +
                                (pigments ? "pigment_map" : "color_map"));
            map = (*q)->map;
            continue;
        }
        if (!t.is("[")) fail(t.loc, "expected '[' to open a map entry or '}', got " + t.describe());
        MapEntry e;
        e.value = weights && (!starts_value(peek()) || peek().is("<")) ? 1.0 : number();
        optional_comma();
        if (!pigments && peek().kind == TokenKind::number) {
            // [v1, v2 color c1 color c2], the obsolete two-value form (§3.4.6.1.2), is the two
            // entries [v1 c1] [v2 c2]; [v g] with a plain number is a grey.
            const double second = number();
            if (peek().is("]")) {
                next();
                e.color = as_color(second);
                map.push_back(std::move(e));
                continue;
            }
            e.color = color();
            MapEntry e2;
            e2.value = second;
            e2.color = color();
            expect("]", "to close the color_map entry");
            map.push_back(std::move(e));
            map.push_back(std::move(e2));
            continue;
        }
        if (pigments) {
            Pigment inner;
            inner.given = true;
            pigment_body(inner, "]");
            e.pigment = std::make_shared<const Pigment>(std::move(inner));
        } else {
            e.color = color();
            expect("]", "to close the color_map entry");
        }
        map.push_back(std::move(e));
    }
    if (map.empty()) fail(keyword.loc, "empty map (expected 2 to 256 entries)");
    if (map.size() > 256) fail(keyword.loc, "more than 256 map entries");
    // Entries out of order: what POV-Ray's lookup makes of them (pov_map_order.h).
    if (!pigments) return color_map_in_order(map);
    return map;
}

void Reader::pigment_body(Pigment& p, const char* close, const ItemHook& item) {
    bool transformed = false; // a transform read: a later warp { turbulence } is not classic
    for (;;) {
        const Token& k = peek();
        if (k.is(close)) {
            next();
            return;
        }
        if (k.kind == TokenKind::end)
            fail(k.loc, std::string("pigment is not closed (expected '") + close + "')");
        if (item && item(k)) continue;
        const std::string w = k.kind == TokenKind::identifier ? k.text : "";
        if (Mat4d m; !w.empty() && w != "color" && w != "colour" && [&] {
                const Token t = next();
                if (transform_modifier(t, m)) return true;
                push_back(t);
                return false;
            }()) {
            p.transform = p.transform * m;
            transformed = true;
            continue;
        }
        if (Symbol* s = w.empty() ? nullptr : find(w)) {
            const bool pigment_id =
                std::holds_alternative<std::shared_ptr<const Pigment>>(s->value);
            if (pigment_id || std::holds_alternative<std::shared_ptr<Array>>(s->value)) {
                const SourceLoc at = k.loc; // k is the next token once this one is read
                next();
                const Value v = postfix(s->value);
                if (auto q = std::get_if<std::shared_ptr<const Pigment>>(&v)) {
                    if ((*q)->is_normal != p.is_normal)
                        fail(at, "'" + w + "' is a " + ((*q)->is_normal ? "normal" : "pigment") +
                                     ", not a " + (p.is_normal ? "normal" : "pigment"));
                    Mat4d keep = p.transform;
                    p = **q;
                    p.transform = p.transform * keep;
                    p.given = true;
                } else if (std::holds_alternative<Vector>(v) || std::holds_alternative<double>(v)) {
                    p.kind = Pigment::Kind::color;
                    p.color = as_color(v);
                } else {
                    fail(k.loc, "expected a pigment or colour, got " + type_name(v));
                }
                continue;
            }
        }
        if (p.is_normal) {
            // The parts only a normal has (§3.4.6.2): the five specialised patterns, the
            // Amount after the pattern, bump_size, accuracy; slope_map, normal_map, block
            // patterns with normal lists and bump_map are reported.
            if (k_normal_patterns.count(w) || k_patterns.count(w)) {
                next();
                p.kind = Pigment::Kind::pattern;
                p.pattern = k_normal_patterns.count(w) ? w : k_patterns.at(w);
                if (w == "gradient") p.direction = vec3();
                if (w == "spiral1" || w == "spiral2") p.arms = number();
                optional_comma();
                if (starts_value(peek())) p.amount = number();
                continue;
            }
            if (w == "bump_size" || w == "accuracy") {
                next();
                (w == "bump_size" ? p.amount : p.accuracy) = number();
                continue;
            }
            if (w == "no_bump_scale") {
                const Token t = next();
                if (optional_number(1.0) != 0.0) unsupported(t, "normal no_bump_scale");
                continue;
            }
            if (w == "slope_map" || w == "normal_map" || w == "checker" || w == "hexagon" ||
                w == "brick" || w == "bump_map" || w == "color_map" || w == "colour_map" ||
                w == "pigment_map" || w == "image_map" || k_unsupported_patterns.count(w)) {
                const Token t = next();
                unsupported(t, w == "slope_map" || w == "normal_map" || w == "bump_map"
                                   ? "normal " + w
                                   : "normal pattern " + w);
                skip_past(close, t);
                return;
            }
        }
        if (w == "checker" || w == "hexagon" || w == "brick") {
            const Token c = next();
            p.kind = w == "checker"   ? Pigment::Kind::checker
                     : w == "hexagon" ? Pigment::Kind::hexagon
                                      : Pigment::Kind::brick;
            if (w == "brick") { // POV-Ray's brick defaults: grey mortar, red brick (§3.4.7.1.4)
                p.color1 = Vector{{0.5, 0.5, 0.5, 0.0, 0.0}, 5, true};
                p.color2 = Vector{{0.6, 0.15, 0.15, 0.0, 0.0}, 5, true};
            } else if (w == "hexagon") { // blue, green, red (§3.4.7.2.4)
                p.color1 = Vector{{0.0, 0.0, 1.0, 0.0, 0.0}, 5, true};
                p.color2 = Vector{{0.0, 1.0, 0.0, 0.0, 0.0}, 5, true};
                p.color3 = Vector{{1.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
            }
            Vector* colours[3] = {&p.color1, &p.color2, &p.color3};
            const int count = w == "hexagon" ? 3 : 2;
            for (int i = 0; i < count; ++i) {
                if (i) optional_comma();
                const Token& n = peek();
                if (n.is_word("pigment")) {
                    next();
                    Pigment inner = pigment_block(Pigment{});
                    if (inner.kind == Pigment::Kind::color && inner.uses.empty())
                        *colours[i] = inner.color;
                    else
                        p.slots[i] = std::make_shared<const Pigment>(std::move(inner));
                    continue;
                }
                if (n.is(close) || (n.kind == TokenKind::identifier && !starts_value(n) &&
                                    !find(n.text) && n.text != "color" && n.text != "colour" &&
                                    n.text.rfind("rgb", 0) != 0 && n.text.rfind("srgb", 0) != 0 &&
                                    n.text != "red" && n.text != "green" && n.text != "blue"))
                    break;
                *colours[i] = color();
            }
            (void)c;
            continue;
        }
        if (w == "average" && !p.is_normal) {
            // Not a pattern: the weighted mean of the pigment_map's entries (§3.4.7.4.1).
            next();
            p.kind = Pigment::Kind::pattern;
            p.pattern = "average";
            p.keyword = w;
            continue;
        }
        if (auto pat = k_patterns.find(w); pat != k_patterns.end()) {
            next();
            p.kind = Pigment::Kind::pattern;
            p.pattern = pat->second;
            p.keyword = w;
            if (w == "gradient") p.direction = vec3();
            if (w == "spiral1" || w == "spiral2") p.arms = number();
            continue;
        }
        if (w == "color_map" || w == "colour_map" || w == "pigment_map") {
            const Token t = next();
            const bool average = p.pattern == "average";
            p.map = map_block(t, w == "pigment_map", average);
            p.map_given = true;
            if (average) {
                double total = 0.0;
                bool negative = false;
                for (const MapEntry& e : p.map) {
                    total += e.value;
                    negative = negative || e.value < 0.0;
                }
                // glint's map values are in [0, 1]: positive weights are scaled into it
                // (pov_ir_textures.cpp), others have no form there.
                if (negative || total <= 0.0)
                    unsupported(t, "pigment average with a negative or zero weight total");
            }
            continue;
        }
        if (w == "agate_turb") {
            const Token t = next();
            // POV-Ray 3.7: "Keyword 'agate_turb' cannot be used with non-agate."
            if (p.pattern != "agate")
                fail(t.loc, "agate_turb cannot be used with a non-agate pattern (expected agate "
                            "before it)");
            p.agate_turb = number();
            continue;
        }
        if ((w == "form" || w == "metric" || w == "offset" || w == "solid") &&
            p.pattern == "crackle") {
            // crackle's modifiers (§3.4.7.2.3); POV-Ray reads them only after crackle.
            next();
            if (w == "form")
                p.crackle_form = vec3();
            else if (w == "metric")
                p.metric = number();
            else if (w == "offset")
                p.offset = number();
            else
                p.solid = true;
            continue;
        }
        if (w == "turbulence") {
            next();
            p.turbulence = vec3();
            continue;
        }
        if (w == "octaves" || w == "omega" || w == "lambda" || w == "frequency" || w == "phase") {
            next();
            const double v = number();
            if (w == "octaves")
                p.octaves = static_cast<int>(v); // truncated, as the manual says
            else if (w == "omega")
                p.omega = v;
            else if (w == "lambda")
                p.lambda = v;
            else if (w == "frequency")
                p.frequency = v;
            else
                p.phase = v;
            continue;
        }
        if (w == "ramp_wave" || w == "triangle_wave" || w == "sine_wave" || w == "scallop_wave" ||
            w == "cubic_wave" || w == "poly_wave") {
            next();
            p.wave = w.substr(0, w.size() - 5);
            if (w == "poly_wave") p.exponent = optional_number(1.0);
            continue;
        }
        if (w == "noise_generator") {
            // glint has one noise (docs/povray-compat.md "Patterns"); every generator maps to it.
            next();
            (void)number();
            continue;
        }
        if (w == "brick_size" || w == "mortar") {
            next();
            if (w == "brick_size")
                p.brick_size = vec3();
            else
                p.mortar = number();
            continue;
        }
        if (w == "warp") {
            const Token t = next();
            warp_block(t, p, !transformed && p.turbulence == Vec3d(0, 0, 0) && p.warps.empty());
            continue;
        }
        if (w == "image_map") {
            const Token t = next();
            if (!image_map_block(t, p)) {
                skip_past(close, t);
                return;
            }
            continue;
        }
        if (k_unsupported_patterns.count(w) || w == "quick_color" || w == "quick_colour") {
            const Token t = next();
            if (w == "quick_color" || w == "quick_colour") {
                (void)color();
                continue;
            }
            unsupported(t, "pigment pattern " + w);
            // The rest of the pigment means nothing without its pattern: skip to its end.
            skip_past(close, t);
            return;
        }
        if (p.is_normal)
            fail(k.loc,
                 "expected a normal pattern or modifier or '}' in normal, got " + k.describe());
        p.kind = Pigment::Kind::color;
        p.color = color();
    }
}

Finish Reader::finish_block(const Finish& base) {
    expect("{", "after finish");
    Finish f = base;
    begin_item();
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (t.kind != TokenKind::identifier)
            fail(t.loc, "expected a finish item or '}', got " + t.describe());
        const std::string& w = t.text;
        if (Symbol* s = find(w)) {
            const Value v = postfix(s->value);
            auto q = std::get_if<std::shared_ptr<const Finish>>(&v);
            if (!q) fail(t.loc, "'" + w + "' is " + type_name(v) + ", not a finish");
            f = **q;
        } else if (w == "ambient") {
            f.ambient = color();
        } else if (w == "emission") {
            f.emission = color();
        } else if (w == "diffuse") {
            if (peek().is_word("albedo")) {
                unsupported(next(), "diffuse albedo");
            }
            f.diffuse = number();
            if (peek().is(",")) {
                next();
                (void)number();
                unsupported(t, "diffuse backside");
            }
        } else if (w == "brilliance") {
            f.brilliance = number();
        } else if (w == "phong") {
            if (peek().is_word("albedo")) unsupported(next(), "phong albedo");
            f.phong = number();
        } else if (w == "phong_size") {
            f.phong_size = number();
        } else if (w == "specular") {
            if (peek().is_word("albedo")) unsupported(next(), "specular albedo");
            f.specular = number();
        } else if (w == "roughness") {
            f.roughness = number();
        } else if (w == "metallic") {
            f.metallic = optional_number(1.0);
        } else if (w == "reflection") {
            if (peek().is("{")) {
                next();
                // reflection { [min,] max [fresnel] [falloff F] [exponent E] [metallic M] }
                const Vector first = color();
                f.reflection = first;
                f.reflection_min.reset();
                auto keyword = [](const Token& k) {
                    return k.is_word("fresnel") || k.is_word("falloff") || k.is_word("exponent") ||
                           k.is_word("metallic");
                };
                if (peek().is(",")) next();
                if (!peek().is("}") && !keyword(peek())) {
                    f.reflection_min = first;
                    f.reflection = color();
                }
                for (;;) {
                    const Token r = next();
                    if (r.is("}")) break;
                    if (r.is_word("fresnel"))
                        f.fresnel = optional_number(1.0) != 0.0;
                    else if (r.is_word("falloff"))
                        f.reflection_falloff = number();
                    else if (r.is_word("exponent"))
                        f.reflection_exponent = number();
                    else if (r.is_word("metallic"))
                        f.reflection_metallic = optional_number(1.0);
                    else
                        fail(r.loc, "expected fresnel, falloff, exponent, metallic or '}' in "
                                    "reflection, got " +
                                        r.describe());
                }
            } else {
                // The old form: reflection C is min = max = C.
                f.reflection = color();
                f.reflection_min.reset();
            }
        } else if (w == "reflection_exponent") {
            f.reflection_exponent = number();
        } else if (w == "conserve_energy") {
            f.conserve_energy = optional_number(1.0) != 0.0;
        } else if (w == "ior") {
            f.ior = number();
        } else if (w == "refraction") {
            if (number() != 0.0) unsupported(t, "finish refraction (POV-Ray 3.1 syntax)");
        } else if (w == "crand" || w == "irid" || w == "subsurface" || w == "caustics" ||
                   w == "fade_distance" || w == "fade_power") {
            unsupported(t, "finish " + w);
            if (peek().is("{"))
                skip_block(t);
            else
                (void)number();
        } else {
            fail(t.loc, "expected a finish item or '}', got " + t.describe());
        }
    }
    Uses mine = end_item();
    f.uses.insert(f.uses.end(), mine.begin(), mine.end());
    return f;
}

Interior Reader::interior_block(const Interior& base) {
    expect("{", "after interior");
    Interior in = base;
    begin_item();
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (t.kind != TokenKind::identifier)
            fail(t.loc, "expected an interior item or '}', got " + t.describe());
        const std::string& w = t.text;
        if (Symbol* s = find(w)) {
            const Value v = postfix(s->value);
            auto q = std::get_if<std::shared_ptr<const Interior>>(&v);
            if (!q) fail(t.loc, "'" + w + "' is " + type_name(v) + ", not an interior");
            in = **q;
        } else if (w == "ior") {
            in.ior = number();
        } else if (w == "fade_distance") {
            in.fade_distance = number();
        } else if (w == "fade_power") {
            in.fade_power = number();
        } else if (w == "fade_color" || w == "fade_colour") {
            in.fade_color = color();
        } else if (w == "caustics") {
            if (number() != 0.0) unsupported(t, "interior caustics");
        } else if (w == "dispersion") {
            if (number() != 1.0) unsupported(t, "interior dispersion");
        } else if (w == "dispersion_samples") {
            (void)number();
        } else if (w == "media") {
            unsupported(t, "media");
            skip_block(t);
        } else {
            fail(t.loc, "expected an interior item or '}', got " + t.describe());
        }
    }
    Uses mine = end_item();
    in.uses.insert(in.uses.end(), mine.begin(), mine.end());
    return in;
}

Texture Reader::texture_block(const Texture& base) {
    expect("{", "after texture");
    Texture tx = base;
    begin_item();
    texture_body(tx, "}");
    Uses mine = end_item();
    tx.uses.insert(tx.uses.end(), mine.begin(), mine.end());
    return tx;
}

void Reader::texture_body(Texture& tx, const char* close) {
    bool brick_of_textures = false;
    for (;;) {
        const Token t = next();
        if (t.is(close)) return;
        if (Mat4d m; transform_modifier(t, m)) {
            apply_transform(tx, m);
            continue;
        }
        if (t.kind != TokenKind::identifier)
            fail(t.loc,
                 std::string("expected a texture item or '") + close + "', got " + t.describe());
        const std::string& w = t.text;
        if (Symbol* s = find(w)) {
            const Value v = postfix(s->value);
            auto q = std::get_if<std::shared_ptr<const Texture>>(&v);
            if (!q) fail(t.loc, "'" + w + "' is " + type_name(v) + ", not a texture");
            tx = **q;
        } else if (w == "pigment") {
            tx.pigment = pigment_block(tx.pigment);
        } else if (w == "finish") {
            tx.finish = finish_block(tx.finish);
        } else if (w == "normal") {
            tx.normal = normal_block(tx.normal.value_or(Pigment{}));
        } else if (w == "uv_mapping") {
            unsupported(t, w);
        } else if (w == "checker" || w == "hexagon" || w == "brick") {
            if (!texture_list_pattern(t, tx)) {
                skip_past(close, t);
                return;
            }
            brick_of_textures = w == "brick";
        } else if (brick_of_textures && (w == "brick_size" || w == "mortar")) {
            // A brick of textures takes brick's own modifiers (§3.4.7.1.4), on its pattern
            // when it became a texture_map (pov_texture_list.cpp).
            std::shared_ptr<TextureMap> map =
                tx.map ? std::make_shared<TextureMap>(*tx.map) : nullptr;
            Pigment& brick = map ? map->pattern : tx.pigment;
            if (w == "brick_size")
                brick.brick_size = vec3();
            else
                brick.mortar = number();
            if (map) tx.map = std::move(map);
        } else if (k_patterns.count(w)) {
            // PATTERN … texture_map { … }: the rest of the block (pov_texture_map.cpp).
            push_back(t);
            texture_map_pattern(t, tx, close);
            return;
        } else if (w == "material_map" || w == "texture_map" || w == "tiles" ||
                   w == "pigment_pattern" || k_unsupported_patterns.count(w)) {
            unsupported(t, "texture pattern " + w);
            skip_past(close, t);
            return;
        } else {
            fail(t.loc, std::string("expected pigment, finish, normal or '") + close +
                            "' in texture, got " + t.describe());
        }
    }
}

} // namespace glint::pov
