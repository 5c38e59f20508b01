#include "fast_lists.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace glint {

namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Whether the key starting at `key` may begin a mapping key here: after the line's indentation
// (and "- "), or after `{` / `,` of a flow map, with no quote or comment before it on its line
// that could make it part of a string or a comment.
bool key_context(const std::string& text, std::size_t key) {
    std::size_t line = text.rfind('\n', key == 0 ? 0 : key - 1);
    line = (line == std::string::npos || key == 0) ? 0 : line + 1;
    for (std::size_t i = line; i < key; ++i)
        if (text[i] == '"' || text[i] == '\'' || text[i] == '#' || text[i] == '|' || text[i] == '>')
            return false;
    std::size_t i = key;
    while (i > line && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
    if (i == line) return true;
    const char before = text[i - 1];
    if (before == '{' || before == ',') return true;
    return before == '-' && (i - 1 == line || text[i - 2] == ' ' || text[i - 2] == '\t');
}

struct Numbers {
    std::vector<double> values;
    std::vector<std::uint32_t> lines, columns;
};

std::string pack(const Numbers& n) {
    const std::size_t count = n.values.size();
    std::string out(16 * count, '\0');
    std::memcpy(out.data(), n.values.data(), 8 * count);
    std::memcpy(out.data() + 8 * count, n.lines.data(), 4 * count);
    std::memcpy(out.data() + 12 * count, n.columns.data(), 4 * count);
    return out;
}

// Parses the flow list whose `[` is at `open`; returns the index of its `]`, or npos (and
// leaves `out` unspecified) when it is not a plain list of numbers.
std::size_t parse_list(const std::string& text, std::size_t open, int line, int column,
                       Numbers& out) {
    std::size_t i = open + 1;
    bool want_item = true, first = true;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            column = 1;
            ++i;
            continue;
        }
        if (is_space(c)) {
            ++column;
            ++i;
            continue;
        }
        if (c == ']') return (want_item && !first) ? std::string::npos : i; // no "[1, ]"
        if (c == ',') {
            if (want_item) return std::string::npos; // "[, 1]" or "[1,, 2]"
            want_item = true;
            ++column;
            ++i;
            continue;
        }
        if (!want_item) return std::string::npos; // "1 2": not a YAML list of two numbers
        std::size_t end = i;
        while (end < text.size() && !is_space(text[end]) && text[end] != ',' && text[end] != ']')
            ++end;
        const char* begin = text.data() + i;
        if (*begin == '+') ++begin; // YAML allows an explicit plus sign (as read_number does)
        double value = 0.0;
        const auto r = std::from_chars(begin, text.data() + end, value);
        if (r.ec != std::errc() || r.ptr != text.data() + end || !std::isfinite(value))
            return std::string::npos;
        out.values.push_back(value);
        out.lines.push_back(static_cast<std::uint32_t>(line));
        out.columns.push_back(static_cast<std::uint32_t>(column));
        column += static_cast<int>(end - i);
        i = end;
        want_item = false;
        first = false;
    }
    return std::string::npos;
}

} // namespace

std::string take_fast_lists(const std::string& text, FastLists& lists) {
    std::string out;
    std::size_t copied = 0;
    // One pass in text order over both keys, tracking line numbers as we go.
    int line = 1;
    std::size_t line_start = 0, scanned = 0;
    std::size_t pos = 0;
    int shift_line = 0, shift = 0; // the cut text's columns on shift_line are `shift` less
    while (true) {
        const std::size_t a = text.find("centers", pos), b = text.find("radii", pos);
        const std::size_t key = std::min(a, b);
        if (key == std::string::npos) break;
        const std::size_t key_len = key == a ? 7 : 5;
        pos = key + key_len;
        for (; scanned < key; ++scanned)
            if (text[scanned] == '\n') {
                ++line;
                line_start = scanned + 1;
            }
        std::size_t i = pos;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= text.size() || text[i] != ':') continue;
        ++i;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= text.size() || text[i] != '[' || !key_context(text, key)) continue;
        const int column = static_cast<int>(i - line_start) + 1;
        Numbers list;
        const std::size_t close = parse_list(text, i, line, column + 1, list);
        if (close == std::string::npos) continue;
        if (list.values.empty()) continue; // "[]": nothing to gain, and "" means no fast list
        // Cut the items, keep the brackets, the newlines and the last line's indentation:
        // yaml-cpp sees an empty list at the same line, and later lines are untouched.
        out.append(text, copied, i + 1 - copied);
        const int open_cut = column - (shift_line == line ? shift : 0); // `[` in the cut text
        int close_line = line;
        std::size_t last_start = std::string::npos;
        for (std::size_t k = i + 1; k < close; ++k)
            if (text[k] == '\n') {
                out += '\n';
                ++close_line;
                last_start = k + 1;
            }
        int close_cut = open_cut + 1, close_file = column + static_cast<int>(close - i);
        if (last_start != std::string::npos) {
            std::size_t indent = last_start;
            while (indent < close && (text[indent] == ' ' || text[indent] == '\t')) ++indent;
            out.append(text, last_start, indent - last_start);
            close_cut = static_cast<int>(indent - last_start) + 1;
            close_file = static_cast<int>(close - last_start) + 1;
        }
        out += ']';
        copied = close + 1;
        shift_line = close_line;
        shift = close_file - close_cut;
        lists.shifts[close_line].push_back({close_cut + 1, shift});
        lists.at.emplace(std::make_pair(line, column), pack(list));
        pos = close;
    }
    if (lists.at.empty()) return text;
    out.append(text, copied, std::string::npos);
    return out;
}

std::pair<int, int> FastLists::locate(int line, int column) const {
    const auto it = shifts.find(line);
    if (it == shifts.end()) return {line, column};
    int add = 0;
    for (const Shift& s : it->second)
        if (column >= s.from) add = s.add; // in order of the line: the last one passed counts
    return {line, column + add};
}

bool is_fast_list(const ir::Node& node) {
    return node.kind == ir::NodeKind::sequence && !node.scalar.empty();
}

std::size_t fast_list_size(const ir::Node& node) {
    return node.scalar.size() / 16;
}

double fast_list_value(const ir::Node& node, std::size_t k) {
    double v = 0.0;
    std::memcpy(&v, node.scalar.data() + 8 * k, 8);
    return v;
}

SourceLoc fast_list_loc(const ir::Node& node, std::size_t k) {
    const std::size_t n = fast_list_size(node);
    std::uint32_t line = 0, column = 0;
    std::memcpy(&line, node.scalar.data() + 8 * n + 4 * k, 4);
    std::memcpy(&column, node.scalar.data() + 12 * n + 4 * k, 4);
    return SourceLoc{node.loc.file, static_cast<int>(line), static_cast<int>(column)};
}

} // namespace glint
