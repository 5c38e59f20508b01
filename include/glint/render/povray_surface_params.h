#pragma once
// The pigment and finish parameters that the `povray` material (plugins/material/povray.cpp) and
// a layer of its layered texture (plugins/texture/povray_layer.cpp) share: one table, so the
// names, defaults and ranges of POV-Ray's pigment and finish (reference manual "Pigment",
// "Finish"; defaults as docs/povray-compat.md measures them) cannot drift apart between the
// two. Where a parameter means something different in a layer (what filter and transmit let
// through), the text says so.
#include "glint/plugin/params.h"

#include <vector>

namespace glint {

enum class PovraySurfaceOf { material, layer };

inline std::vector<ParamSpec> povray_surface_params(PovraySurfaceOf of) {
    const bool layer = of == PovraySurfaceOf::layer;
    const auto number = [](const char* name, double def, double lo, double hi, const char* doc) {
        return ParamSpec{name, ParamType::number, def, lo, hi, doc, {}, false, false};
    };
    const auto colour = [](const char* name, float def, double lo, double hi, const char* doc) {
        return ParamSpec{name, ParamType::color, Color(def), lo, hi, doc, {}, false, false};
    };
    const auto flag = [](const char* name, const char* doc) {
        return ParamSpec{name, ParamType::boolean, false, 0, 0, doc, {}, false, false};
    };
    return {
        {"pigment",
         ParamType::color,
         Color(1.0f),
         -1e6,
         1e6,
         "pigment colour C (or a texture)",
         {},
         false,
         true},
        {"normal",
         ParamType::color,
         Color(0.0f),
         0,
         0,
         layer ? "normal perturbation of this layer: a pattern texture with its `amount`; none "
                 "when not given"
               : "normal perturbation (POV-Ray normal { }): a pattern texture with its "
                 "`amount`; none when not given",
         {},
         false,
         true,
         true},
        {"filter_transmit",
         ParamType::color,
         Color(0.0f),
         0.0,
         1.0,
         "filter and transmit varying over the surface (a pattern whose colours differ in "
         "them): a texture (or colour) whose red is f and green t; replaces `filter` and "
         "`transmit` when given",
         {},
         false,
         true,
         false,
         true},
        number("filter", 0.0, 0.0, 1.0,
               layer ? "pigment filter f: the layers below show through f·C"
                     : "pigment filter f: transmits f·C"),
        // Over 1 as given: POV-Ray 3.7.0.10 renders transmit 100 (advanced/bwstripe.pov) as
        // (1 − t)·C·k_a + t·behind, negative where C·k_a·(t − 1) exceeds it (measured:
        // docs/povray-compat.md); below 0 by the same formula (textures/pigments/transmitfx.pov
        // uses transmit -1 for a disc that subtracts what lies behind it).
        number("transmit", 0.0, -1e6, 1e6,
               layer ? "pigment transmit t: the layers below show through t"
                     : "pigment transmit t: transmits t unfiltered"),
        colour("ambient", 0.1f, -1e6, 1e6, "finish ambient k_a (× ambient light)"),
        colour("emission", 0.0f, -1e6, 1e6, "finish emission"),
        number("diffuse", 0.6, -1e6, 1e6, "finish diffuse k_d"),
        number("brilliance", 1.0, 0.0, 1e6, "exponent on N·L"),
        number("phong", 0.0, -1e6, 1e6, "Phong highlight on the mirrored view ray"),
        number("phong_size", 40.0, 0.0, 1e6, "Phong exponent"),
        number("specular", 0.0, -1e6, 1e6, "Blinn highlight on the half vector"),
        number("roughness", 0.05, 1e-9, 1e6, "specular exponent is 1/roughness"),
        number("metallic", 0.0, 0.0, 1e6, "tint highlights by the pigment"),
        colour("reflection", 0.0f, 0.0, 1e6,
               "reflection (max); alone it is POV-Ray's constant `reflection r`"),
        colour("reflection_min", 0.0f, 0.0, 1e6,
               "reflection at normal incidence; defaults to `reflection`, or 0 with fresnel"),
        number("reflection_falloff", 1.0, 0.0, 1e6,
               "exponent F of (1 − cosθ)^F between min and max"),
        flag("fresnel", "reflection weighted by the exact Fresnel term"),
        number("reflection_metallic", 0.0, 0.0, 1e6, "tint reflection by the pigment"),
        flag("conserve_energy", layer ? "this layer's transmitted share multiplied by 1 − its "
                                        "reflectivity"
                                      : "transmitted share multiplied by 1 − reflectivity"),
    };
}

} // namespace glint
