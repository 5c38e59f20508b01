#pragma once
// OpenEXR's standard attributes (ImfStandardAttributes.h, OpenEXR 3.1) that glint fills in
// alongside its own glint:* strings, so compositors and pipeline tools read them by their
// standard names.
#include "glint/core/math.h"

#include <optional>
#include <string>

namespace glint {

struct StandardAttributes {
    // framesPerSecond: the playback rate, stored as a rational (Imf::Rational's continued
    // fraction: 24 -> 24/1, 29.97 -> 2997/100).
    std::optional<double> frames_per_second;
    // worldToCamera and worldToNDC: row-vector matrices (p' = p · M, as Imath), written as M44f.
    // Camera space is left-handed: x right, y up, z the viewing direction; NDC has (0, 0) at the
    // display window's top-left corner and (1, 1) at its bottom-right, z discarded.
    std::optional<Mat4d> world_to_camera, world_to_ndc;
    std::string cap_date;            // capDate: local time, "YYYY:MM:DD hh:mm:ss"; "" = none
    std::optional<float> utc_offset; // utcOffset: seconds, UTC = local time + utcOffset
    std::string owner;               // owner: the user who rendered the image; "" = none
};

} // namespace glint
