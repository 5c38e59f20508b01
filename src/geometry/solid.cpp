// Dispatch of the solid contract: the ray goes into object space with `to_object` (an affine map
// keeps the line parameter t, so object-space t are render-space t), the per-kind function finds
// the crossings there, and normals come back by the inverse transpose (pbrt-v4 §3.10.3).
#include "glint/geometry/solid.h"
#include "glint/geometry/lathe.h"
#include "glint/geometry/mesh_solid.h"
#include "glint/geometry/solid_surface.h"

#include "solid_kinds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

using namespace solid_detail;

namespace {

// A mesh's crossings (mesh_solid.h), cut to the first k_max_crossings (solid.h), out of line.
[[gnu::noinline]] void mesh_crossing_list(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                                          CrossingList& out) {
    std::vector<SolidCrossing> all;
    mesh_solid_crossings(shape, o, d, all);
    for (const SolidCrossing& c : all) // render space and sorted already
        if (out.count < k_max_crossings) out.at[out.count++] = c;
}

} // namespace

CrossingList solid_crossings(const SolidShape& shape, const Vec3d& o, const Vec3d& d) {
    CrossingList out;
    solid_crossings_into(shape, o, d, out);
    return out;
}

void solid_crossings_into(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                          CrossingList& out) {
    out.count = 0;
    if (shape.kind == SolidKind::mesh) {
        mesh_crossing_list(shape, o, d, out);
        return;
    }
    const Vec3d lo = transform_point(shape.to_object, o);
    const Vec3d ld = transform_vector(shape.to_object, d);
    switch (shape.kind) {
    case SolidKind::sphere:
        sphere_crossings(shape, lo, ld, out);
        break;
    case SolidKind::plane:
        plane_crossings(shape, lo, ld, out);
        break;
    case SolidKind::box:
        box_crossings(shape, lo, ld, out);
        break;
    case SolidKind::cylinder:
    case SolidKind::cone:
        cone_crossings(shape, lo, ld, out);
        break;
    case SolidKind::disc:
        disc_crossings(shape, lo, ld, out);
        break;
    case SolidKind::torus:
        torus_crossings(shape, lo, ld, out);
        break;
    case SolidKind::glyph:
        glyph_crossings(shape, lo, ld, out);
        break;
    case SolidKind::quadric:
        quadric_crossings(shape, lo, ld, out);
        break;
    case SolidKind::poly:
        poly_crossings(shape, lo, ld, out);
        break;
    case SolidKind::superellipsoid:
        superellipsoid_crossings(shape, lo, ld, out);
        break;
    case SolidKind::lathe:
        lathe_crossings(shape, lo, ld, out);
        break;
    case SolidKind::mesh:
        break; // above
    }
    std::sort(out.at, out.at + out.count,
              [](const SolidCrossing& a, const SolidCrossing& b) { return a.t < b.t; });
    for (int i = 0; i < out.count; ++i) {
        const Vec3d n = transform_normal(shape.to_object, out.at[i].normal);
        const double len = n.length();
        out.at[i].normal = len > 0.0 ? n / len : Vec3d(0.0, 1.0, 0.0);
    }
}

bool solid_inside(const SolidShape& shape, const Vec3d& p) {
    const Vec3d q = transform_point(shape.to_object, p);
    switch (shape.kind) {
    case SolidKind::sphere:
        return sphere_inside(shape, q);
    case SolidKind::plane:
        return plane_inside(shape, q);
    case SolidKind::box:
        return box_inside(shape, q);
    case SolidKind::cylinder:
    case SolidKind::cone:
        return cone_inside(shape, q);
    case SolidKind::disc:
        return disc_inside(shape, q);
    case SolidKind::torus:
        return torus_inside(shape, q);
    case SolidKind::glyph:
        return glyph_inside(shape, q);
    case SolidKind::quadric:
    case SolidKind::poly:
        return poly_inside(shape, q);
    case SolidKind::superellipsoid:
        return superellipsoid_inside(shape, q);
    case SolidKind::lathe:
        return lathe_inside(shape, q);
    case SolidKind::mesh:
        return mesh_solid_inside(shape, p);
    }
    return false;
}

void solid_bounds(const SolidShape& shape, Vec3d& lower, Vec3d& upper) {
    // The whole coordinate range the validator allows (1e15), as the plane fast path uses.
    constexpr double k_everywhere = 4e15;
    Vec3d lo(0.0), hi(0.0);
    switch (shape.kind) {
    case SolidKind::sphere:
        sphere_bounds(shape, lo, hi);
        break;
    case SolidKind::box:
        box_bounds(shape, lo, hi);
        break;
    case SolidKind::cylinder:
    case SolidKind::cone:
        cone_bounds(shape, lo, hi);
        break;
    case SolidKind::disc:
        disc_bounds(shape, lo, hi);
        break;
    case SolidKind::torus:
        torus_bounds(shape, lo, hi);
        break;
    case SolidKind::glyph:
        glyph_bounds(shape, lo, hi);
        break;
    case SolidKind::superellipsoid:
        superellipsoid_bounds(shape, lo, hi);
        break;
    case SolidKind::lathe:
        lathe_bounds(shape, lo, hi);
        break;
    case SolidKind::mesh:
        lo = shape.mesh->lower;
        hi = shape.mesh->upper;
        break;
    case SolidKind::quadric:
        if (quadric_bounds(shape, lo, hi, nullptr)) break;
        [[fallthrough]];
    case SolidKind::poly:
    case SolidKind::plane:
        lower = Vec3d(-k_everywhere);
        upper = Vec3d(k_everywhere);
        return;
    }
    // The eight corners of the object-space box, carried to render space: an affine map sends
    // the box to a parallelepiped inside their bounding box.
    lower = Vec3d(std::numeric_limits<double>::infinity());
    upper = -lower;
    for (int c = 0; c < 8; ++c) {
        const Vec3d corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
        const Vec3d p = transform_point(shape.to_render, corner);
        for (int k = 0; k < 3; ++k) {
            lower[k] = std::min(lower[k], p[k]);
            upper[k] = std::max(upper[k], p[k]);
        }
    }
}

} // namespace glint

namespace glint {

FirstCrossing solid_first_crossing(const SolidShape& shape, const Vec3d& o, const Vec3d& d,
                                   double tnear, double tfar, bool from_surface) {
    const CrossingList all = solid_crossings(shape, o, d);
    int skip = -1;
    if (from_surface) {
        // The origin lies on the surface to within its rounding, so one crossing sits at t ≈ 0
        // (either side): the surface the ray leaves. Drop it, keep everything else.
        for (int i = 0; i < all.count; ++i)
            if (skip < 0 || std::fabs(all.at[i].t) < std::fabs(all.at[skip].t)) skip = i;
    }
    FirstCrossing out;
    for (int i = 0; i < all.count; ++i) {
        if (i == skip || !(all.at[i].t > tnear && all.at[i].t <= tfar)) continue;
        out.found = true;
        out.at = all.at[i];
        break;
    }
    return out;
}

bool solid_is_closed(const SolidShape& shape) {
    switch (shape.kind) {
    case SolidKind::sphere:
    case SolidKind::box:
    case SolidKind::torus:
    case SolidKind::glyph:
    case SolidKind::superellipsoid:
    case SolidKind::mesh: // closed by contract (mesh_solid.h)
        return true;
    case SolidKind::cylinder:
    case SolidKind::cone:
        return !shape.open;
    case SolidKind::quadric: {
        Vec3d lo, hi;
        bool solid = false;
        return quadric_bounds(shape, lo, hi, &solid) && solid;
    }
    case SolidKind::lathe:
        return shape.lathe->closed;
    case SolidKind::plane:
    case SolidKind::disc:
    case SolidKind::poly:
        return false;
    }
    return false;
}

namespace {

// An angle about the unit axis w, from a fixed perpendicular (the coordinate axis least
// aligned with w, made orthogonal), in [0, 1).
double turn_about(const Vec3d& w, const Vec3d& radial) {
    const Vec3d axis = std::fabs(w.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    const Vec3d e1 = (axis - w * w.dot(axis)).normalized();
    const Vec3d e2 = w.cross(e1);
    const double a = std::atan2(radial.dot(e2), radial.dot(e1)) / (2.0 * k_pi);
    return a < 0.0 ? a + 1.0 : a;
}

} // namespace

void solid_uv(const SolidShape& shape, const Vec3d& p_render, double& u, double& v) {
    const Vec3d p = transform_point(shape.to_object, p_render);
    u = v = 0.0;
    switch (shape.kind) {
    case SolidKind::sphere: {
        const Vec3d n = (p - shape.a).normalized();
        u = 0.5 + std::atan2(n.z, n.x) / (2.0 * k_pi);
        v = std::acos(std::clamp(n.y, -1.0, 1.0)) / k_pi;
        return;
    }
    case SolidKind::plane:
    case SolidKind::quadric:
    case SolidKind::poly:
    case SolidKind::superellipsoid:
        return; // POV-Ray gives polynomial surfaces (and superellipsoids) no uv mapping either
    case SolidKind::mesh:
        return; // a CSG hit carries no triangle uv (docs/scene-format.md "csg")
    case SolidKind::lathe:
        return; // POV-Ray's lathe uv_mapping is not reproduced yet (docs/scene-format.md)
    case SolidKind::box: {
        // The face is the axis along which p is nearest a side (relative to the extent).
        int face = 0;
        double best = INFINITY;
        for (int k = 0; k < 3; ++k) {
            const double ext = shape.b[k] - shape.a[k];
            const double dist =
                std::min(std::fabs(p[k] - shape.a[k]), std::fabs(p[k] - shape.b[k])) / ext;
            if (dist < best) {
                best = dist;
                face = k;
            }
        }
        const int i = (face + 1) % 3, j = (face + 2) % 3;
        u = (p[i] - shape.a[i]) / (shape.b[i] - shape.a[i]);
        v = (p[j] - shape.a[j]) / (shape.b[j] - shape.a[j]);
        return;
    }
    case SolidKind::cylinder:
    case SolidKind::cone: {
        const Vec3d w = shape.b - shape.a;
        const double len = w.length();
        const Vec3d axis = w / len;
        const Vec3d q = p - shape.a;
        const double h = q.dot(axis);
        u = turn_about(axis, q - axis * h);
        v = std::clamp(h / len, 0.0, 1.0);
        return;
    }
    case SolidKind::disc: {
        const Vec3d q = p - shape.a;
        u = turn_about(shape.b, q);
        v = q.length() / shape.r0;
        return;
    }
    case SolidKind::torus: {
        const double rho = std::hypot(p.x, p.z);
        const double a = std::atan2(p.z, p.x) / (2.0 * k_pi);
        const double b = std::atan2(p.y, rho - shape.r0) / (2.0 * k_pi);
        u = a < 0.0 ? a + 1.0 : a;
        v = b < 0.0 ? b + 1.0 : b;
        return;
    }
    case SolidKind::glyph:
        // The text's own xy (em units), as the glyph outline is laid out.
        u = p.x;
        v = p.y;
        return;
    }
}

Vec3d solid_surface_point(const SolidShape& shape, const Vec3d& p_render) {
    Vec3d p = transform_point(shape.to_object, p_render);
    switch (shape.kind) {
    case SolidKind::box: {
        // The face nearest p (relative to the box's extent) holds it.
        int face = 0;
        double best = INFINITY, value = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double ext = shape.b[k] - shape.a[k];
            for (const double side : {shape.a[k], shape.b[k]}) {
                const double dist = std::fabs(p[k] - side) / ext;
                if (dist < best) {
                    best = dist;
                    face = k;
                    value = side;
                }
            }
        }
        p[face] = value;
        break;
    }
    case SolidKind::disc:
        p -= shape.b * shape.b.dot(p - shape.a);
        break;
    case SolidKind::cylinder:
    case SolidKind::cone: {
        if (shape.open) return p_render;
        const Vec3d w = shape.b - shape.a;
        const double len = w.length();
        const Vec3d u = w / len;
        const double h = (p - shape.a).dot(u);
        const double r_cap = shape.kind == SolidKind::cylinder ? shape.r0 : shape.r1;
        const double radial = (p - shape.a - u * h).length();
        const double r_here = shape.r0 + (r_cap - shape.r0) * h / len;
        // On the nearest of the two cap planes and the side.
        const double to_side = std::fabs(radial - r_here);
        const double to_base = std::fabs(h), to_cap = std::fabs(h - len);
        if (to_base <= to_cap && to_base < to_side && shape.r0 > 0.0)
            p -= u * h;
        else if (to_cap < to_base && to_cap < to_side && r_cap > 0.0)
            p -= u * (h - len);
        else
            return p_render;
        break;
    }
    default:
        return p_render;
    }
    return shape.to_render == Mat4d() ? p : transform_point(shape.to_render, p);
}

} // namespace glint
