#pragma once
// Fast lists: the flow lists of plain numbers under `centers:` and `radii:` (the spheres shape),
// read straight from the YAML text instead of through yaml-cpp, which builds a node of a few
// hundred bytes per number (issue 15: 8.5 KB and 52 µs per sphere). yaml-cpp then parses the
// text with those lists cut to `[]`, their newlines too (FastLists::locate maps every mark of
// the cut text back to the file's line and column), and the loader attaches each list to the
// empty sequence yaml-cpp found at its `[`. Cut, not blanked with spaces: yaml-cpp scanned 47 MB
// of spaces of a million spheres in about 4 s, and about 600 instructions per blank line.
//
// Issue 17 extends them to the mesh keys `vertices`, `normals`, `uvs` (lists of equal-length
// tuples of numbers, `[[x, y, z], ...]`) and `triangles`, `faces` (the same, of vertex indices):
// 1.2 KB and 22 µs a triangle through yaml-cpp and the IR; and then to keys quoted as JSON
// writes them (below): a one-line JSON mesh of 1e6 triangles took 13.8 s and 1.7 GB to check.
//
// In the IR such a list is a sequence node without items whose `scalar` (unused by sequences)
// holds the numbers packed: a header (the tuple length, 0 for a flat list, and the item count),
// n doubles, then n 32-bit lines and n 32-bit columns, and for tuples each tuple's `[` line and
// column: 16 bytes a number and 8 a tuple where yaml-cpp and the IR spent about 500 a number.
// Read it only through the functions below; materialise_fast_list() turns it back into items
// for code that edits the IR (--set overrides).
//
// The reader takes a list only when it is sure: the key follows the start of a line (after
// indentation and an optional "- "), a `{` or a `,` with no quote or `#` earlier on its line,
// or (issue 17, JSON) the key is quoted, `"vertices"` or `'vertices'` exactly (no escapes, the
// closing quote right after the name), and its opening quote follows one of those places with
// anything earlier on the line (JSON writes many strings on a line, minified all of them; a
// quoted "key" that was really inside a string or comment has its list cut from inside a
// scalar, is attached to no node, and parse_yaml_text reads the file again without fast lists);
// then spaces or tabs, `:`, spaces or tabs and the list's `[`; and every item is a number
// std::from_chars reads whole and finite (under the index keys: plain decimal digits without a
// leading zero, at most 15, so that the double is the integer and its shortest text is the text
// written, as the messages quote it), separated by commas and whitespace, and for tuples every
// tuple has as many numbers as the first. Anything else (a comment, a deeper list, a quoted or
// non-numeric item, "1.5" or "-1" as an index, tuples of mixed lengths) leaves the list to
// yaml-cpp, whose nodes and errors are then the usual ones.
#include "glint/core/stop.h"
#include "glint/scene/ir.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glint {

struct FastLists {
    // By the 1-based line and column of the list's `[`, as yaml-cpp marks the sequence: the
    // packed numbers for the node's `scalar`.
    std::map<std::pair<int, int>, std::string> at;
    std::size_t used = 0; // lists attached to a node; fewer than at.size(): do not trust them
    // Where the cutting moved the text after a list's `]`, by the cut text's line: a mark at or
    // right of column `from` was on the file's line `line`, `add` columns further right.
    struct Shift {
        int from, line, add;
    };
    std::map<int, std::vector<Shift>> shifts;
    // By the cut text's line of a list's `[`: the newlines cut up to and including that line's
    // lists (a line after it is that many further down in the file).
    std::map<int, int> removed;

    // The file's line and column of a 1-based position in the cut text.
    std::pair<int, int> locate(int line, int column) const;
};

// Reads the fast lists of `text` into `lists` and returns the text with them blanked. `stop`
// (may be null) is asked for each list's packed size before it is allocated (--max-memory).
std::string take_fast_lists(const std::string& text, FastLists& lists,
                            const StopToken* stop = nullptr);

// Whether `key` is one whose flow lists the reader takes, and as what.
enum class FastListForm { none, flat, tuples, index_tuples };
FastListForm fast_list_form(const std::string& key);

// Whether a node is a fast list; its items (numbers of a flat list, tuples otherwise); the
// length of its tuples (0: a flat list); number k's value and place in the file (numbers are
// counted through the tuples: tuple i's number j is number i * arity + j); tuple i's `[`.
bool is_fast_list(const ir::Node& node);
std::size_t fast_list_size(const ir::Node& node);
std::size_t fast_list_arity(const ir::Node& node);
double fast_list_value(const ir::Node& node, std::size_t k);
SourceLoc fast_list_loc(const ir::Node& node, std::size_t k);
SourceLoc fast_tuple_loc(const ir::Node& node, std::size_t i);

// Replaces a fast list's packed numbers by the items yaml-cpp would have made (each number's
// text the shortest that reads back to it, which for an index is the text written).
void materialise_fast_list(ir::Node& node);

} // namespace glint
