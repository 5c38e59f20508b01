#include "pov_lexer.h"

#include <cctype>
#include <cstdlib>

namespace glint::pov {

std::string Token::describe() const {
    switch (kind) {
    case TokenKind::number:
        return "the number " + text;
    case TokenKind::string:
        return "the string \"" + text + "\"";
    case TokenKind::identifier:
        return "'" + text + "'";
    case TokenKind::punct:
        return "'" + text + "'";
    case TokenKind::directive:
        return "'#" + text + "'";
    case TokenKind::end:
        break;
    }
    return "the end of the file";
}

namespace {

class Lexer {
  public:
    Lexer(const std::string& text, const std::string& path) : m_text(text), m_path(path) {}

    std::vector<Token> run() {
        std::vector<Token> out;
        for (;;) {
            skip_space_and_comments();
            Token t;
            t.loc = here();
            if (m_pos >= m_text.size()) {
                out.push_back(t);
                return out;
            }
            const char c = m_text[m_pos];
            if (std::isdigit(static_cast<unsigned char>(c)) ||
                (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1)))))
                number(t);
            else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
                word(t, TokenKind::identifier);
            else if (c == '"')
                string(t);
            else if (c == '#') {
                advance();
                while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t'))
                    advance();
                // A '#' with no name after it is ignored, as POV-Ray does.
                if (m_pos >= m_text.size() ||
                    !(std::isalpha(static_cast<unsigned char>(m_text[m_pos])) ||
                      m_text[m_pos] == '_'))
                    continue;
                word(t, TokenKind::directive);
            } else
                punct(t);
            out.push_back(std::move(t));
        }
    }

  private:
    char peek(std::size_t ahead) const {
        return m_pos + ahead < m_text.size() ? m_text[m_pos + ahead] : '\0';
    }
    void advance() {
        if (m_text[m_pos] == '\n') {
            ++m_line;
            m_column = 1;
        } else {
            ++m_column;
        }
        ++m_pos;
    }
    SourceLoc here() const { return SourceLoc{m_path, m_line, m_column}; }
    [[noreturn]] void fail(const SourceLoc& loc, const std::string& message) const {
        throw Error(ErrorKind::scene, loc, message);
    }

    void skip_space_and_comments() {
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (std::isspace(static_cast<unsigned char>(c)) || c == '\x1a') {
                advance();
            } else if (c == '/' && peek(1) == '/') {
                while (m_pos < m_text.size() && m_text[m_pos] != '\n') advance();
            } else if (c == '/' && peek(1) == '*') {
                // Block comments nest in POV-Ray (reference §3.1.4 "Comments").
                const SourceLoc start = here();
                int depth = 0;
                do {
                    if (m_pos >= m_text.size())
                        fail(start, "comment is not closed (expected '*/')");
                    if (m_text[m_pos] == '/' && peek(1) == '*') {
                        ++depth;
                        advance();
                    } else if (m_text[m_pos] == '*' && peek(1) == '/') {
                        --depth;
                        advance();
                    }
                    advance();
                } while (depth > 0);
            } else {
                return;
            }
        }
    }

    void number(Token& t) {
        const std::size_t start = m_pos;
        while (std::isdigit(static_cast<unsigned char>(peek(0)))) advance();
        if (peek(0) == '.' && !std::isalpha(static_cast<unsigned char>(peek(1)))) {
            advance();
            while (std::isdigit(static_cast<unsigned char>(peek(0)))) advance();
        }
        if ((peek(0) == 'e' || peek(0) == 'E') &&
            (std::isdigit(static_cast<unsigned char>(peek(1))) ||
             ((peek(1) == '+' || peek(1) == '-') &&
              std::isdigit(static_cast<unsigned char>(peek(2)))))) {
            advance();
            if (peek(0) == '+' || peek(0) == '-') advance();
            while (std::isdigit(static_cast<unsigned char>(peek(0)))) advance();
        }
        t.kind = TokenKind::number;
        t.text = m_text.substr(start, m_pos - start);
        t.number = std::strtod(t.text.c_str(), nullptr);
    }

    void word(Token& t, TokenKind kind) {
        const std::size_t start = m_pos;
        while (std::isalnum(static_cast<unsigned char>(peek(0))) || peek(0) == '_') advance();
        t.kind = kind;
        t.text = m_text.substr(start, m_pos - start);
    }

    void string(Token& t) {
        advance();
        t.kind = TokenKind::string;
        for (;;) {
            if (m_pos >= m_text.size() || m_text[m_pos] == '\n')
                fail(t.loc, "string is not closed (expected '\"' on the same line)");
            const char c = m_text[m_pos];
            advance();
            if (c == '"') return;
            if (c != '\\') {
                t.text += c;
                continue;
            }
            // Escapes of the reference §3.3.1.9 "String Literals".
            const char e = m_pos < m_text.size() ? m_text[m_pos] : '\0';
            if (m_pos < m_text.size()) advance();
            switch (e) {
            case 'n':
                t.text += '\n';
                break;
            case 't':
                t.text += '\t';
                break;
            case 'r':
                t.text += '\r';
                break;
            case 'a':
                t.text += '\a';
                break;
            case 'b':
                t.text += '\b';
                break;
            case 'f':
                t.text += '\f';
                break;
            case 'v':
                t.text += '\v';
                break;
            case '0':
                t.text += '\0';
                break;
            case 'u': {
                // \uXXXX: a Unicode character (reference §3.3.1.9), kept as UTF-8.
                unsigned cp = 0;
                int digits = 0;
                for (; digits < 4 && m_pos < m_text.size() &&
                       std::isxdigit(static_cast<unsigned char>(m_text[m_pos]));
                     ++digits) {
                    const char h = m_text[m_pos];
                    cp = cp * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(h))
                                                             ? h - '0'
                                                             : std::tolower(h) - 'a' + 10);
                    advance();
                }
                if (digits != 4) fail(t.loc, "\\u needs four hexadecimal digits");
                if (cp < 0x80) {
                    t.text += static_cast<char>(cp);
                } else if (cp < 0x800) {
                    t.text += static_cast<char>(0xC0 | (cp >> 6));
                    t.text += static_cast<char>(0x80 | (cp & 0x3F));
                } else {
                    t.text += static_cast<char>(0xE0 | (cp >> 12));
                    t.text += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                    t.text += static_cast<char>(0x80 | (cp & 0x3F));
                }
                break;
            }
            default:
                t.text += e;
                break; // \\, \", \' and, as POV-Ray does, any other character
            }
        }
    }

    void punct(Token& t) {
        static const char* const two[] = {"<=", ">=", "!="};
        t.kind = TokenKind::punct;
        for (const char* p : two)
            if (m_text[m_pos] == p[0] && peek(1) == p[1]) {
                t.text = p;
                advance();
                advance();
                return;
            }
        const char c = m_text[m_pos];
        if (std::string("{}()<>[],;=+-*/?:!&|.").find(c) == std::string::npos) {
            std::string shown = std::isprint(static_cast<unsigned char>(c))
                                    ? std::string(1, c)
                                    : "\\x" + std::to_string(static_cast<unsigned char>(c));
            fail(t.loc, "unexpected character '" + shown + "'");
        }
        t.text = std::string(1, c);
        advance();
    }

    const std::string& m_text;
    std::string m_path;
    std::size_t m_pos = 0;
    int m_line = 1, m_column = 1;
};

} // namespace

std::shared_ptr<const TokenFile> tokenize(const std::string& text, const std::string& path) {
    auto file = std::make_shared<TokenFile>();
    file->path = path;
    file->tokens = Lexer(text, path).run();
    return file;
}

} // namespace glint::pov
