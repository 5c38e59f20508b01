#pragma once
// Parameters every light plugin declares alike.
#include "glint/plugin/params.h"

namespace glint {

// `intensity`: linear RGB, per band in [−1e18, 1e18]. A negative band takes light away, as
// POV-Ray's negative lights do (advanced/crater/crater_dat.pov; docs/scene-format.md).
inline ParamSpec light_intensity_param() {
    return {
        "intensity",
        ParamType::color,
        Color(1.0f),
        -1e18,
        1e18,
        "linear RGB intensity I_j; a negative band takes light away (POV-Ray's negative lights)",
        {}};
}

} // namespace glint
