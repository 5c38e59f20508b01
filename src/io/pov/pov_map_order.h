#pragma once
// A color_map whose entry values decrease somewhere. The manual asks for increasing values;
// POV-Ray 3.7.0.10 reads such a map anyway and its lookup behaves as a bisection that assumes
// order. Measured (gradient x, 64 pixels across one period, ambient 1, diffuse 0):
// - [0 black][0.5 white][0.4 red][1 blue]: v < 0.5 blends black→white over [0, 0.5], v > 0.5
//   blends red→blue over [0.4, 1] ((0.820, 0, 0.180) at v = 0.5078);
// - [0 black][0.6 white][0.3 red]: v < 0.3 blends black→white over [0, 0.6] (0.4817 at
//   v = 0.2891), v ≥ 0.3 is red;
// - [0 black][0.6 green][0.9 white][0.3 red][1 blue]: green→white over [0.6, 0.9] at
//   v = 0.6328, red→blue over [0.3, 1] at v = 0.9922 ((0.0112, 0, 0.9888)).
// All nine samples are the bisection: below the first value the first colour, from the last
// value on the last colour, else halve [lo, hi] (first and last index) keeping
// value[lo] <= v < value[hi], and blend lo→hi.
#include "pov_value.h"

#include <vector>

namespace glint::pov {

// The map in non-decreasing order that gives every v what POV-Ray's lookup of `map` gives
// (steps as two entries at one value); `map` itself when it is in order.
std::vector<MapEntry> color_map_in_order(const std::vector<MapEntry>& map);

} // namespace glint::pov
