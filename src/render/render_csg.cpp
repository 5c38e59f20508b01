#include "render_csg.h"

#include "glint/geometry/mesh_solid.h"

namespace glint {

std::optional<SolidShape> solid_of(const ShapeDesc& shape, const Mat4d& object_to_render) {
    SolidShape s;
    switch (shape.kind) {
    case ShapeKind::sphere:
        s.kind = SolidKind::sphere;
        s.a = shape.center;
        s.r0 = shape.radius;
        s.r1 = shape.graze_tolerance;
        break;
    case ShapeKind::plane:
        // solid.h: the half-space a·p ≤ r0 (the normal is unit after validation).
        s.kind = SolidKind::plane;
        s.a = shape.normal;
        s.r0 = shape.normal.dot(shape.point);
        break;
    case ShapeKind::mesh:
        // Validation admits a mesh only below a csg, closed (glint/geometry/mesh_solid.h).
        s.kind = SolidKind::mesh;
        s.mesh = make_mesh_solid(shape.vertices, shape.indices, shape.inside_vector);
        break;
    default:
        if (!is_solid_kind(shape.kind) || shape.kind == ShapeKind::text) return std::nullopt;
        s = shape.solid; // box, cylinder, cone, disc, torus: already in solid form
        break;
    }
    s.to_render = object_to_render;
    s.to_object = object_to_render.inverse();
    return s;
}

std::vector<SolidShape> text_glyph_solids(const ShapeDesc& shape, const Mat4d& object_to_render) {
    std::vector<SolidShape> out;
    const Mat4d to_object = object_to_render.inverse();
    for (const auto& glyph : shape.text->glyphs) {
        SolidShape s;
        s.kind = SolidKind::glyph;
        s.glyph = glyph;
        s.to_render = object_to_render;
        s.to_object = to_object;
        out.push_back(std::move(s));
    }
    return out;
}

namespace {

// The node for `shape`, whose own transform is part of `placed`, bottom-up.
std::uint32_t add_node(CsgTree& tree, const ShapeDesc& shape, const Mat4d& placed) {
    if (shape.kind == ShapeKind::text) {
        // One leaf per glyph, merged: the text is one solid (its inside is the union of its
        // glyphs), and where glyphs overlap no wall is left inside it.
        std::vector<std::uint32_t> glyphs;
        for (const SolidShape& g : text_glyph_solids(shape, placed))
            glyphs.push_back(tree.add_leaf(g, shape.material));
        return glyphs.size() == 1 ? glyphs[0] : tree.add_node(CsgOp::merge, glyphs);
    }
    if (shape.kind != ShapeKind::csg) {
        // Validation admits only solids below a csg.
        return tree.add_leaf(*solid_of(shape, placed), shape.material);
    }
    std::vector<std::uint32_t> children;
    for (const ShapeDesc& c : shape.children)
        children.push_back(add_node(tree, c, c.transform * placed));
    // clipped_by { A B } and bounded_by { A B }: what lies inside all of them.
    auto intersection_of = [&](const std::vector<ShapeDesc>& list) -> std::optional<std::uint32_t> {
        if (list.empty()) return std::nullopt;
        std::vector<std::uint32_t> nodes;
        for (const ShapeDesc& c : list) nodes.push_back(add_node(tree, c, c.transform * placed));
        return nodes.size() == 1 ? nodes[0] : tree.add_node(CsgOp::intersection, nodes);
    };
    const std::optional<std::uint32_t> clip = intersection_of(shape.clipped_by);
    const std::optional<std::uint32_t> bound = intersection_of(shape.bounded_by);
    const std::uint32_t node = tree.add_node(shape.csg_op, children);
    tree.set_inverse(node, shape.inverse);
    if (clip) tree.set_clip(node, *clip);
    if (bound) tree.set_bound(node, *bound);
    return node;
}

} // namespace

void add_csg(GeometrySet& set, const ShapeDesc& shape, const Mat4d& object_to_render) {
    CsgRecord record;
    record.visibility = shape.visibility;
    // The shape's own transform is part of object_to_render already (as for other shapes).
    add_node(record.tree, shape, object_to_render);
    record.tree.finish();
    set.csgs.push_back(std::move(record));
}

} // namespace glint
