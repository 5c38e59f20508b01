// POV-Ray's built-in colour maps. The reference manual (§3.4.7 and each pattern's section) names
// only their look ("wood … a light and dark brown pattern with sharp transitions"); the entries
// were read off POV-Ray 3.7.0.10 renders (+FE) of each pattern without a map next to the same
// pattern through color_map { [0 rgb 0] [1 rgb 1] } (value against colour), then confirmed:
// the pattern with these entries written out renders identically to the pattern without a map
// (oiiotool --diff: PASS at ambient 1, 256×256, and at ambient 1000, where half floats resolve
// 0.1333 from 2/15 and 0.333 from 1/3; wood also rotated, marble also turbulent, bozo and
// agate at frequency 3 so that their values span [0, 1]). `spotted` and `bumps`, though bozo's
// noise, use black → white (measured the same way).
#include "pov_default_maps.h"

#include <map>

namespace glint::pov {

namespace {

MapEntry entry(double value, double r, double g, double b) {
    MapEntry e;
    e.value = value;
    e.color = Vector{{r, g, b, 0.0, 0.0}, 5, true};
    return e;
}

const std::map<std::string, std::vector<MapEntry>> k_maps = {
    // "brown and white … smooth transitions"
    {"agate",
     {entry(0.0, 1, 1, 1), entry(0.5, 0.95, 0.75, 0.5), entry(0.5, 0.9, 0.7, 0.5),
      entry(0.6, 0.9, 0.7, 0.4), entry(0.6, 1, 0.7, 0.4), entry(1.0, 0.6, 0.3, 0)}},
    // "green, blue, red and white … sharp transitions"
    {"bozo",
     {entry(0.0, 1, 1, 1), entry(0.4, 1, 1, 1), entry(0.4, 0, 1, 0), entry(0.6, 0, 1, 0),
      entry(0.6, 0, 0, 1), entry(0.8, 0, 0, 1), entry(0.8, 1, 0, 0), entry(1.0, 1, 0, 0)}},
    // "red, black and white … smooth and sharp transitions"
    {"marble",
     {entry(0.0, 0.9, 0.8, 0.8), entry(0.9, 0.9, 0.08, 0.08), entry(0.9, 0, 0, 0),
      entry(1.0, 0, 0, 0)}},
    // "yellow, magenta and cyan … smooth transitions"
    {"radial",
     {entry(0.0, 0, 1, 1), entry(0.333, 1, 1, 0), entry(0.666, 1, 0, 1), entry(1.0, 0, 1, 1)}},
    // "light and dark brown … sharp transitions"
    {"wood",
     {entry(0.0, 0.666, 0.312, 0.2), entry(0.6, 0.666, 0.312, 0.2), entry(0.6, 0.4, 0.1333, 0.066),
      entry(1.0, 0.4, 0.1333, 0.066)}},
};

} // namespace

const std::vector<MapEntry>* default_color_map(const std::string& keyword) {
    auto it = k_maps.find(keyword);
    return it == k_maps.end() ? nullptr : &it->second;
}

} // namespace glint::pov
