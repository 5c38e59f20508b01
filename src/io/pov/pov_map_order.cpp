#include "pov_map_order.h"

#include <algorithm>

namespace glint::pov {

namespace {

// The entries POV-Ray blends at v: (lo, hi) with weight w of hi (pov_map_order.h).
struct Blend {
    std::size_t lo = 0, hi = 0;
};

Blend lookup(const std::vector<MapEntry>& m, double v) {
    const std::size_t last = m.size() - 1;
    if (v < m[0].value) return {0, 0};
    if (v >= m[last].value) return {last, last};
    std::size_t lo = 0, hi = last;
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        (m[mid].value <= v ? lo : hi) = mid;
    }
    return {lo, hi};
}

MapEntry at(const std::vector<MapEntry>& m, const Blend& b, double v) {
    MapEntry e = m[b.lo];
    e.value = v;
    if (b.hi == b.lo) return e;
    const double w = (v - m[b.lo].value) / (m[b.hi].value - m[b.lo].value);
    for (int k = 0; k < 5; ++k)
        e.color.c[k] = (1.0 - w) * m[b.lo].color.c[k] + w * m[b.hi].color.c[k];
    return e;
}

} // namespace

std::vector<MapEntry> color_map_in_order(const std::vector<MapEntry>& map) {
    const auto by_value = [](const MapEntry& a, const MapEntry& b) { return a.value < b.value; };
    if (std::is_sorted(map.begin(), map.end(), by_value)) return map;
    // The lookup is linear in v between two consecutive distinct entry values (its comparisons
    // change only there): each such interval becomes its two end entries.
    std::vector<double> cuts;
    for (const MapEntry& e : map) cuts.push_back(e.value);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<MapEntry> out;
    out.push_back(at(map, lookup(map, cuts.front() - 1.0), cuts.front()));
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const Blend b = lookup(map, 0.5 * (cuts[k] + cuts[k + 1]));
        out.push_back(at(map, b, cuts[k]));
        out.push_back(at(map, b, cuts[k + 1]));
    }
    out.push_back(at(map, lookup(map, cuts.back()), cuts.back()));
    // Drop entries that repeat their neighbour exactly.
    std::vector<MapEntry> kept;
    for (const MapEntry& e : out)
        if (kept.empty() || kept.back().value != e.value ||
            !std::equal(e.color.c.begin(), e.color.c.end(), kept.back().color.c.begin()))
            kept.push_back(e);
    return kept;
}

} // namespace glint::pov
