#include "fast_lists.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string_view>
#include <vector>

namespace glint {

namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Whether `at` (an unquoted key, or a quoted key's opening quote) may begin a mapping key: it
// follows the start of its line (at `line`) after indentation and an optional "- ", or a flow
// map's `{` or `,`, with spaces or tabs between.
bool key_place(const std::string& text, std::size_t line, std::size_t at) {
    std::size_t i = at;
    while (i > line && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
    if (i == line) return true;
    const char before = text[i - 1];
    if (before == '{' || before == ',') return true;
    return before == '-' && (i - 1 == line || text[i - 2] == ' ' || text[i - 2] == '\t');
}

// Whether the unquoted key at `key`, on the line starting at `line`, may begin a mapping key
// here: in key_place's places, with no quote or comment before it on its line that could make it
// part of a string or a comment.
bool key_context(const std::string& text, std::size_t line, std::size_t key) {
    for (std::size_t i = line; i < key; ++i)
        if (text[i] == '"' || text[i] == '\'' || text[i] == '#' || text[i] == '|' || text[i] == '>')
            return false;
    return key_place(text, line, key);
}

// Whether the quoted key whose opening quote is at `quote` may begin a mapping key: in
// key_place's places, whatever comes earlier on its line. JSON, minified or not, writes many
// quoted keys and strings on one line, so a quote before the key says nothing. A "key" that is
// really inside a string or a comment (`"name": "x, \"vertices\": [[1, 2, 3]]"` is refused by
// its backslash, but `name: 'x, "vertices": [[1, 2, 3]]'` is not) has its list cut from inside
// that scalar or comment; the cut removes only digits, signs, dots, e, E, whitespace, commas and
// brackets, never a quote or a `#`, so the `[` stays inside it and yaml-cpp finds no sequence
// there: the list is not attached, and parse_yaml_text reads the text again without fast lists
// (FastLists::used).
bool quoted_key_context(const std::string& text, std::size_t line, std::size_t quote) {
    return key_place(text, line, quote);
}

// The packed numbers of one list (fast_lists.h's layout), written in place: the list's commas
// and brackets, counted first (count_list), give its sizes, so no vectors of its numbers are
// grown and then copied (with them, a mesh's load peaked at twice its packed lists).
struct Numbers {
    std::string packed;
    std::size_t capacity = 0, tuple_capacity = 0; // numbers and tuples the counts allow
    std::size_t count = 0, tuples = 0, arity = 0; // read so far; arity 0: a flat list

    Numbers(std::size_t numbers, std::size_t tuple_count)
        : packed(8 + 16 * numbers + 8 * tuple_count, '\0'), capacity(numbers),
          tuple_capacity(tuple_count) {}

    template <class T> void put(std::size_t at, T v) {
        std::memcpy(packed.data() + at, &v, sizeof v);
    }
    bool add(double value, int line, int column) {
        if (count == capacity) return false;
        put(8 + 8 * count, value);
        put(8 + 8 * capacity + 4 * count, static_cast<std::uint32_t>(line));
        put(8 + 12 * capacity + 4 * count, static_cast<std::uint32_t>(column));
        ++count;
        return true;
    }
    bool add_tuple(int line, int column) {
        if (tuples == tuple_capacity) return false;
        put(8 + 16 * capacity + 4 * tuples, static_cast<std::uint32_t>(line));
        put(8 + 16 * capacity + 4 * tuple_capacity + 4 * tuples,
            static_cast<std::uint32_t>(column));
        ++tuples;
        return true;
    }
    // Writes the header once the list is read; false unless it held what was counted.
    bool finish() {
        if (count != capacity || tuples != tuple_capacity) return false;
        put(0, static_cast<std::uint32_t>(arity));
        put(4, static_cast<std::uint32_t>(arity ? tuples : count));
        return true;
    }
};

// Counts the commas and `[` of the list whose `[` is at `open`, up to its `]`: a list the reader
// takes has commas + 1 numbers (flat, or in tuples: "[[1, 2], [3, 4]]" has 3 commas) and one `[`
// per tuple besides its own. False at a character no number, bracket, comma or space has (the
// reader would not take the list), or at the end of the text.
bool count_list(const std::string& text, std::size_t open, std::size_t& commas,
                std::size_t& opens) {
    // A class per byte: one table load a character (a chain of comparisons cost twice as many
    // instructions, 17 % of a mesh's load).
    enum : unsigned char { other, plain, open_bracket, close_bracket, comma };
    static const auto classes = [] {
        std::array<unsigned char, 256> t{};
        for (const char c : std::string_view("0123456789+-.eE \t\r\n"))
            t[static_cast<unsigned char>(c)] = plain;
        t['['] = open_bracket;
        t[']'] = close_bracket;
        t[','] = comma;
        return t;
    }();
    int depth = 0;
    for (std::size_t i = open; i < text.size(); ++i) {
        switch (classes[static_cast<unsigned char>(text[i])]) {
        case plain:
            break;
        case open_bracket:
            ++depth;
            ++opens;
            break;
        case close_bracket:
            if (--depth == 0) return true;
            break;
        case comma:
            ++commas;
            break;
        default:
            return false;
        }
    }
    return false;
}

// An index as the index keys allow it (fast_lists.h): 1 to 15 decimal digits, no leading zero.
bool plain_index(const char* begin, const char* end) {
    const std::size_t n = static_cast<std::size_t>(end - begin);
    if (n == 0 || n > 15 || (n > 1 && *begin == '0')) return false;
    for (const char* c = begin; c != end; ++c)
        if (*c < '0' || *c > '9') return false;
    return true;
}

// A cursor over the text that counts lines and columns as yaml-cpp does (1-based, a byte a
// column).
struct Cursor {
    const std::string& text;
    std::size_t i;
    int line, column;

    void skip_space() {
        while (i < text.size() && is_space(text[i])) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
            ++i;
        }
    }
    bool at(char c) const { return i < text.size() && text[i] == c; }
    void step() {
        ++i;
        ++column;
    }
};

// One number at the cursor, recorded in `out`; false when it is not one the reader takes.
bool parse_number(Cursor& c, bool index, Numbers& out) {
    std::size_t end = c.i;
    while (end < c.text.size() && !is_space(c.text[end]) && c.text[end] != ',' &&
           c.text[end] != ']')
        ++end;
    const char* begin = c.text.data() + c.i;
    const char* stop = c.text.data() + end;
    double value = 0.0;
    if (index) {
        if (!plain_index(begin, stop)) return false;
        // At most 15 digits: exactly the double from_chars would give.
        std::uint64_t v = 0;
        for (const char* d = begin; d != stop; ++d) v = 10 * v + std::uint64_t(*d - '0');
        value = static_cast<double>(v);
    } else {
        if (*begin == '+') ++begin; // YAML allows an explicit plus sign (as read_number does)
        const auto r = std::from_chars(begin, stop, value);
        if (r.ec != std::errc() || r.ptr != stop || !std::isfinite(value)) return false;
    }
    if (!out.add(value, c.line, c.column)) return false;
    c.column += static_cast<int>(end - c.i);
    c.i = end;
    return true;
}

// The items of the list whose `[` the cursor is just past, up to and including its `]`:
// numbers, or (tuples) lists of numbers, separated by commas; false when it is not a list the
// reader takes ("[1, ]", "[, 1]", "[1 2]" and an empty tuple are left to yaml-cpp).
bool parse_items(Cursor& c, bool tuples, bool index, Numbers& out) {
    bool first = true;
    while (true) {
        c.skip_space();
        if (c.at(']')) {
            if (!first) return false; // a trailing comma
            c.step();
            return true;
        }
        if (tuples) {
            if (!c.at('[')) return false;
            if (!out.add_tuple(c.line, c.column)) return false;
            c.step();
            const std::size_t before = out.count;
            if (!parse_items(c, false, index, out)) return false;
            const std::size_t length = out.count - before;
            if (length == 0) return false;
            if (out.arity == 0) out.arity = length;
            if (length != out.arity) return false;
        } else if (!parse_number(c, index, out)) {
            return false;
        }
        c.skip_space();
        if (c.at(']')) {
            c.step();
            return true;
        }
        if (!c.at(',')) return false;
        c.step();
        first = false;
    }
}

// Parses the flow list whose `[` is at `open`; returns the index of its `]`, or npos (and
// leaves `out` unspecified) when it is not a list the reader takes in `form`.
std::size_t parse_list(const std::string& text, std::size_t open, int line, int column,
                       FastListForm form, Numbers& out) {
    Cursor c{text, open + 1, line, column};
    const bool tuples = form != FastListForm::flat;
    if (!parse_items(c, tuples, form == FastListForm::index_tuples, out)) return std::string::npos;
    return c.i - 1;
}

// The keys the reader looks for, each with where it was last found.
constexpr const char* k_keys[] = {"centers", "radii",   "vertices", "triangles",
                                  "faces",   "normals", "uvs"};
constexpr std::size_t k_key_count = sizeof k_keys / sizeof k_keys[0];

} // namespace

std::string take_fast_lists(const std::string& text, FastLists& lists, const StopToken* stop) {
    std::string out;
    std::size_t copied = 0;
    // One pass in text order over both keys, tracking line numbers as we go.
    int line = 1;
    std::size_t line_start = 0, scanned = 0;
    std::size_t pos = 0;
    int shift_line = 0, shift = 0; // the cut text's columns on shift_line are `shift` less
    int removed = 0;               // newlines cut so far
    // Each key's next occurrence, found again only once passed: one scan of the text per key,
    // not one per list (a file of many meshes has many).
    std::size_t next[k_key_count];
    for (std::size_t k = 0; k < k_key_count; ++k) next[k] = text.find(k_keys[k]);
    while (true) {
        std::size_t which = 0;
        for (std::size_t k = 0; k < k_key_count; ++k) {
            if (next[k] < pos) next[k] = text.find(k_keys[k], pos);
            if (next[k] < next[which]) which = k;
        }
        const std::size_t key = next[which];
        if (key == std::string::npos) break;
        const std::size_t key_len = std::strlen(k_keys[which]);
        const FastListForm form = fast_list_form(k_keys[which]);
        pos = key + key_len;
        // A key quoted as JSON writes it ("vertices", or 'vertices'): the quote right before the
        // name and the same quote right after it, nothing else between (fast_lists.h).
        const bool quoted = key > 0 && (text[key - 1] == '"' || text[key - 1] == '\'') &&
                            pos < text.size() && text[pos] == text[key - 1];
        for (; scanned < key; ++scanned)
            if (text[scanned] == '\n') {
                ++line;
                line_start = scanned + 1;
            }
        std::size_t i = quoted ? pos + 1 : pos;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= text.size() || text[i] != ':') continue;
        ++i;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= text.size() || text[i] != '[') continue;
        if (quoted ? !quoted_key_context(text, line_start, key - 1)
                   : !key_context(text, line_start, key))
            continue;
        const int column = static_cast<int>(i - line_start) + 1;
        std::size_t commas = 0, opens = 0;
        if (!count_list(text, i, commas, opens)) continue;
        // 16 bytes a number and 8 a tuple, as Numbers packs them (fast_lists.h).
        if (stop)
            stop->reserve(8 + 16 * static_cast<long long>(commas + 1) +
                          8 * static_cast<long long>(opens - 1));
        Numbers list(commas + 1, opens - 1);
        const std::size_t close = parse_list(text, i, line, column + 1, form, list);
        if (close == std::string::npos) continue;
        if (list.count == 0) continue; // "[]": nothing to gain, and "" means no fast list
        if (!list.finish()) continue;  // not what was counted: not a list the reader takes
        // Cut the items and their newlines, keep the brackets: yaml-cpp sees an empty list where
        // the `[` was, and FastLists::locate maps its marks back (yaml-cpp spent about 600
        // instructions on each blank line a kept newline left, a quarter of a mesh's load).
        out.append(text, copied, i + 1 - copied);
        const int open_line_cut = line - removed;
        const int open_cut = column - (shift_line == line ? shift : 0); // `[` in the cut text
        int close_line = line;
        std::size_t last_start = std::string::npos;
        for (const char *k = text.data() + i + 1, *end = text.data() + close;
             (k = static_cast<const char*>(std::memchr(k, '\n', std::size_t(end - k))));) {
            ++close_line;
            last_start = static_cast<std::size_t>(k - text.data()) + 1;
            ++k;
        }
        const int close_cut = open_cut + 1;
        const int close_file = last_start == std::string::npos
                                   ? column + static_cast<int>(close - i)
                                   : static_cast<int>(close - last_start) + 1;
        out += ']';
        copied = close + 1;
        removed += close_line - line;
        shift_line = close_line;
        shift = close_file - close_cut;
        lists.shifts[open_line_cut].push_back({close_cut + 1, close_line, shift});
        lists.removed[open_line_cut] = removed;
        lists.at.emplace(std::make_pair(line, column), std::move(list.packed));
        pos = close;
    }
    if (lists.at.empty()) return text;
    out.append(text, copied, std::string::npos);
    return out;
}

std::pair<int, int> FastLists::locate(int line, int column) const {
    // A cut line starts on the file's line `line` plus the newlines cut from lists opened on
    // earlier cut lines; after a list's `]` it goes on as the line of the list's `]` did.
    int file_line = line, file_column = column;
    const auto before = removed.lower_bound(line);
    if (before != removed.begin()) file_line += std::prev(before)->second;
    const auto it = shifts.find(line);
    if (it == shifts.end()) return {file_line, file_column};
    for (const Shift& s : it->second)
        if (column >= s.from) { // in order of the line: the last one passed counts
            file_line = s.line;
            file_column = column + s.add;
        }
    return {file_line, file_column};
}

FastListForm fast_list_form(const std::string& key) {
    if (key == "centers" || key == "radii") return FastListForm::flat;
    if (key == "vertices" || key == "normals" || key == "uvs") return FastListForm::tuples;
    if (key == "triangles" || key == "faces") return FastListForm::index_tuples;
    return FastListForm::none;
}

} // namespace glint
