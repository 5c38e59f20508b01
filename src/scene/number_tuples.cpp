#include "number_tuples.h"

#include "fast_lists.h"
#include "object_reader.h"

#include <charconv>
#include <cmath>

namespace glint {

NumberTuples::NumberTuples(const ir::Node& list)
    : m_list(list), m_fast(is_fast_list(list)),
      m_size(m_fast ? fast_list_size(list) : list.items.size()),
      m_arity(m_fast ? fast_list_arity(list) : 0) {}

bool NumberTuples::is_list(std::size_t i) const {
    // A flat fast list (arity 0) holds numbers, not tuples.
    return m_fast ? m_arity != 0 : m_list.items[i]->kind == ir::NodeKind::sequence;
}

std::size_t NumberTuples::length(std::size_t i) const {
    if (m_fast) return m_arity;
    const ir::Node& t = *m_list.items[i];
    return t.kind == ir::NodeKind::sequence ? t.items.size() : 0;
}

std::string NumberTuples::describe(std::size_t i) const {
    if (!m_fast) return m_list.items[i]->describe();
    if (m_arity == 0) return "a number"; // never asked: the reader packs tuples for these keys
    return "a list of " + std::to_string(m_arity);
}

SourceLoc NumberTuples::loc(std::size_t i) const {
    if (!m_fast) return m_list.items[i]->loc;
    return m_arity ? fast_tuple_loc(m_list, i) : fast_list_loc(m_list, i);
}

SourceLoc NumberTuples::loc(std::size_t i, std::size_t j) const {
    return m_fast ? fast_list_loc(m_list, i * m_arity + j) : m_list.items[i]->items[j]->loc;
}

std::string NumberTuples::text(std::size_t i, std::size_t j) const {
    if (!m_fast) return m_list.items[i]->items[j]->scalar;
    // At most 15 digits (fast_lists.h): exact in a double and in an unsigned long long.
    return std::to_string(static_cast<unsigned long long>(fast_value(i, j)));
}

double NumberTuples::fast_value(std::size_t i, std::size_t j) const {
    return fast_list_value(m_list, i * m_arity + j);
}

std::optional<double> NumberTuples::node_number(std::size_t i, std::size_t j,
                                                const std::string& subject,
                                                Diagnostics& diagnostics) const {
    return read_number(*m_list.items[i]->items[j], subject, diagnostics);
}

} // namespace glint
