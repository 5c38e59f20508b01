// Scene items: lights, objects and their modifiers (reference §3.4 – §3.5; the camera is in
// pov_camera.cpp), parsed into the structures of pov_value.h; textures are in pov_textures.cpp.
// Every feature glint cannot express is recorded with unsupported() and its block skipped, so
// that one read lists all of them.
#include "glint/geometry/transform.h"
#include "glint/io/pov_text_turn.h"
#include "pov_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>

namespace glint::pov {

namespace {

// Object keywords glint has no shape for yet (issue "The shapes and textures POV-Ray scenes are
// made of"), reported by name.
const std::set<std::string> k_unsupported_objects = {
    "bicubic_patch", "blob", "height_field", "isosurface", "julia_fractal", "lemon",
    "mesh2",         "ovus", "parametric",   "sor",        "sphere_sweep",  "light_group"};

// The analytic solids besides sphere, plane and box (glint/geometry/solid.h).
const std::set<std::string> k_solid_objects = {"cone",       "cylinder",      "disc",  "torus",
                                               "quadric",    "quartic",       "cubic", "poly",
                                               "polynomial", "superellipsoid"};

// A number as written in an error text: 5, 2.5, 1e+20.
std::string shown(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

} // namespace

void Reader::unsupported(const Token& t, const std::string& feature) {
    const Use use{feature, t.loc, ++m_uses};
    if (m_sinks.empty())
        record({use});
    else
        m_sinks.back().push_back(use);
}

Uses Reader::end_item() {
    Uses u = std::move(m_sinks.back());
    m_sinks.pop_back();
    return u;
}

void Reader::record(const Uses& uses) {
    for (const Use& u : uses) {
        bool found = false;
        for (PovScene::Feature& f : m_scene.unsupported)
            if (f.name == u.feature) {
                ++f.count;
                found = true;
            }
        if (!found) m_scene.unsupported.push_back({u.feature, u.loc, 1, u.order});
    }
}

// Skips `{ … }` after a keyword whose meaning glint leaves out (directives inside still run).
void Reader::skip_block(const Token& keyword) {
    if (!peek().is("{")) return;
    const Token open = next();
    int depth = 1;
    while (depth > 0) {
        Token t = next();
        if (t.kind == TokenKind::end)
            fail(open.loc, "'" + keyword.text + " {' is not closed (expected '}')");
        if (t.is("{")) ++depth;
        if (t.is("}")) --depth;
    }
}

// Skips to the '}' that closes the block being read (directives inside still run).
void Reader::skip_rest(const Token& from) {
    int depth = 1;
    while (depth > 0) {
        const Token t = next();
        if (t.kind == TokenKind::end)
            fail(from.loc, "the block of '" + from.text + "' is not closed (expected '}')");
        if (t.is("{")) ++depth;
        if (t.is("}")) --depth;
    }
}

bool Reader::is_object_keyword(const Token& t) const {
    static const std::set<std::string> objects = {
        "sphere",       "plane", "box",    "mesh",     "union",
        "intersection", "merge", "object", "triangle", "smooth_triangle",
        "difference",   "text",  "prism",  "lathe",    "polygon"};
    return t.kind == TokenKind::identifier &&
           (objects.count(t.text) || k_unsupported_objects.count(t.text) ||
            k_solid_objects.count(t.text));
}

bool Reader::starts_value(const Token& t) {
    if (t.kind == TokenKind::number || t.is("(") || t.is("-") || t.is("+") || t.is("<"))
        return true;
    if (t.kind != TokenKind::identifier) return false;
    if (Symbol* s = find(t.text)) return std::holds_alternative<double>(s->value);
    return t.text == "true" || t.text == "false" || t.text == "on" || t.text == "off" ||
           t.text == "yes" || t.text == "no" || t.text == "pi" || t.text == "clock";
}

double Reader::optional_number(double absent) {
    return starts_value(peek()) ? number() : absent;
}

bool Reader::is_item_keyword(const Token& t) const {
    static const std::set<std::string> items = {"sphere",
                                                "plane",
                                                "box",
                                                "mesh",
                                                "union",
                                                "intersection",
                                                "difference",
                                                "merge",
                                                "object",
                                                "triangle",
                                                "smooth_triangle",
                                                "pigment",
                                                "finish",
                                                "texture",
                                                "interior",
                                                "camera",
                                                "light_source",
                                                "transform",
                                                "array",
                                                "function",
                                                "normal",
                                                "material",
                                                "media",
                                                "density",
                                                "color_map",
                                                "colour_map",
                                                "pigment_map",
                                                "normal_map",
                                                "texture_map",
                                                "slope_map",
                                                "spline",
                                                "interior_texture",
                                                "sky_sphere",
                                                "fog",
                                                "rainbow",
                                                "photons",
                                                "radiosity",
                                                "text",
                                                "prism",
                                                "lathe",
                                                "polygon"};
    return t.kind == TokenKind::identifier &&
           (items.count(t.text) || k_unsupported_objects.count(t.text) ||
            k_solid_objects.count(t.text));
}

Value Reader::any_value() {
    const Token& p = peek();
    if (!is_item_keyword(p)) return expression(false);
    const Token k = next();
    const std::string& w = k.text;
    if (w == "pigment") return std::make_shared<const Pigment>(pigment_block(Pigment{}));
    if (w == "finish")
        return std::make_shared<const Finish>(finish_block(m_default_texture.finish));
    if (w == "texture") {
        Texture t = texture_block(m_default_texture);
        // `texture {…} texture {…}`: a layered texture (reference §3.6.4 "Layered Textures").
        while (next_is_word("texture")) {
            next();
            add_layer(t, texture_block(m_default_texture));
        }
        return std::make_shared<const Texture>(t);
    }
    if (w == "interior") return std::make_shared<const Interior>(interior_block(Interior{}));
    if (w == "camera") return std::make_shared<const Camera>(camera_block());
    if (w == "light_source") return std::make_shared<const Light>(light_block());
    if (w == "transform") return std::make_shared<const Transform>(Transform{transform_block()});
    if (w == "array") {
        auto a = std::make_shared<Array>();
        std::size_t total = 1;
        while (peek_operator().is("[")) {
            next();
            const int n = static_cast<int>(std::floor(number() + 1e-9));
            expect("]", "after the array size");
            if (n < 1 || n > 10'000'000) fail(k.loc, "array size out of range (1 to 1e7)");
            a->dims.push_back(n);
            total *= static_cast<std::size_t>(n);
            if (total > 10'000'000)
                fail(k.loc, "array larger than 1e7 elements (a limit, see the README)");
        }
        if (a->dims.empty()) fail(k.loc, "expected '[size]' after array");
        if (a->dims.size() > 16) fail(k.loc, "an array has at most 16 dimensions");
        a->items.assign(total, std::monostate{});
        if (peek_operator().is("{")) {
            // Nested initialisers, row-major (reference §3.3.1.10 "Array Initializers").
            std::size_t flat = 0;
            std::function<void(std::size_t)> fill = [&](std::size_t dim) {
                expect("{", "to open the array initialiser");
                for (int i = 0; i < a->dims[dim]; ++i) {
                    if (i > 0 && peek().is(",")) next(); // commas may be left out
                    if (peek().is("}")) break;
                    if (dim + 1 < a->dims.size())
                        fill(dim + 1);
                    else
                        a->items[flat++] = any_value();
                }
                if (peek().is(",")) next();
                expect("}", "to close the array initialiser (too many elements?)");
            };
            fill(0);
        }
        return a;
    }
    if (w == "material") return std::make_shared<const Material>(material_block(Material{}));
    if (w == "color_map" || w == "colour_map" || w == "pigment_map") {
        // A declared map is held as a pigment marked is_map (pov_textures.cpp, map_block).
        Pigment m;
        m.is_map = true;
        m.map_given = true;
        begin_item();
        m.map = map_block(k, w == "pigment_map");
        m.uses = end_item();
        return std::make_shared<const Pigment>(std::move(m));
    }
    if (w == "normal") return std::make_shared<const Pigment>(normal_block(Pigment{}));
    if (w == "sky_sphere") {
        auto o = std::make_shared<Object>();
        o->kind = Object::Kind::group;
        o->loc = k.loc;
        begin_item();
        o->sky = sky_sphere_body(k);
        for (const Pigment& layer : o->sky)
            o->uses.insert(o->uses.end(), layer.uses.begin(), layer.uses.end());
        const Uses mine = end_item();
        o->uses.insert(o->uses.end(), mine.begin(), mine.end());
        return std::shared_ptr<const Object>(o);
    }
    if (w == "function" || w == "media" || w == "density" || w == "normal_map" ||
        w == "texture_map" || w == "slope_map" || w == "spline" || w == "interior_texture" ||
        w == "fog" || w == "rainbow" || w == "photons" || w == "radiosity") {
        // Kept as an item that reports its feature where it is used.
        begin_item();
        unsupported(k, w);
        if (w == "function" && peek().is("(")) // function(x, y, z) { … }
            while (!next().is(")")) {
            }
        skip_block(k);
        auto o = std::make_shared<Object>();
        o->kind = Object::Kind::group;
        o->loc = k.loc;
        o->uses = end_item();
        return std::shared_ptr<const Object>(o);
    }
    return object(k);
}

// sky_sphere { pigment {…} … transforms } (reference manual §3.4.3.4 "Sky Sphere"): the
// pigments are looked up at the ray direction of every ray that hits nothing, the last written on
// top of the others (pov_ir_textures.cpp composites them by their filter and transmit).
void Reader::sky_sphere_block(const Token& keyword) {
    begin_item();
    std::vector<Pigment> sky = sky_sphere_body(keyword);
    for (const Pigment& p : sky) record(p.uses);
    record(end_item());
    m_scene.sky = std::move(sky);
    m_scene.sky_loc = keyword.loc;
}

// The block after `sky_sphere`: its pigments, bottom first, with its transforms applied. A
// declared sky_sphere named first gives the pigments the later ones are layered on.
std::vector<Pigment> Reader::sky_sphere_body(const Token& keyword) {
    expect("{", "after sky_sphere");
    std::vector<Pigment> sky;
    Mat4d transforms;
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (t.kind == TokenKind::end) fail(t.loc, "sky_sphere is not closed (expected '}')");
        if (Mat4d m; transform_modifier(t, m)) {
            transforms = transforms * m;
            continue;
        }
        if (t.kind == TokenKind::identifier && !t.is_word("pigment") && !t.is_word("emission") &&
            find(t.text)) {
            // A declared sky_sphere (skies.inc's S_Cloud1, …): its pigments, transformed, are
            // the bottom layers (what the transforms written so far do to them follows).
            push_back(t);
            const Value v = any_value();
            const auto* o = std::get_if<std::shared_ptr<const Object>>(&v);
            if (!o || !*o || (*o)->sky.empty())
                fail(t.loc, "expected a sky_sphere identifier, got " + t.describe());
            record((*o)->uses);
            for (Pigment p : (*o)->sky) {
                p.transform = p.transform * transforms.inverse();
                p.uses.clear(); // recorded with the identifier's
                sky.push_back(std::move(p));
            }
            continue;
        }
        if (t.is_word("pigment")) {
            sky.push_back(pigment_block(Pigment{}));
        } else if (t.is_word("emission")) {
            // POV-Ray 3.7.1's brightness factor; 1 (no change) is the only value glint reads.
            const Vector e = color();
            if (e.c[0] != 1.0 || e.c[1] != 1.0 || e.c[2] != 1.0)
                unsupported(t, "sky_sphere emission");
        } else {
            fail(t.loc, "expected pigment, a transform or '}' in sky_sphere, got " + t.describe());
        }
    }
    // POV-Ray 3.7 refuses one too ("Cannot parse input").
    if (sky.empty())
        fail(keyword.loc, "sky_sphere without a pigment (expected at least one pigment)");
    // Later transforms move the patterns with the sphere, as an object's do its texture.
    for (Pigment& p : sky) p.transform = p.transform * transforms;
    return sky;
}

// fog { fog_type N distance D COLOR fog_offset O fog_alt A up <v> transforms } (reference
// manual §3.4.3.3). Turbulence, and several fogs layered, are beyond glint's one smooth fog.
void Reader::fog_block(const Token& keyword) {
    expect("{", "after fog");
    begin_item();
    if (m_scene.fog) unsupported(keyword, "several fogs");
    Fog fog;
    fog.loc = keyword.loc;
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) {
            next();
            break;
        }
        if (k.kind == TokenKind::end) fail(k.loc, "fog is not closed (expected '}')");
        const std::string w = k.kind == TokenKind::identifier ? k.text : "";
        static const std::set<std::string> items = {
            "fog_type",   "distance",   "fog_offset", "fog_alt", "up",
            "turbulence", "turb_depth", "omega",      "lambda",  "octaves",
            "translate",  "rotate",     "scale",      "matrix",  "transform"};
        // A colour: keywords, or a declared colour such as colors.inc's Wheat.
        if (w == "color" || w == "colour" || w.rfind("rgb", 0) == 0 ||
            (!w.empty() && !items.count(w) && find(w))) {
            fog.color = color();
            continue;
        }
        const Token t = next();
        if (Mat4d m; transform_modifier(t, m)) {
            fog.up = transform_vector(m, fog.up); // translations do not move "up"
        } else if (w == "fog_type") {
            const double type = number();
            if (type != 1.0 && type != 2.0)
                fail(t.loc, "expected fog_type 1 (constant) or 2 (ground)");
            fog.type = static_cast<int>(type);
        } else if (w == "distance") {
            fog.distance = number();
        } else if (w == "fog_offset") {
            fog.offset = number();
        } else if (w == "fog_alt") {
            fog.altitude = number();
        } else if (w == "up") {
            fog.up = vec3();
        } else if (w == "turbulence") {
            unsupported(t, "fog turbulence");
            (void)vec3();
        } else if (w == "turb_depth" || w == "omega" || w == "lambda" || w == "octaves") {
            (void)number(); // only turbulence reads them
        } else {
            fail(t.loc, "expected a fog item (fog_type, distance, a colour, fog_offset, fog_alt, "
                        "up, a transform) or '}', got " +
                            t.describe());
        }
    }
    if (fog.type == 2 && !(fog.altitude > 0.0)) unsupported(keyword, "ground fog with fog_alt 0");
    if (!(fog.up.length() > 0.0)) fail(keyword.loc, "fog up vector is zero");
    record(end_item());
    // POV-Ray treats distance 0 as "fog off" (manual §3.4.3.3).
    if (fog.distance != 0.0 && !m_scene.fog) m_scene.fog = fog;
}

void Reader::statement(const Token& t) {
    if (t.is(";")) return;
    if (t.kind != TokenKind::identifier)
        fail(t.loc, "expected a scene item (object, light_source, camera, …), got " + t.describe());
    const std::string& w = t.text;
    if (w == "camera") {
        Camera c = camera_block();
        record(c.uses);
        m_scene.camera = c;
    } else if (w == "light_source") {
        Light l = light_block();
        record(l.uses);
        m_scene.lights.push_back(l);
    } else if (w == "global_settings") {
        global_settings();
    } else if (w == "background") {
        expect("{", "after background");
        m_scene.background = color();
        expect("}", "to close background");
    } else if (w == "sky_sphere") {
        sky_sphere_block(t);
    } else if (w == "fog") {
        fog_block(t);
    } else if (w == "rainbow" || w == "media" || w == "photons" || w == "radiosity") {
        unsupported(t, w);
        skip_block(t);
    } else if (w == "default") {
        default_block();
    } else {
        auto o = object(t);
        m_scene.objects.push_back({o, m_default_texture});
    }
}

std::shared_ptr<const Object> Reader::object(const Token& t) {
    const Nesting guard(*this, t.loc);
    const std::string& w = t.text;
    auto o = std::make_shared<Object>();
    o->loc = t.loc;
    begin_item();
    expect("{", ("after " + w).c_str());
    if (w == "sphere") {
        o->kind = Object::Kind::sphere;
        o->a = vec3();
        optional_comma();
        o->number = number();
    } else if (w == "plane") {
        o->kind = Object::Kind::plane;
        o->a = vec3();
        optional_comma();
        o->number = number();
    } else if (w == "box") {
        o->kind = Object::Kind::box;
        o->a = vec3();
        optional_comma();
        o->b = vec3();
    } else if (w == "quadric" || w == "quartic" || w == "cubic" || w == "poly" ||
               w == "polynomial") {
        poly_body(t, *o);
    } else if (k_solid_objects.count(w)) {
        solid_body(w, *o);
    } else if (w == "prism") {
        if (!prism_body(*o)) {
            skip_rest(t);
            o->kind = Object::Kind::group;
            o->uses = end_item();
            return o;
        }
    } else if (w == "lathe") {
        lathe_body(*o);
    } else if (w == "polygon") {
        polygon_body(*o);
    } else if (w == "text") {
        const Token kind = peek();
        if (kind.is_word("internal")) {
            // The fonts compiled into POV-Ray: the same four files (manual §3.4.5.1.16), but
            // their numbering is not documented beyond the list, so they are not guessed.
            unsupported(kind, "text internal font");
            int depth = 1;
            while (depth > 0) {
                Token x = next();
                if (x.kind == TokenKind::end) fail(t.loc, "'text {' is not closed");
                if (x.is("{")) ++depth;
                if (x.is("}")) --depth;
            }
            o->kind = Object::Kind::group;
            o->uses = end_item();
            return o;
        }
        text_body(t, *o);
    } else if (w == "triangle" || w == "smooth_triangle") {
        o->kind = Object::Kind::mesh;
        Triangle tri;
        std::array<Vec3d, 3> n;
        for (int i = 0; i < 3; ++i) {
            if (i) optional_comma();
            tri.p[i] = vec3();
            if (w == "smooth_triangle") {
                optional_comma();
                n[i] = vec3();
            }
        }
        if (w == "smooth_triangle") tri.n = n;
        o->triangles.push_back(tri);
    } else if (w == "mesh") {
        o->kind = Object::Kind::mesh;
        while (peek().is_word("triangle") || peek().is_word("smooth_triangle")) {
            const Token k = next();
            expect("{", "after triangle");
            Triangle tri;
            std::array<Vec3d, 3> n;
            for (int i = 0; i < 3; ++i) {
                if (i) optional_comma();
                tri.p[i] = vec3();
                if (k.text == "smooth_triangle") {
                    optional_comma();
                    n[i] = vec3();
                }
            }
            if (k.text == "smooth_triangle") tri.n = n;
            while (!peek().is("}")) {
                const Token m = next();
                if (m.is_word("texture")) {
                    unsupported(m, "mesh triangle texture");
                    skip_block(m);
                } else if (m.is_word("uv_vectors")) {
                    for (int i = 0; i < 3; ++i) {
                        if (i) optional_comma();
                        (void)expression(false);
                    }
                } else {
                    fail(m.loc, "expected '}' to close the triangle, got " + m.describe());
                }
            }
            next();
            o->triangles.push_back(tri);
        }
        if (o->triangles.empty()) fail(t.loc, "a mesh needs at least one triangle");
    } else if (w == "union") {
        o->kind = Object::Kind::group;
    } else if (w == "intersection" || w == "difference" || w == "merge") {
        o->kind = Object::Kind::csg;
        o->csg = w == "intersection" ? Object::Csg::intersection
                 : w == "difference" ? Object::Csg::difference
                                     : Object::Csg::merge;
    } else if (w == "object") {
        // object { IDENTIFIER | OBJECT modifiers }
        const Token k = next();
        std::shared_ptr<const Object> base;
        if (Symbol* s = k.kind == TokenKind::identifier ? find(k.text) : nullptr) {
            const Value v = postfix(s->value);
            auto p = std::get_if<std::shared_ptr<const Object>>(&v);
            if (std::holds_alternative<std::shared_ptr<const Light>>(v)) {
                // A light placed as an object moves with it; glint's lights stand alone.
                unsupported(k, "light_source inside an object");
                auto empty = std::make_shared<Object>();
                empty->kind = Object::Kind::group;
                base = empty;
            } else if (!p) {
                fail(k.loc, "'" + k.text + "' is " + type_name(v) + ", not an object");
            } else {
                base = *p;
            }
        } else if (k.kind == TokenKind::identifier) {
            base = object(k);
        } else {
            fail(k.loc, "expected an object identifier, got " + k.describe());
        }
        Uses mine = end_item();
        *o = *base;
        o->uses.insert(o->uses.end(), mine.begin(), mine.end());
        begin_item();
    } else if (k_unsupported_objects.count(w)) {
        unsupported(t, w);
        // Skip the whole body, modifiers included: the object only reports its feature.
        int depth = 1;
        while (depth > 0) {
            Token x = next();
            if (x.kind == TokenKind::end) fail(t.loc, "'" + w + " {' is not closed");
            if (x.is("{")) ++depth;
            if (x.is("}")) --depth;
        }
        o->kind = Object::Kind::group;
        o->uses = end_item();
        return o;
    } else {
        fail(t.loc, "expected an object, got '" + w + "'");
    }
    for (;;) {
        const Token m = next();
        if (m.is("}")) break;
        if (m.kind == TokenKind::end) fail(t.loc, "'" + w + " {' is not closed (expected '}')");
        const bool container = (o->kind == Object::Kind::group && w == "union") ||
                               (o->kind == Object::Kind::csg && w != "object");
        if (container && is_object_keyword(m)) {
            o->children.push_back(object(m));
            continue;
        }
        if (container && m.is_word("light_source")) {
            unsupported(m, "light_source inside an object");
            (void)light_block();
            continue;
        }
        if (w == "union" && m.is_word("split_union")) {
            (void)optional_number(1.0);
            continue;
        }
        if ((w == "cylinder" || w == "cone") && m.is_word("open")) {
            o->open = optional_number(1.0) != 0.0;
            continue;
        }
        if (w == "mesh" && m.is_word("inside_vector")) {
            o->inside_vector = vec3();
            continue;
        }
        if (w == "mesh" && m.is_word("hierarchy")) {
            (void)optional_number(1.0);
            continue;
        }
        if (!object_modifier(m, *o))
            fail(m.loc,
                 "expected an object modifier or '}' to close " + w + ", got " + m.describe());
    }
    Uses mine = end_item();
    o->uses.insert(o->uses.end(), mine.begin(), mine.end());
    return o;
}

// The parameters of cylinder, cone, disc and torus (POV-Ray 3.7 manual §3.4.1.2 Cone,
// §3.4.1.4 Cylinder, §3.4.2.1 Disc, §3.4.2.4 Torus); their modifiers follow in object().
void Reader::solid_body(const std::string& w, Object& o) {
    if (w == "cylinder") {
        // cylinder { <Base_Point>, <Cap_Point>, Radius [open] }
        o.kind = Object::Kind::cylinder;
        o.a = vec3();
        optional_comma();
        o.b = vec3();
        optional_comma();
        o.number = number();
    } else if (w == "cone") {
        // cone { <Base_Point>, Base_Radius, <Cap_Point>, Cap_Radius [open] }
        o.kind = Object::Kind::cone;
        o.a = vec3();
        optional_comma();
        o.number = number();
        optional_comma();
        o.b = vec3();
        optional_comma();
        o.number2 = number();
    } else if (w == "disc") {
        // disc { <Center>, <Normal>, Radius [, Hole_Radius] }
        o.kind = Object::Kind::disc;
        o.a = vec3();
        optional_comma();
        o.b = vec3();
        optional_comma();
        o.number = number();
        if (peek().is(",")) {
            next();
            o.number2 = number();
        }
    } else if (w == "superellipsoid") {
        // superellipsoid { <e, n> } (§3.4.5.1.14): both exponents must be greater than zero.
        o.kind = Object::Kind::superellipsoid;
        const Token at = peek();
        const Vec3d v = vec3(); // a 2-D vector, its third component 0
        if (!(v.x > 0.0 && v.y > 0.0))
            fail(at.loc, "superellipsoid exponents must be greater than zero, got <" + shown(v.x) +
                             ", " + shown(v.y) + ">");
        o.number = v.x;
        o.number2 = v.y;
    } else {
        // torus { Major, Minor [sturm] }
        o.kind = Object::Kind::torus;
        o.number = number();
        optional_comma();
        o.number2 = number();
    }
}

// The polynomial solids (POV-Ray 3.7 manual §3.4.5.3.2–6), all as the coefficients of a poly in
// the manual's order of terms (glint/geometry/polynomial.h):
//   quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }        order 2, A x² + B y² + C z² + D xy + …
//   cubic { <A1 … A20> }, quartic { <A1 … A35> }    order 3, 4
//   poly { Order, <A1 … An> }                       n = (Order+1)(Order+2)(Order+3)/6
//   polynomial { Order, xyz(i,j,k): value, … }      unnamed terms 0, a repeated one the last
// Orders above glint's (4) are reported unsupported and the object left out.
void Reader::poly_body(const Token& keyword, Object& o) {
    const std::string& w = keyword.text;
    o.kind = Object::Kind::poly;
    int order = w == "quadric" ? 2 : w == "cubic" ? 3 : 4;
    if (w == "poly" || w == "polynomial") {
        const Token at = peek();
        const double n = number();
        if (!(n >= 2.0 && n <= 35.0) || std::floor(n) != n)
            fail(at.loc, w + " order " + std::to_string(n) + " (expected an integer in [2, 35])");
        order = static_cast<int>(n);
        optional_comma();
    }
    const int count = (order + 1) * (order + 2) * (order + 3) / 6;
    o.coefficients.assign(static_cast<std::size_t>(count), 0.0);
    if (w == "quadric") {
        // <A,B,C>, <D,E,F>, <G,H,I>, J → x², xy, xz, x, y², yz, y, z², z, 1.
        const Vec3d abc = vec3();
        optional_comma();
        const Vec3d def = vec3();
        optional_comma();
        const Vec3d ghi = vec3();
        optional_comma();
        const double j = number();
        o.coefficients = {abc.x, def.x, def.y, ghi.x, abc.y, def.z, ghi.y, abc.z, ghi.z, j};
    } else if (w == "polynomial") {
        // xyz(i, j, k): value — the term x^i y^j z^k, at index … of the manual's order.
        while (peek().is_word("xyz")) {
            const Token x = next();
            expect("(", "after xyz");
            int e[3];
            for (int a = 0; a < 3; ++a) {
                if (a) expect(",", "between the powers of xyz");
                const double v = number();
                e[a] = static_cast<int>(v);
                if (v != e[a] || v < 0.0)
                    fail(x.loc, "xyz power " + std::to_string(v) + " (expected an integer >= 0)");
            }
            expect(")", "to close xyz(");
            expect(":", "after xyz(...)");
            const double value = number();
            optional_comma();
            if (e[0] + e[1] + e[2] > order)
                fail(x.loc, "xyz(" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," +
                                std::to_string(e[2]) + ") has a degree above the order " +
                                std::to_string(order));
            // Terms before x^i y^j z^k: every (i′ > i) block, then j′ > j within i, then k′ > k.
            int index = 0;
            for (int i = order; i >= 0; --i)
                for (int j = order - i; j >= 0; --j)
                    for (int k = order - i - j; k >= 0; --k, ++index)
                        if (i == e[0] && j == e[1] && k == e[2])
                            o.coefficients[static_cast<std::size_t>(index)] = value;
        }
    } else {
        const Token open = next();
        if (!open.is("<"))
            fail(open.loc,
                 "expected '<' to start the coefficients of " + w + ", got " + open.describe());
        std::size_t i = 0;
        for (;;) {
            if (peek().is(">")) break;
            const double v = number();
            if (i < o.coefficients.size()) o.coefficients[i] = v;
            ++i;
            if (peek().is(",")) next();
        }
        next();
        if (i != o.coefficients.size())
            fail(open.loc, w + " of order " + std::to_string(order) + " has " + std::to_string(i) +
                               " coefficients (expected " + std::to_string(count) + ")");
    }
    o.number = order;
    if (order > 4) {
        unsupported(keyword, w + " of order above 4");
        o.kind = Object::Kind::group;
    }
}

// text { ttf "Font.ttf" "String" Thickness, Offset } (POV-Ray 3.7 manual §3.4.5.1.16); the
// offset is a vector, a float promoting to one as everywhere in SDL.
void Reader::text_body(const Token& keyword, Object& o) {
    o.kind = Object::Kind::text;
    const Token ttf = next();
    if (!ttf.is_word("ttf"))
        fail(ttf.loc, "expected ttf or internal after text {, got " + ttf.describe());
    const Token at = peek();
    const std::string font = string_expr();
    // Found like an include; when it is not, the name goes on as written and the scene's
    // validation reports it with the folders it searched (exit 3).
    // POV-Ray also finds "cyrvetic" as cyrvetic.ttf (sample scenes name it so; measured).
    auto found = find_file(font, at.loc);
    if (!found && std::filesystem::path(font).extension().empty())
        found = find_file(font + ".ttf", at.loc);
    o.font = found.value_or(font);
    optional_comma();
    o.text = string_expr();
    optional_comma();
    o.number = number();
    optional_comma();
    o.a = vec3();
    // POV-Ray's own turn of every text (glint/io/pov_text_turn.h), before the modifiers.
    o.transform = rotation(Vec3d(1, 0, 0), k_pov_text_turn_degrees) *
                  rotation(Vec3d(0, 1, 0), k_pov_text_turn_degrees) *
                  rotation(Vec3d(0, 0, 1), k_pov_text_turn_degrees);
    (void)keyword;
}

void apply_transform(Object& o, const Mat4d& m) {
    if (o.texture) apply_transform(*o.texture, m);
    auto move = [&](std::vector<std::shared_ptr<const Object>>& list) {
        for (auto& item : list) {
            auto copy = std::make_shared<Object>(*item);
            apply_transform(*copy, m);
            item = copy;
        }
    };
    move(o.clip); // a transform after clipped_by moves the clipping objects too
    move(o.bound);
    if (o.kind != Object::Kind::group && o.kind != Object::Kind::csg) {
        o.transform = o.transform * m;
        return;
    }
    move(o.children);
}

bool Reader::transform_modifier(const Token& t, Mat4d& m) {
    const std::string& w = t.text;
    if (t.kind != TokenKind::identifier) return false;
    if (w == "translate") {
        m = m * translation(vec3());
    } else if (w == "rotate") {
        const Vec3d r = vec3();
        m = m * rotation(Vec3d(1, 0, 0), r.x) * rotation(Vec3d(0, 1, 0), r.y) *
            rotation(Vec3d(0, 0, 1), r.z);
    } else if (w == "scale") {
        Vec3d s = vec3();
        // POV-Ray turns a zero scale component into 1 with a warning.
        for (int i = 0; i < 3; ++i)
            if (s[i] == 0.0) {
                if (m_log) m_log->warn(t.loc.to_string() + ": scale component 0 taken as 1");
                s[i] = 1.0;
            }
        m = m * scaling(s);
    } else if (w == "matrix") {
        const Token open = next();
        if (!open.is("<")) fail(open.loc, "expected '<' after matrix, got " + open.describe());
        double v[12];
        for (int i = 0; i < 12; ++i) {
            if (i) expect(",", "between the 12 matrix values");
            v[i] = number();
        }
        expect(">", "after the 12 matrix values");
        // Row-vector layout, as Imath's (povray-3.7.md §1).
        const Mat4d mm(v[0], v[1], v[2], 0, v[3], v[4], v[5], 0, v[6], v[7], v[8], 0, v[9], v[10],
                       v[11], 1);
        m = m * mm;
    } else if (w == "transform") {
        if (peek().is("{")) {
            m = m * transform_block();
        } else {
            const Token id = next();
            Symbol* s = find(id.text);
            auto tr = s ? std::get_if<std::shared_ptr<const Transform>>(&s->value) : nullptr;
            if (!tr) fail(id.loc, "expected a transform identifier, got " + id.describe());
            m = m * (*tr)->m;
        }
    } else {
        return false;
    }
    return true;
}

Mat4d Reader::transform_block() {
    expect("{", "after transform");
    Mat4d m;
    for (;;) {
        const Token t = next();
        if (t.is("}")) return m;
        if (t.is_word("inverse")) {
            m = m.inverse();
            continue;
        }
        if (Symbol* s = t.kind == TokenKind::identifier ? find(t.text) : nullptr) {
            auto tr = std::get_if<std::shared_ptr<const Transform>>(&s->value);
            if (!tr) fail(t.loc, "expected a transform, got " + type_name(s->value));
            m = m * (*tr)->m;
            continue;
        }
        if (!transform_modifier(t, m))
            fail(t.loc, "expected translate, rotate, scale, matrix or '}', got " + t.describe());
    }
}

bool Reader::object_modifier(const Token& t, Object& o) {
    Mat4d m;
    if (transform_modifier(t, m)) {
        apply_transform(o, m);
        return true;
    }
    if (t.kind != TokenKind::identifier) return false;
    const std::string& w = t.text;
    auto texture = [&]() -> Texture& {
        if (!o.texture) o.texture = m_default_texture;
        return *o.texture;
    };
    if (w == "texture") {
        // A second texture block stacks a layer on the first (reference manual "Layered
        // Textures"); the first starts from what pigment/finish/normal set before it.
        if (++o.textures > 1)
            add_layer(*o.texture, texture_block(m_default_texture));
        else
            o.texture = texture_block(o.texture ? *o.texture : m_default_texture);
    } else if (w == "pigment") {
        texture().pigment = pigment_block(texture().pigment);
    } else if (w == "finish") {
        texture().finish = finish_block(texture().finish);
    } else if (w == "interior") {
        o.interior = interior_block(o.interior.value_or(Interior{}));
    } else if (w == "material") {
        const Material mat = material_block(Material{});
        if (mat.texture) {
            if (++o.textures > 1)
                add_layer(*o.texture, *mat.texture);
            else
                o.texture = mat.texture;
        }
        if (mat.interior) o.interior = mat.interior;
    } else if (w == "normal") {
        texture().normal = normal_block(texture().normal.value_or(Pigment{}));
    } else if (w == "interior_texture" || w == "photons" || w == "radiosity") {
        if (w != "photons" && w != "radiosity") unsupported(t, w);
        skip_block(t);
    } else if (w == "inverse") {
        // The complement of the object (reference §3.4.6.1 "Inverse"); twice is the object.
        if (optional_number(1.0) != 0.0) o.inverse = !o.inverse;
    } else if (w == "no_shadow" || w == "no_reflection" || w == "no_image") {
        // Which rays see the object (reference §3.4.5.5.6–8); `no_shadow off` undoes it.
        const std::uint8_t bit = w == "no_shadow"       ? k_casts_shadows
                                 : w == "no_reflection" ? k_seen_in_reflections
                                                        : k_seen_by_camera;
        if (optional_number(1.0) != 0.0)
            o.visibility &= static_cast<std::uint8_t>(~bit);
        else
            o.visibility |= bit;
    } else if (w == "double_illuminate") {
        o.double_illuminate = optional_number(1.0) != 0.0;
    } else if (w == "hollow" || w == "sturm" || w == "open" || w == "no_radiosity") {
        const double on = optional_number(1.0);
        // hollow only matters for media and sturm only for the polynomial solvers.
        if (on != 0.0 && w != "hollow" && w != "sturm") unsupported(t, w);
    } else if (w == "bounded_by" && o.kind == Object::Kind::poly) {
        // POV-Ray tests an object only against rays that meet its manual bound, so the bound of
        // an infinite quadric or poly is where its surface ends (shapes.inc's and shapesq.inc's
        // shapes rely on it), yet a ray that meets the bound sees the surface whole, outside the
        // bound too (docs/povray-compat.md, measured). `bounded_by { clipped_by }` adds nothing.
        expect("{", "after bounded_by");
        for (;;) {
            const Token k = next();
            if (k.is("}")) break;
            if (k.kind == TokenKind::end) fail(t.loc, "'bounded_by {' is not closed");
            if (k.is_word("clipped_by")) continue;
            if (!is_object_keyword(k))
                fail(k.loc, "expected an object or '}' in bounded_by, got " + k.describe());
            o.bound.push_back(object(k));
        }
    } else if (w == "bounded_by") {
        // A bound changes speed only (POV-Ray discards manual bounds it does not need).
        skip_block(t);
    } else if (w == "clipped_by") {
        // clipped_by { OBJECT… }: only the parts inside all of them remain (reference §3.5.4).
        expect("{", "after clipped_by");
        for (;;) {
            const Token k = next();
            if (k.is("}")) break;
            if (k.kind == TokenKind::end) fail(t.loc, "'clipped_by {' is not closed");
            if (k.is_word("bounded_by")) {
                unsupported(k, "clipped_by { bounded_by }");
                continue;
            }
            if (!is_object_keyword(k))
                fail(k.loc, "expected an object or '}' in clipped_by, got " + k.describe());
            o.clip.push_back(object(k));
        }
    } else if (w == "uv_mapping") {
        unsupported(t, w);
    } else {
        return false;
    }
    return true;
}

Light Reader::light_block() {
    expect("{", "after light_source");
    Light l;
    l.loc = peek().loc;
    begin_item();
    if (Symbol* s = peek().kind == TokenKind::identifier ? find(peek().text) : nullptr;
        s && std::holds_alternative<std::shared_ptr<const Light>>(s->value)) {
        next();
        l = *std::get<std::shared_ptr<const Light>>(s->value);
    } else {
        l.position = vec3();
        optional_comma();
        l.color = color();
    }
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (Mat4d m; transform_modifier(t, m)) {
            l.position = transform_point(m, l.position);
            l.point_at = transform_point(m, l.point_at);
            continue;
        }
        if (t.kind != TokenKind::identifier)
            fail(t.loc, "expected a light_source item or '}', got " + t.describe());
        const std::string& w = t.text;
        if (w == "color" || w == "colour" || w.rfind("rgb", 0) == 0) {
            push_back(t);
            l.color = color();
        } else if (w == "spotlight") {
            if (l.kind == Light::Kind::parallel) unsupported(t, "parallel spotlight");
            l.kind = Light::Kind::spot;
        } else if (w == "parallel") {
            if (l.kind == Light::Kind::spot) unsupported(t, "parallel spotlight");
            l.kind = Light::Kind::parallel;
        } else if (w == "point_at") {
            l.point_at = vec3();
        } else if (w == "radius") {
            l.radius = number();
        } else if (w == "falloff") {
            l.falloff = number();
        } else if (w == "tightness") {
            l.tightness = number();
        } else if (w == "fade_distance") {
            l.fade_distance = number();
        } else if (w == "fade_power") {
            l.fade_power = number();
        } else if (w == "shadowless") {
            l.shadowless = true;
        } else if (w == "cylinder") {
            unsupported(t, "cylinder light");
        } else if (w == "area_light") {
            unsupported(t, "area_light");
            (void)vec3();
            optional_comma();
            (void)vec3();
            optional_comma();
            (void)number();
            optional_comma();
            (void)number();
        } else if (w == "adaptive" || w == "jitter" || w == "circular" || w == "orient" ||
                   w == "area_illumination") {
            if (w == "adaptive") (void)number();
            if (w == "area_illumination") (void)optional_number(1.0);
        } else if (w == "looks_like" || w == "projected_through") {
            unsupported(t, w);
            skip_block(t);
        } else if (w == "media_interaction") {
            (void)optional_number(1.0); // only media reads it
        } else if (w == "media_attenuation") {
            if (optional_number(1.0) != 0.0) l.media_attenuation = t.loc;
        } else if (w == "photons") {
            skip_block(t);
        } else {
            fail(t.loc, "expected a light_source item or '}', got " + t.describe());
        }
    }
    Uses mine = end_item();
    l.uses.insert(l.uses.end(), mine.begin(), mine.end());
    return l;
}

void Reader::global_settings() {
    expect("{", "after global_settings");
    for (;;) {
        const Token t = next();
        if (t.is("}")) return;
        if (t.kind != TokenKind::identifier)
            fail(t.loc, "expected a global setting or '}', got " + t.describe());
        const std::string& w = t.text;
        if (w == "ambient_light") {
            m_scene.ambient_light = color();
        } else if (w == "assumed_gamma") {
            m_scene.assumed_gamma = number();
        } else if (w == "max_trace_level") {
            // Below 1 becomes 1, above 256 is clamped (povray-3.7.md §4.5).
            m_scene.max_trace_level = static_cast<int>(std::clamp(number(), 1.0, 256.0));
        } else if (w == "adc_bailout") {
            m_scene.adc_bailout = number();
        } else if (w == "charset") {
            (void)next();
        } else if (w == "number_of_waves" || w == "noise_generator" || w == "max_intersections" ||
                   w == "irid_wavelength" || w == "mm_per_unit") {
            (void)expression(false); // used only by features glint reports elsewhere
        } else if (w == "hf_gray_16") {
            (void)optional_number(1.0);
        } else if (w == "radiosity" || w == "photons" || w == "subsurface") {
            unsupported(t, w);
            skip_block(t);
        } else {
            fail(t.loc, "expected a global setting or '}', got " + t.describe());
        }
    }
}

} // namespace glint::pov
