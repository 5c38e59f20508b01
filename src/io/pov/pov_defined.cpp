// Whether an identifier is declared, for #ifdef, #ifndef and defined(): also of one element of an
// array, `#ifdef (Names[I])` (reference §3.3.2.6.2: "can be used to determine whether a specific
// element of an array has been assigned"; portfolio/html_gen.inc relies on it).
#include "pov_reader.h"

#include <cmath>

namespace glint::pov {

bool Reader::defined_reference() {
    const Token name = plain_next();
    if (name.kind != TokenKind::identifier)
        fail(name.loc, "expected an identifier, got " + name.describe());
    const Symbol* s = find(name.text);
    // Looked at without reading ahead, as the identifier's own ')' would run what follows it.
    const auto index_follows = [this] {
        if (!m_pushed.empty()) return m_pushed.back().is("[");
        const Frame& f = m_frames.back();
        return f.file->tokens[f.pos].is("[");
    };
    if (!index_follows()) return s != nullptr;
    const auto* array = s ? std::get_if<std::shared_ptr<Array>>(&s->value) : nullptr;
    if (s && !array) fail(name.loc, "\"" + name.text + "\" is not an array");
    std::vector<int> index;
    while (index_follows()) {
        next();
        index.push_back(static_cast<int>(std::floor(number() + 1e-9)));
        expect("]", "after the array index");
    }
    // An array that is not declared has no elements to ask about.
    if (!array) return false;
    const Array& a = **array;
    return !std::holds_alternative<std::monostate>(a.items[element_position(name, a, index)]);
}

} // namespace glint::pov
