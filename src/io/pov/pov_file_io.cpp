#include "pov_file_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::pov {

namespace {

// A token of a data file by its kind: the text of a file that may not be SDL is not quoted
// (the reader's rule for includes, pov_reader.cpp); punctuation says nothing about a file.
std::string kind_of(const Token& t) {
    switch (t.kind) {
    case TokenKind::number:
        return "a number";
    case TokenKind::string:
        return "a string";
    case TokenKind::identifier:
        return "a word";
    case TokenKind::punct:
        return "'" + t.text + "'";
    case TokenKind::directive:
        return "a '#' directive";
    case TokenKind::end:
        break;
    }
    return "the end of the file";
}

std::string g_format(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace

bool DataReader::at_end() const {
    if (at().kind != TokenKind::end) return false;
    if (m_error) throw Error(ErrorKind::scene, m_error->loc, m_error->message);
    return true;
}

DataReader DataReader::of_text(const std::string& text, const std::string& path, bool shown) {
    try {
        return DataReader(tokenize(text, path), std::nullopt);
    } catch (const Error& e) {
        Diagnostic d = e.diagnostics().at(0);
        if (!shown)
            d.message = "#read: data file \"" + path +
                        "\": not POV-Ray data as far as glint can read it (its text is not shown)";
        // The byte offset of the error: the lexer counts lines from 1 and bytes in a line from 1.
        std::size_t offset = 0;
        for (int line = 1; line < d.loc.line && offset < text.size(); ++offset)
            if (text[offset] == '\n') ++line;
        offset =
            std::min(text.size(), offset + static_cast<std::size_t>(std::max(0, d.loc.column - 1)));
        try {
            return DataReader(tokenize(text.substr(0, offset), path), d);
        } catch (const Error&) {
            // Cut inside a token the lexer began earlier: nothing before it is read either.
            return DataReader(tokenize("", path), d);
        }
    }
}

void DataReader::malformed(const Token& t, const std::string& expected) const {
    throw Error(ErrorKind::scene, t.loc,
                "#read: data file \"" + m_file->path + "\": expected " + expected + ", got " +
                    kind_of(t));
}

double DataReader::signed_number() {
    double sign = 1.0;
    if (at().is("-") || at().is("+")) {
        if (at().is("-")) sign = -1.0;
        ++m_pos;
    }
    if (at().kind != TokenKind::number) malformed(at(), "a float");
    return sign * m_file->tokens[m_pos++].number;
}

std::optional<Value> DataReader::next() {
    if (m_ended || at_end()) {
        m_ended = true;
        return std::nullopt;
    }
    Value v;
    const Token& first = at();
    if (first.kind == TokenKind::string) {
        v = first.text;
        ++m_pos;
    } else if (first.is("<")) {
        ++m_pos;
        Vector vec;
        vec.size = 0;
        for (;;) {
            vec.c[static_cast<std::size_t>(vec.size++)] = signed_number();
            if (at().is(">")) break;
            if (!at().is(",")) malformed(at(), "',' or '>' in the vector");
            if (vec.size == 5) malformed(at(), "'>' after at most 5 components");
            ++m_pos;
        }
        if (vec.size < 2) malformed(at(), "a vector of 2 to 5 components");
        ++m_pos;
        v = vec;
    } else if (first.kind == TokenKind::number || first.is("-") || first.is("+")) {
        v = signed_number();
    } else {
        malformed(first, "a float, a vector or a string");
    }
    if (at().is(","))
        ++m_pos;
    else if (at_end())
        m_ended = true;
    else
        // POV-Ray 3.7 drops the token here and reads on (measured: "1 2 3" reads 1, then 3);
        // glint refuses instead of losing a value.
        malformed(at(), "',' after the item");
    return v;
}

std::optional<BinaryWord> binary_word(const std::string& k) {
    static const std::map<std::string, BinaryWord> words{
        {"uint8", {1, false, false}},   {"sint8", {1, true, false}},
        {"uint16be", {2, false, true}}, {"uint16le", {2, false, false}},
        {"sint16be", {2, true, true}},  {"sint16le", {2, true, false}},
        {"sint32be", {4, true, true}},  {"sint32le", {4, true, false}}};
    if (auto it = words.find(k); it != words.end()) return it->second;
    return std::nullopt;
}

std::optional<std::string> written_text(const Value& v) {
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    if (const auto* d = std::get_if<double>(&v)) return g_format(*d);
    if (const auto* vec = std::get_if<Vector>(&v)) {
        // POV-Ray 3.7 refuses colours here ("Expected 'string', colour identifier found").
        if (vec->color) return std::nullopt;
        std::string out = "<";
        for (int i = 0; i < vec->size; ++i)
            out += (i ? "," : "") + g_format(vec->c[static_cast<std::size_t>(i)]);
        return out + "> ";
    }
    return std::nullopt;
}

std::optional<std::string> written_binary(const Value& v, const BinaryWord& w) {
    std::vector<double> values;
    if (const auto* d = std::get_if<double>(&v)) values.push_back(*d);
    if (const auto* vec = std::get_if<Vector>(&v))
        for (int i = 0; i < vec->size; ++i) values.push_back(vec->c[static_cast<std::size_t>(i)]);
    if (values.empty()) return std::nullopt;
    const int bits = 8 * w.bytes;
    const double lo = w.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
    const double hi = w.is_signed ? std::ldexp(1.0, bits - 1) - 1 : std::ldexp(1.0, bits) - 1;
    std::string out;
    for (double x : values) {
        // NaN has no nearest integer; it writes 0.
        const double r = std::isnan(x) ? 0.0 : std::clamp(std::round(x), lo, hi);
        // Two's complement of the rounded value in `bits` bits.
        const auto u = static_cast<std::uint32_t>(static_cast<std::int64_t>(r));
        for (int b = 0; b < w.bytes; ++b) {
            const int shift = 8 * (w.big_endian ? w.bytes - 1 - b : b);
            out += static_cast<char>((u >> shift) & 0xffu);
        }
    }
    return out;
}

void FileTable::open_for_writing(const std::string& handle, const std::string& name, OpenMode mode,
                                 const SourceLoc& at) {
    auto it = std::find_if(m_written.begin(), m_written.end(),
                           [&](const Written& w) { return w.name == name; });
    if (it == m_written.end())
        m_written.push_back(Written{name, at, {}});
    else if (mode == OpenMode::write) {
        m_bytes -= it->text.size();
        it->text.clear();
    }
    m_closed_at_end.erase(handle);
    m_open[handle] = Open{mode, name, at, std::nullopt};
}

void FileTable::open_for_reading(const std::string& handle, const std::string& name,
                                 DataReader reader, const SourceLoc& at) {
    m_closed_at_end.erase(handle);
    m_open[handle] = Open{OpenMode::read, name, at, std::move(reader)};
}

FileTable::Open* FileTable::find(const std::string& handle) {
    auto it = m_open.find(handle);
    return it == m_open.end() ? nullptr : &it->second;
}

void FileTable::close_at_end(const std::string& handle, const SourceLoc& read_at) {
    if (auto it = m_open.find(handle); it != m_open.end()) {
        m_closed_at_end[handle] = ClosedAtEnd{it->second.name, read_at};
        m_open.erase(it);
    }
}

const FileTable::ClosedAtEnd* FileTable::closed_at_end(const std::string& handle) const {
    auto it = m_closed_at_end.find(handle);
    return it == m_closed_at_end.end() ? nullptr : &it->second;
}

void FileTable::write(const Open& file, const std::string& bytes, const SourceLoc& at) {
    if (m_bytes + bytes.size() > k_max_bytes)
        throw Error(ErrorKind::scene, at,
                    "#write: more than " + std::to_string(k_max_bytes >> 20) +
                        " MiB written in one parse (files are kept in memory; a runaway "
                        "#while?)");
    for (Written& w : m_written)
        if (w.name == file.name) {
            w.text += bytes;
            m_bytes += bytes.size();
            return;
        }
}

const std::string* FileTable::written(const std::string& name) const {
    for (const Written& w : m_written)
        if (w.name == name) return &w.text;
    return nullptr;
}

void FileTable::add_input(const std::string& path) {
    if (std::find(m_inputs.begin(), m_inputs.end(), path) == m_inputs.end())
        m_inputs.push_back(path);
}

} // namespace glint::pov
