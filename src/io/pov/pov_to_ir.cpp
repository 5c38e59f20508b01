// The read SDL scene as glint's scene IR (docs/povray-import.md "Mapping"): the same tree the
// YAML loader builds, with every node located in the .pov file it came from, so validation
// reports positions in the user's own file.
#include "glint/geometry/transform.h"
#include "pov_default_maps.h"
#include "pov_ir_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace glint {

namespace pov {

std::string number_text(double v) {
    if (v == 0.0) v = 0.0;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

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

} // namespace pov

using namespace pov;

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
