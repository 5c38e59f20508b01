// One SDL object as a glint shape, or as a csg node and its leaves (pov_ir_builder.h).
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/transform.h"
#include "pov_ir_builder.h"

#include <algorithm>
#include <cmath>

namespace glint::pov {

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

} // namespace glint::pov
