#pragma once
// A list of tuples of numbers (a mesh's vertices, normals, uvs, triangles, faces) read the same
// way whether yaml-cpp's nodes hold it or the fast reader packed it (fast_lists.h): validation
// asks for tuple i's number j and its place, and no per-number node is ever made. The messages
// are the ones read_vec3/read_number give for nodes, at the same file:line:col.
#include "glint/core/error.h"
#include "glint/scene/ir.h"

#include <cstddef>
#include <optional>
#include <string>

namespace glint {

class NumberTuples {
  public:
    // `list` must be a sequence (checked by the caller, with its own message).
    explicit NumberTuples(const ir::Node& list);

    std::size_t size() const { return m_size; }
    // Whether item i is a list, and its length (0 when it is not).
    bool is_list(std::size_t i) const;
    std::size_t length(std::size_t i) const;
    // Item i for "got ..." in messages ("a list of 2", "\"x\""), and its place.
    std::string describe(std::size_t i) const;
    SourceLoc loc(std::size_t i) const;
    SourceLoc loc(std::size_t i, std::size_t j) const;
    // Number j of tuple i (j < length(i)); a non-number is reported as read_number reports it,
    // under the subject `subject()` builds (only called then, or for yaml-cpp's nodes).
    template <class Subject>
    std::optional<double> number(std::size_t i, std::size_t j, Subject&& subject,
                                 Diagnostics& diagnostics) const {
        if (m_fast) return fast_value(i, j); // finite: the fast reader took only such
        return node_number(i, j, subject(), diagnostics);
    }
    // The text written for number j of tuple i, as an index's message quotes it (the fast reader
    // takes only plain decimal integers under the index keys, whose text is their value's).
    std::string text(std::size_t i, std::size_t j) const;

  private:
    double fast_value(std::size_t i, std::size_t j) const;
    std::optional<double> node_number(std::size_t i, std::size_t j, const std::string& subject,
                                      Diagnostics& diagnostics) const;

    const ir::Node& m_list;
    bool m_fast;
    std::size_t m_size, m_arity;
};

} // namespace glint
