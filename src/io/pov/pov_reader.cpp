#include "pov_reader.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::pov {

namespace {

// Limits that turn a runaway scene into an error instead of a hang (docs/povray-import.md).
constexpr std::size_t k_max_include_depth = 64;
constexpr std::size_t k_max_includes = 10000;
constexpr std::size_t k_max_macro_depth = 256;
constexpr std::uint64_t k_max_steps = 10'000'000; // loop iterations plus macro calls (~10 s)

// The folder Debian's povray-includes installs; found at run time, never copied.
const char* const k_system_includes[] = {"/usr/share/povray-3.7/include",
                                         "/usr/local/share/povray-3.7/include"};

} // namespace

std::string type_name(const Value& v) {
    switch (v.index()) {
    case 0:
        return "nothing";
    case 1:
        return "a float";
    case 2:
        return std::get<Vector>(v).color ? "a colour" : "a vector";
    case 3:
        return "a string";
    case 4:
        return "an array";
    case 5:
        return "a transform";
    case 6:
        return "a pigment";
    case 7:
        return "a finish";
    case 8:
        return "an interior";
    case 9:
        return "a texture";
    case 10:
        return "an object";
    case 11:
        return "a camera";
    case 12:
        return "a light_source";
    case 13:
        return "a material";
    }
    return "a value";
}

Reader::Reader(const PovOptions& options, Logger* log) : m_options(options), m_log(log) {}

namespace {

// POV-Ray's include files end in .inc (its macro files in .mcr); an error inside an included file
// with another name is reported without the text it stopped at, which may be the content of a
// file that is no SDL at all (`#include "/etc/passwd"`).
bool shows_its_text(const std::string& file, const std::string& main_file) {
    if (file == main_file) return true;
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".inc" || ext == ".pov" || ext == ".mcr";
}

const char* const k_not_sdl = "not POV-Ray SDL as far as glint can read it (an included file "
                              "that is not named .inc, .pov or .mcr: its text is not shown)";

} // namespace

void Reader::fail(const SourceLoc& loc, const std::string& message) const {
    if (!m_frames.empty() && !shows_its_text(loc.file, m_frames.front().file->path))
        throw Error(ErrorKind::scene, loc, k_not_sdl);
    // A token read from such a file may reach a message at another file's position (a keyword
    // it ended with, named by the error at the includer's end): once one was read, no message
    // quotes anything; it names the position and the file instead.
    if (!m_frames.empty())
        for (const auto& [path, file] : m_files)
            if (!shows_its_text(path, m_frames.front().file->path))
                throw Error(ErrorKind::scene, loc,
                            "not POV-Ray SDL as far as glint can read it (the scene includes \"" +
                                path +
                                "\", which is not named .inc, .pov or .mcr, so the text here is "
                                "not shown)");
    throw Error(ErrorKind::scene, loc, message);
}

std::shared_ptr<const TokenFile> Reader::load(const std::string& path, const SourceLoc& at) {
    if (auto it = m_files.find(path); it != m_files.end()) return it->second;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (at.line == 0)
            throw Error(ErrorKind::missing_file,
                        "scene file \"" + path + "\": cannot be read (does it exist?)");
        throw Error(ErrorKind::missing_file, at, "include file \"" + path + "\" cannot be read");
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::shared_ptr<const TokenFile> file;
    try {
        file = tokenize(text.str(), path);
    } catch (const Error& e) {
        if (m_frames.empty() || shows_its_text(path, m_frames.front().file->path)) throw;
        throw Error(ErrorKind::scene, e.diagnostics().at(0).loc, k_not_sdl);
    }
    m_files[path] = file;
    return file;
}

// POV-Ray's search order (reference §2.3.4.2 "Library_Path"): the including scene's folder,
// each +L folder, then the system include folder.
std::optional<std::string> Reader::find_file(const std::string& name, const SourceLoc& at,
                                             std::string* searched) const {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::path(name).is_absolute()) return name;
    std::vector<fs::path> folders{fs::path(m_frames.front().file->path).parent_path()};
    const fs::path here = fs::path(at.file).parent_path();
    if (here != folders.front()) folders.insert(folders.begin(), here);
    for (const std::string& l : m_options.library_paths) folders.emplace_back(l);
    for (const char* s : k_system_includes) folders.emplace_back(s);
    for (const fs::path& f : folders) {
        const fs::path candidate = f / name;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
    if (searched)
        for (const fs::path& f : folders) *searched += (searched->empty() ? "" : ", ") + f.string();
    return std::nullopt;
}

// POV-Ray's search order (reference §2.3.4.2 "Library_Path"): the including scene's folder,
// each +L folder, then the system include folder.
std::string Reader::resolve_include(const std::string& name, const SourceLoc& at) const {
    std::string where;
    if (auto found = find_file(name, at, &where)) return *found;
    fail(at, "include file \"" + name + "\" not found (looked in " + where + ")");
}

PovScene Reader::read(const std::string& path) {
    m_tables.emplace_back();
    m_frames.push_back(Frame{load(path, SourceLoc{}), 0, FrameKind::main, 0, {}});
    for (;;) {
        Token t = next();
        if (t.kind == TokenKind::end) break;
        statement(t);
    }
    if (!m_conds.empty()) fail(m_conds.back().loc, "this directive has no matching #end");
    if (!m_debug_text.empty() && m_log)
        m_log->info(m_debug_loc.to_string() + ": #debug: " + m_debug_text);
    report_written_files();
    return std::move(m_scene);
}

// --- symbols: the most local table first (reference §3.3.2.2.3 "Identifier Name Collisions")

Reader::Symbol* Reader::find(const std::string& name) {
    for (auto it = m_tables.rbegin(); it != m_tables.rend(); ++it)
        if (auto s = it->find(name); s != it->end()) return &s->second;
    return nullptr;
}

// #local: the current level; #declare: the most local existing one, else the global table.
// A #declare or #local of a macro parameter that refers to the caller's identifier changes that
// too (language/macros/macro4.pov: `#macro Inc(V) #local V=V+1; #end`, `Inc(Value)` turns
// Value 5 into 6 in POV-Ray 3.7, as its comment says; `Inc(Value+0)` and `Inc(+Value)` do not).
Reader::Targets Reader::targets(const std::string& name, bool local) {
    std::size_t level = local ? m_tables.size() - 1 : 0;
    if (!local)
        for (std::size_t k = m_tables.size(); k-- > 0;)
            if (m_tables[k].count(name)) {
                level = k;
                break;
            }
    Targets out{{level, name}};
    for (std::size_t guard = 0; guard < m_tables.size(); ++guard) {
        const auto& [k, n] = out.back();
        auto it = m_tables[k].find(n);
        if (it == m_tables[k].end() || !it->second.alias ||
            it->second.alias->first >= m_tables.size())
            break;
        out.push_back(*it->second.alias);
    }
    return out;
}

// Tables that are gone by now (a value read past its macro's #end) are skipped.
void Reader::store(const Targets& where, const Value& v) {
    for (const auto& [k, n] : where) {
        if (k >= m_tables.size()) continue;
        Symbol& s = m_tables[k][n];
        s.value = v;
        s.macro.reset();
    }
}

void Reader::assign(const std::string& name, Value v, bool local) {
    store(targets(name, local), v);
}

// --- the token stream ---

Token Reader::raw_next() {
    for (;;) {
        Frame& f = m_frames.back();
        const Token& t = f.file->tokens[f.pos];
        if (t.kind != TokenKind::end) {
            ++f.pos;
            return t;
        }
        if (f.kind == FrameKind::main) return t;
        if (f.kind == FrameKind::macro) fail(t.loc, "the macro's #end is missing");
        pop_frame();
        if (!m_pushed.empty()) {
            Token ahead = std::move(m_pushed.back());
            m_pushed.pop_back();
            return ahead;
        }
    }
}

void Reader::pop_frame() {
    const Frame& f = m_frames.back();
    if (m_conds.size() > f.conds)
        fail(m_conds.back().loc, "this directive has no matching #end in its file");
    std::vector<Token> resume = std::move(m_frames.back().resume);
    m_frames.pop_back();
    m_tables.pop_back();
    m_pushed.insert(m_pushed.end(), resume.begin(), resume.end());
}

const Token& Reader::peek() {
    while (!m_pushed.empty()) {
        const Token& b = m_pushed.back();
        const Symbol* s = b.kind == TokenKind::identifier ? find(b.text) : nullptr;
        if (b.kind != TokenKind::directive && !(s && s->macro)) break;
        Token after = next(); // runs the directive or the macro call; keeps what follows
        m_pushed.push_back(std::move(after));
        break;
    }
    if (m_pushed.empty()) m_pushed.push_back(fetch(false));
    return m_pushed.back();
}

// The lookahead of an expression for its next operator. It stops at a directive instead of
// running it: in `#local V = M(1) #if (V) …` the #if must see V assigned, so the expression
// ends at the directive (which runs when the next token is taken). A macro's closing #end
// still runs, so that its caller's tokens continue the expression.
const Token& Reader::peek_operator() {
    if (m_pushed.empty()) m_pushed.push_back(fetch(true));
    return m_pushed.back();
}

// The next token after directives and macro calls, also those that peek_operator() left.
Token Reader::next() {
    return fetch(false);
}

// Directives that only skip tokens or leave a macro, and so may run while an expression looks
// ahead: #else, #elseif, #case, #range, #break, and an #end that is not a loop's (a loop's #end
// evaluates its condition, which must see the statement before it completed).
bool Reader::skips_only(const Token& t) const {
    const std::string& d = t.text;
    if (d == "else" || d == "elseif" || d == "case" || d == "range" || d == "break") return true;
    if (d != "end" || m_conds.empty()) return false;
    const CondKind k = m_conds.back().kind;
    return k != CondKind::while_ && k != CondKind::for_;
}

Token Reader::fetch(bool stop_at_directive) {
    for (;;) {
        if (!m_pushed.empty()) {
            // Read ahead by a directive (e.g. #debug's string expression).
            Token t = std::move(m_pushed.back());
            m_pushed.pop_back();
            if (stop_at_directive) return t;
            if (t.kind == TokenKind::directive) {
                directive(t);
                continue;
            }
            if (t.kind == TokenKind::identifier) // a macro call left by peek_operator()
                if (Symbol* s = find(t.text); s && s->macro) {
                    invoke_macro(t, s->macro);
                    continue;
                }
            return t;
        }
        Token t = raw_next();
        if (t.kind == TokenKind::directive) {
            if (stop_at_directive && !skips_only(t)) return t;
            directive(t);
            continue;
        }
        if (t.kind == TokenKind::identifier) {
            if (Symbol* s = find(t.text); s && s->macro) {
                if (stop_at_directive) return t; // a macro call may declare: it waits too
                invoke_macro(t, s->macro);
                continue;
            }
        }
        return t;
    }
}

void Reader::expect(const char* punct, const char* what) {
    Token t = next();
    if (!t.is(punct))
        fail(t.loc, std::string("expected '") + punct + "' " + what + ", got " + t.describe());
}

// A `;` ending a directive, looked for without reading further: reading ahead would run the
// next directive before this one has taken effect (a #declare using the one before it).
void Reader::skip_semicolon() {
    // A value a macro returned ends at the macro's #end: leave the macro first, so that the
    // declaration lands in the caller's table.
    while (m_pushed.empty()) {
        Frame& f = m_frames.back();
        const Token& t = f.file->tokens[f.pos];
        if (!(t.kind == TokenKind::directive && t.text == "end" && f.kind == FrameKind::macro &&
              m_conds.size() == f.conds + 1 && m_conds.back().kind == CondKind::macro))
            break;
        ++f.pos;
        end_directive(t);
    }
    if (!m_pushed.empty()) {
        if (m_pushed.back().is(";")) m_pushed.pop_back();
        return;
    }
    Frame& f = m_frames.back();
    if (f.file->tokens[f.pos].is(";")) ++f.pos;
}

bool Reader::next_is_word(const char* word) {
    if (!m_pushed.empty()) return m_pushed.back().is_word(word);
    const Frame& f = m_frames.back();
    return f.file->tokens[f.pos].is_word(word);
}

void Reader::optional_comma() {
    if (peek().is(",")) next();
}

// Skips tokens (raw, without running anything) to the #end that closes the construct `from`
// opened, or with `stop_at_else` to an #else/#elseif (#case/#range/#break for a #switch) at
// the same level; the directive that stopped it is returned in `stopper`.
void Reader::skip_to(const Token& from, bool stop_at_else, Token* stopper) {
    int depth = 0;
    for (;;) {
        Frame& f = m_frames.back();
        const Token& t = f.file->tokens[f.pos];
        if (t.kind == TokenKind::end)
            fail(from.loc, "#" + from.text + " has no matching #end before the end of the file");
        ++f.pos;
        if (t.kind != TokenKind::directive) continue;
        const std::string& d = t.text;
        if (d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" ||
            d == "switch" || d == "macro") {
            ++depth;
        } else if (d == "end") {
            if (depth == 0) {
                if (stopper) *stopper = t;
                return;
            }
            --depth;
        } else if (depth == 0 && stop_at_else &&
                   (d == "else" || d == "elseif" || d == "case" || d == "range" || d == "break")) {
            if (stopper) *stopper = t;
            return;
        }
    }
}

void Reader::directive(const Token& t) {
    const std::string& d = t.text;
    // Conditions are full expressions: relational and logical operators need no extra
    // parentheses inside the directive's own (reference §3.3.2.6).
    auto condition = [this]() {
        expect("(", "before the condition");
        const double v = full_number();
        expect(")", "after the condition");
        return v != 0.0;
    };
    // Runs the branch if `taken`; otherwise skips to #else/#elseif/#end and acts on it.
    auto branch = [&](bool taken) {
        Token from = t;
        while (!taken) {
            Token stop;
            skip_to(from, true, &stop);
            if (stop.text == "end") return;
            if (stop.text == "else") break;
            if (stop.text == "elseif") {
                taken = condition();
                from = stop;
                continue;
            }
            fail(stop.loc, "#" + stop.text + " outside a #switch");
        }
        m_conds.push_back(Cond{CondKind::if_, t.loc});
    };
    if (d == "if") {
        branch(condition());
    } else if (d == "ifdef" || d == "ifndef") {
        expect("(", "before the identifier");
        const bool defined = defined_reference(); // pov_defined.cpp
        expect(")", "after the identifier");
        branch(d == "ifdef" ? defined : !defined);
    } else if (d == "else" || d == "elseif") {
        // Reached from a branch that ran: skip the rest of the #if.
        if (m_conds.empty() || m_conds.back().kind != CondKind::if_) {
            if (!m_conds.empty() && m_conds.back().kind == CondKind::switch_ && d == "else") {
                Cond& c = m_conds.back();
                if (c.matched) {
                    Token stop;
                    skip_to(t, false, &stop);
                    m_conds.pop_back();
                }
                return;
            }
            fail(t.loc, "#" + d + " without #if");
        }
        m_conds.pop_back();
        skip_to(t, false, nullptr);
    } else if (d == "end") {
        end_directive(t);
    } else if (d == "while") {
        const std::size_t pos = m_frames.back().pos;
        if (step() > k_max_steps)
            fail(t.loc, "more than " + std::to_string(k_max_steps) +
                            " loop iterations and macro calls (a runaway #while?)");
        if (condition()) {
            Cond c{CondKind::while_, t.loc};
            c.pos = pos;
            m_conds.push_back(c);
        } else {
            skip_to(t, false, nullptr);
        }
    } else if (d == "for") {
        expect("(", "after #for");
        Token name = raw_next();
        if (name.kind != TokenKind::identifier)
            fail(name.loc, "expected the loop variable, got " + name.describe());
        expect(",", "after the loop variable");
        const double start = number();
        expect(",", "after the start value");
        const double end = number();
        double step = 1.0;
        if (peek().is(",")) {
            next();
            step = number();
        }
        expect(")", "after #for's values");
        if (step == 0.0) fail(t.loc, "#for step is 0 (the loop would never end)");
        assign(name.text, start, false);
        if (step > 0 ? start > end : start < end) {
            skip_to(t, false, nullptr);
            return;
        }
        Cond c{CondKind::for_, t.loc};
        c.pos = m_frames.back().pos;
        c.variable = name.text;
        c.end = end;
        c.step = step;
        m_conds.push_back(c);
    } else if (d == "switch") {
        expect("(", "after #switch");
        const double value = full_number();
        expect(")", "after #switch's value");
        Cond c{CondKind::switch_, t.loc};
        c.value = value;
        m_conds.push_back(c);
        // Run the first clause that matches (reference §3.3.2.6.4 "The #switch ... Directives").
        for (;;) {
            Token stop;
            skip_to(t, true, &stop);
            if (stop.text == "end") {
                m_conds.pop_back();
                return;
            }
            if (stop.text == "else") {
                m_conds.back().matched = true;
                return;
            }
            if (stop.text == "break") continue;
            bool match = false;
            expect("(", "after #case or #range");
            if (stop.text == "case") {
                match = std::abs(full_number() - value) < 1e-10;
            } else if (stop.text == "range") {
                const double lo = number();
                optional_comma();
                const double hi = number();
                match = value >= lo && value <= hi;
            } else {
                fail(stop.loc, "#" + stop.text + " inside a #switch (expected #case or #range)");
            }
            expect(")", "after the clause's value");
            if (match) {
                m_conds.back().matched = true;
                return;
            }
        }
    } else if (d == "case" || d == "range") {
        // A clause after one that ran without #break: POV-Ray falls through into it.
        if (m_conds.empty() || m_conds.back().kind != CondKind::switch_)
            fail(t.loc, "#" + d + " outside a #switch");
        expect("(", "after the clause");
        (void)number();
        if (d == "range") {
            optional_comma();
            (void)number();
        }
        expect(")", "after the clause's value");
    } else if (d == "break") {
        // Leaves the innermost #switch or loop.
        while (!m_conds.empty() && m_conds.back().kind == CondKind::if_) {
            m_conds.pop_back();
            skip_to(t, false, nullptr);
        }
        if (m_conds.empty() || m_conds.back().kind == CondKind::macro)
            fail(t.loc, "#break outside a #switch or loop");
        m_conds.pop_back();
        skip_to(t, false, nullptr);
    } else if (d == "declare" || d == "local") {
        declare(t, d == "local");
    } else if (d == "undef") {
        Token name = raw_next();
        for (auto it = m_tables.rbegin(); it != m_tables.rend(); ++it)
            if (it->erase(name.text)) break;
    } else if (d == "macro") {
        define_macro(t);
    } else if (d == "include") {
        include(t);
    } else if (d == "version") {
        const double v = number();
        skip_semicolon();
        m_scene.version = v;
    } else if (d == "default") {
        default_block();
    } else if (d == "debug" || d == "warning" || d == "error") {
        std::string text = string_expr();
        if (d == "error") fail(t.loc, "#error: " + text);
        if (d == "warning") {
            while (!text.empty() && text.back() == '\n') text.pop_back();
            if (m_log) m_log->warn(t.loc.to_string() + ": #warning: " + text);
            return;
        }
        // #debug text is a stream: a line is logged when its newline arrives, with the
        // position of the #debug that began it.
        if (m_debug_text.empty()) m_debug_loc = t.loc;
        m_debug_text += text;
        for (std::size_t nl; (nl = m_debug_text.find('\n')) != std::string::npos;) {
            if (m_log)
                m_log->info(m_debug_loc.to_string() + ": #debug: " + m_debug_text.substr(0, nl));
            m_debug_text.erase(0, nl + 1);
            m_debug_loc = t.loc;
        }
    } else if (d == "fopen" || d == "fclose" || d == "read" || d == "write") {
        file_directive(t);
    } else if (d == "render" || d == "statistics") {
        fail(t.loc, "unsupported POV-Ray feature '#" + d + "' (glint writes no text streams)");
    } else {
        fail(t.loc, "unknown directive '#" + d + "'");
    }
}

// #default { finish {…} pigment {…} texture {…} }, also written without '#'.
void Reader::default_block() {
    expect("{", "after default");
    for (;;) {
        Token k = next();
        if (k.is("}")) break;
        if (k.is_word("finish")) {
            m_default_texture.finish = finish_block(m_default_texture.finish);
        } else if (k.is_word("pigment")) {
            m_default_texture.pigment = pigment_block(m_default_texture.pigment);
        } else if (k.is_word("texture")) {
            m_default_texture = texture_block(m_default_texture);
        } else if (k.is_word("normal")) {
            m_default_texture.normal = normal_block(m_default_texture.normal.value_or(Pigment{}));
        } else {
            fail(k.loc,
                 "expected finish, pigment, texture or normal in default, got " + k.describe());
        }
    }
}

void Reader::end_directive(const Token& t) {
    if (m_conds.empty()) fail(t.loc, "#end without a directive to close");
    if (m_conds.size() <= m_frames.back().conds)
        fail(t.loc, "#end closes a directive of another file or macro");
    Cond c = m_conds.back();
    m_conds.pop_back();
    switch (c.kind) {
    case CondKind::if_:
    case CondKind::switch_:
        return;
    case CondKind::while_: {
        m_frames.back().pos = c.pos;
        if (step() > k_max_steps)
            fail(c.loc, "more than " + std::to_string(k_max_steps) +
                            " loop iterations and macro calls (a runaway #while?)");
        expect("(", "before the condition");
        const double v = full_number();
        expect(")", "after the condition");
        if (v != 0.0)
            m_conds.push_back(c);
        else
            skip_to(Token{TokenKind::directive, "while", 0, c.loc}, false, nullptr);
        return;
    }
    case CondKind::for_: {
        if (step() > k_max_steps)
            fail(c.loc, "more than " + std::to_string(k_max_steps) +
                            " loop iterations and macro calls (a runaway #for?)");
        Symbol* s = find(c.variable);
        const double* v = s ? std::get_if<double>(&s->value) : nullptr;
        if (!v) fail(c.loc, "the #for variable \"" + c.variable + "\" is no longer a float");
        const double next_value = *v + c.step;
        assign(c.variable, next_value, false);
        if (c.step > 0 ? next_value <= c.end : next_value >= c.end) {
            m_frames.back().pos = c.pos;
            m_conds.push_back(c);
        }
        return;
    }
    case CondKind::macro:
        // The macro's body is done: back to the caller.
        m_frames.pop_back();
        m_tables.pop_back();
        return;
    }
}

std::uint64_t Reader::step() {
    if (m_options.stop) m_options.stop->check();
    return ++m_steps;
}

void Reader::include(const Token& t) {
    // A literal name is taken as it is, without reading ahead: a token read past it would be
    // parsed before the included file.
    std::string name;
    if (m_pushed.empty() &&
        m_frames.back().file->tokens[m_frames.back().pos].kind == TokenKind::string)
        name = raw_next().text;
    else
        name = string_expr();
    if (m_frames.size() > k_max_include_depth)
        fail(t.loc, "includes nested more than " + std::to_string(k_max_include_depth) +
                        " deep (an include cycle?)");
    if (++m_includes > k_max_includes)
        fail(t.loc, "more than " + std::to_string(k_max_includes) + " includes");
    if (m_options.stop) m_options.stop->check();
    // A file this parse wrote is read from memory (strings.inc's Parse_String writes one).
    auto file = written_file(name);
    if (!file) file = load(resolve_include(name, t.loc), t.loc);
    m_tables.emplace_back();
    m_frames.push_back(Frame{file, 0, FrameKind::include, m_conds.size(), std::move(m_pushed)});
    m_pushed.clear();
}

void Reader::define_macro(const Token& t) {
    Token name = raw_next();
    if (name.kind != TokenKind::identifier)
        fail(name.loc, "expected the macro's name, got " + name.describe());
    auto m = std::make_shared<Macro>();
    m->file = m_frames.back().file;
    m->loc = name.loc;
    Token open = raw_next();
    if (!open.is("("))
        fail(open.loc, "expected '(' after the macro's name, got " + open.describe());
    for (;;) {
        Token p = raw_next();
        if (p.is(")")) break;
        if (p.is(",")) continue;
        bool optional = false;
        if (p.is_word("optional")) {
            optional = true;
            p = raw_next();
        }
        if (p.kind != TokenKind::identifier)
            fail(p.loc, "expected a parameter name, got " + p.describe());
        m->params.push_back(p.text);
        m->optional.push_back(optional);
    }
    m->body = m_frames.back().pos;
    skip_to(t, false, nullptr);
    Symbol* s = find(name.text);
    if (!s) s = &m_tables.front()[name.text];
    s->value = std::monostate{};
    s->macro = m;
}

void Reader::invoke_macro(const Token& name, std::shared_ptr<const Macro> macro) {
    if (step() > k_max_steps)
        fail(name.loc, "more than " + std::to_string(k_max_steps) +
                           " loop iterations and macro calls (runaway recursion?)");
    std::size_t depth = 0;
    for (const Frame& f : m_frames) depth += f.kind == FrameKind::macro;
    if (depth >= k_max_macro_depth)
        fail(name.loc, "macro calls nested more than " + std::to_string(k_max_macro_depth) +
                           " deep (runaway recursion?)");
    expect("(", ("after the macro name " + name.text).c_str());
    Table args;
    for (std::size_t i = 0; i < macro->params.size(); ++i) {
        // Commas between arguments may be left out, as everywhere in POV-Ray.
        if (i > 0 && peek().is(",")) next();
        if (peek().is(")") || peek().is(",")) {
            if (!macro->optional[i])
                fail(peek().loc, "macro " + name.text + " expects " +
                                     std::to_string(macro->params.size()) + " arguments; \"" +
                                     macro->params[i] + "\" is missing");
            continue;
        }
        // A bare identifier (the next raw tokens are NAME and ',' or ')'): remember where it
        // lives, so a #declare or #local of the parameter hands the value back.
        // The tokens peeked at are pushed back (the next one last); the rest are the frame's.
        std::optional<std::pair<std::size_t, std::string>> alias;
        const auto ahead = [&](std::size_t n) -> const Token* {
            if (n < m_pushed.size()) return &m_pushed[m_pushed.size() - 1 - n];
            const Frame& f = m_frames.back();
            const std::size_t at = f.pos + (n - m_pushed.size());
            return at < f.file->tokens.size() ? &f.file->tokens[at] : nullptr;
        };
        const Token* first = ahead(0);
        const Token* second = ahead(1);
        if (first && second && first->kind == TokenKind::identifier &&
            (second->is(",") || second->is(")")))
            for (std::size_t k = m_tables.size(); k-- > 0;)
                if (auto it = m_tables[k].find(first->text);
                    it != m_tables[k].end() && !it->second.macro) {
                    alias = std::make_pair(k, first->text);
                    break;
                }
        args[macro->params[i]].value = any_value();
        args[macro->params[i]].alias = std::move(alias);
    }
    Token close = next();
    if (!close.is(")"))
        fail(close.loc, "expected ')' after the " + std::to_string(macro->params.size()) +
                            " arguments of " + name.text + ", got " + close.describe());
    // The tokens read ahead belong to the caller; they were all consumed above.
    m_tables.push_back(std::move(args));
    m_frames.push_back(Frame{macro->file, macro->body, FrameKind::macro, m_conds.size(), {}});
    m_conds.push_back(Cond{CondKind::macro, name.loc});
}

void Reader::declare(const Token& t, bool local) {
    Token name = raw_next();
    // #declare deprecated [once] ["message"] NAME = … (reference §3.3.2.2.5)
    if (name.is_word("deprecated")) {
        name = raw_next();
        if (name.is_word("once")) name = raw_next();
        if (name.kind == TokenKind::string) name = raw_next();
    }
    if (name.kind != TokenKind::identifier)
        fail(name.loc, "expected an identifier after #" + t.text + ", got " + name.describe());
    // Element assignment: #declare A[i][j] = v;
    std::vector<int> index;
    while (peek().is("[")) {
        next();
        index.push_back(static_cast<int>(std::floor(number() + 1e-9)));
        expect("]", "after the array index");
    }
    expect("=", ("after #" + t.text + " " + name.text).c_str());
    // Found before the value is read: reading it can run into the #end of the macro it is
    // declared in (`#declare Stuff = object { … }` and `#end` on the next line, as in
    // language/macros/macro2.pov), which drops the macro's table and with it the parameter
    // that says which caller's identifier to change.
    const Targets where = targets(name.text, local);
    Value v = any_value();
    skip_semicolon();
    if (index.empty()) {
        store(where, v);
        return;
    }
    Symbol* s = find(name.text);
    auto* array = s ? std::get_if<std::shared_ptr<Array>>(&s->value) : nullptr;
    if (!array) fail(name.loc, "\"" + name.text + "\" is not an array");
    Array& a = **array;
    a.items[element_position(name, a, index)] = std::move(v);
}

std::size_t Reader::element_position(const Token& name, const Array& a,
                                     const std::vector<int>& index) const {
    if (index.size() != a.dims.size())
        fail(name.loc, "\"" + name.text + "\" has " + std::to_string(a.dims.size()) +
                           " dimensions, indexed with " + std::to_string(index.size()));
    std::size_t flat = 0;
    for (std::size_t k = 0; k < index.size(); ++k) {
        if (index[k] < 0 || index[k] >= a.dims[k])
            fail(name.loc, "index " + std::to_string(index[k]) + " out of range for \"" +
                               name.text + "\" (size " + std::to_string(a.dims[k]) + ")");
        flat = flat * static_cast<std::size_t>(a.dims[k]) + static_cast<std::size_t>(index[k]);
    }
    return flat;
}

} // namespace glint::pov
