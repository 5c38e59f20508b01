// The syntax of #fopen, #read, #write and #fclose (reference §3.3.2.3); the files themselves
// are pov_file_io.h's. Behaviour the manual leaves open was measured on POV-Ray 3.7.0.10 and is
// noted where it is used.
#include "pov_reader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::pov {

// The identifier of a handle or a variable, taken as written (no macro call, no directive).
Token Reader::plain_next() {
    if (m_pushed.empty()) return raw_next();
    Token t = std::move(m_pushed.back());
    m_pushed.pop_back();
    return t;
}

void Reader::file_directive(const Token& t) {
    const std::string& d = t.text;
    if (d == "fopen") {
        fopen_directive(t);
        return;
    }
    if (d == "fclose") {
        const Token handle = plain_next();
        if (handle.kind != TokenKind::identifier)
            fail(handle.loc, "#fclose: expected the file handle, got " + handle.describe());
        // A handle that is not open is no error (measured: POV-Ray 3.7 passes over #fclose of
        // an undeclared identifier, as after a #read reached the end of the file).
        if (m_file_table.find(handle.text)) {
            m_file_table.close(handle.text);
            m_tables.front().erase(handle.text);
        }
        return;
    }
    expect("(", ("after #" + d).c_str());
    const Token handle = plain_next();
    (void)open_file(handle, d);
    if (d == "read")
        read_directive(t, handle);
    else
        write_directive(handle);
}

FileTable::Open* Reader::open_file(const Token& handle, const std::string& directive) {
    if (handle.kind != TokenKind::identifier)
        fail(handle.loc, "#" + directive + ": expected the file handle, got " + handle.describe());
    FileTable::Open* file = m_file_table.find(handle.text);
    const bool reading = directive == "read";
    if (file && reading == (file->mode == OpenMode::read)) return file; // once per item: no strings
    const std::string subject = "#" + directive + ": file handle \"" + handle.text + "\": ";
    if (!file) {
        if (const FileTable::ClosedAtEnd* c = m_file_table.closed_at_end(handle.text))
            fail(handle.loc, subject + "closed at the end of \"" + c->name + "\" by the #read at " +
                                 c->read_at.to_string() + " (expected a test of defined(" +
                                 handle.text + ") before reading on)");
        fail(handle.loc, subject + "not open (expected an identifier that #fopen opened)");
    }
    fail(handle.loc, subject + "\"" + file->name + "\" is open for " +
                         (reading ? "writing" : "reading") + " (expected a file opened with " +
                         (reading ? "read" : "write or append") + ")");
}

// #fopen HANDLE "name" read|write|append. The handle is global (reference §3.3.2.3.1).
void Reader::fopen_directive(const Token& t) {
    const Token handle = plain_next();
    if (handle.kind != TokenKind::identifier)
        fail(handle.loc, "#fopen: expected the file handle, got " + handle.describe());
    // Measured: POV-Ray 3.7 refuses a handle that is open ("Expected 'undeclared identifier',
    // file identifier found").
    if (find(handle.text))
        fail(handle.loc, "#fopen: file handle \"" + handle.text +
                             "\": already declared (expected an undeclared identifier)");
    const std::string name = string_expr();
    const Token mode = next();
    if (mode.is_word("write") || mode.is_word("append")) {
        m_file_table.open_for_writing(
            handle.text, name, mode.is_word("write") ? OpenMode::write : OpenMode::append, t.loc);
    } else if (mode.is_word("read")) {
        m_file_table.open_for_reading(handle.text, name, data_file(t, name), t.loc);
    } else {
        fail(mode.loc, "#fopen: file \"" + name +
                           "\": expected read, write or append after the file name, got " +
                           mode.describe());
    }
    m_tables.front()[handle.text].value = std::monostate{};
}

// What this parse wrote under the name, else the file found as #include finds it, which becomes
// a scene input as includes do (Reader::files()).
DataReader Reader::data_file(const Token& t, const std::string& name) {
    if (const std::string* text = m_file_table.written(name))
        return DataReader::of_text(*text, written_path(name), true);
    std::string where;
    const std::optional<std::string> path = find_file(name, t.loc, &where);
    if (!path)
        fail(t.loc,
             "#fopen: file \"" + name + "\" not found for reading (looked in " + where + ")");
    std::ifstream in(*path, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::missing_file, t.loc,
                    "#fopen: file \"" + *path + "\" cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    m_file_table.add_input(*path);
    // The lexer's message may quote a character of a file that is not SDL.
    return DataReader::of_text(text.str(), *path, false);
}

// Where a file this parse wrote is placed: the scene's folder, where POV-Ray run from there
// writes it, so that includes inside it are searched from there.
std::string Reader::written_path(const std::string& name) const {
    namespace fs = std::filesystem;
    return fs::path(name).is_absolute()
               ? name
               : (fs::path(m_frames.front().file->path).parent_path() / name).string();
}

// The in-memory file `name` as SDL tokens, for #include, or null when this parse did not write
// it.
std::shared_ptr<const TokenFile> Reader::written_file(const std::string& name) {
    const std::string* text = m_file_table.written(name);
    return text ? tokenize(*text, written_path(name)) : nullptr;
}

// #read (HANDLE, VAR, VAR, …): each variable takes the next item; an undeclared one becomes
// global, a declared one keeps its level (reference §3.3.2.3.3). When the file ends the handle
// is closed and undeclared, and the variables left keep their values (measured).
void Reader::read_directive(const Token& t, const Token& handle) {
    for (bool first = true;; first = false) {
        Token sep = next();
        if (sep.is(")")) break;
        if (!first) {
            if (!sep.is(","))
                fail(sep.loc,
                     "#read: expected ',' or ')' after the variable, got " + sep.describe());
            sep = plain_next();
        } else if (sep.is(",")) {
            sep = plain_next();
        }
        if (sep.kind != TokenKind::identifier)
            fail(sep.loc, "#read: expected a variable to read into, got " + sep.describe());
        // Measured: POV-Ray 3.7 reads into an undeclared identifier or one that holds a float, a
        // 3-component vector or a string, and refuses the others ("Expected 'undeclared
        // identifier', uv vector identifier found"), also when the item would fit.
        if (const Symbol* s = find(sep.text)) {
            const auto* v = std::get_if<Vector>(&s->value);
            const bool fits = std::holds_alternative<double>(s->value) ||
                              std::holds_alternative<std::string>(s->value) ||
                              (v && v->size == 3 && !v->color);
            if (!fits || s->macro)
                fail(sep.loc,
                     "#read: variable \"" + sep.text + "\": holds " +
                         (s->macro         ? std::string("a macro")
                          : v && !v->color ? "a " + std::to_string(v->size) + "-component vector"
                                           : type_name(s->value)) +
                         " (expected an undeclared identifier or one holding a float, a "
                         "3-component vector or a string)");
        }
        // Looked up again for each item: a directive between them may have closed the file.
        if (std::optional<Value> v = open_file(handle, "read")->reader->next())
            assign(sep.text, std::move(*v), false);
    }
    if (open_file(handle, "read")->reader->ended()) {
        m_file_table.close_at_end(handle.text, t.loc);
        m_tables.front().erase(handle.text);
    }
}

// #write (HANDLE, ITEM, ITEM, …): strings as they are, floats and vectors as POV-Ray writes them
// (pov_file_io.h); a binary word before an item writes it as integers (reference §3.3.2.3.4).
void Reader::write_directive(const Token& handle) {
    for (;;) {
        optional_comma();
        if (peek().is(")")) {
            next();
            return;
        }
        std::optional<BinaryWord> word;
        std::string word_name;
        if (peek().kind == TokenKind::identifier) word = binary_word(peek().text);
        if (word) word_name = next().text;
        const Token at = peek();
        const Value v = expression(true);
        // Looked up after the value: a macro call in it may have closed the file.
        const FileTable::Open& file = *open_file(handle, "write");
        const std::optional<std::string> bytes = word ? written_binary(v, *word) : written_text(v);
        if (!bytes)
            fail(at.loc, "#write: file \"" + file.name + "\": cannot write " + type_name(v) +
                             (word ? " (expected a float or a vector after " + word_name + ")"
                                   : " (expected a string, a float or a vector)"));
        m_file_table.write(file, *bytes, at.loc);
    }
}

// Once per file the scene wrote, on the #warning path: its name, its size, and that the disk
// was not touched.
void Reader::report_written_files() {
    if (!m_log) return;
    for (const FileTable::Written& w : m_file_table.written_files())
        m_log->warn(w.first.to_string() + ": #fopen: \"" + w.name +
                    "\": " + std::to_string(w.text.size()) +
                    " bytes kept in memory for this parse, not written to disk (a scene never "
                    "writes files)");
}

} // namespace glint::pov
