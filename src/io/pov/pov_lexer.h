#pragma once
// POV-Ray SDL tokens (POV-Ray 3.7 reference §3.1 "Language Basics"): numbers, strings,
// identifiers (keywords are identifiers the reader gives meaning to), punctuation and directives
// (`#` followed by a word). Each file is tokenised once; loops and macros replay its tokens.
#include "glint/core/error.h"

#include <memory>
#include <string>
#include <vector>

namespace glint::pov {

enum class TokenKind { number, string, identifier, punct, directive, end };

struct Token {
    TokenKind kind = TokenKind::end;
    std::string text; // identifier or directive name, punctuation, or the string's contents
    double number = 0.0;
    SourceLoc loc;

    bool is(const char* punct) const { return kind == TokenKind::punct && text == punct; }
    bool is_word(const char* word) const { return kind == TokenKind::identifier && text == word; }
    // "'sphere'", "the number 3", "the end of the file": for "expected X, got Y" messages.
    std::string describe() const;
};

// A file's tokens, shared by every loop, macro and include that replays them.
struct TokenFile {
    std::string path;
    std::vector<Token> tokens; // ends with one TokenKind::end token
};

// Throws Error(scene) at the position of an unterminated string or comment or a stray character.
std::shared_ptr<const TokenFile> tokenize(const std::string& text, const std::string& path);

} // namespace glint::pov
