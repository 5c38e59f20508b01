#pragma once
// The files behind POV-Ray's #fopen, #read, #write and #fclose (reference §3.3.2.3 "File I/O
// Directives"), without the disk for writing: a scene is input on a render farm, not a program
// with write access, so `write` and `append` fill an in-memory table that lives for one parse.
// A scene that writes a file and reads or includes it back (language/fileio/fileio.pov,
// strings.inc's Parse_String) sees what it wrote; nothing is written (docs/povray-import.md).
// The directives' syntax is read in pov_file_directives.cpp; this file holds the data.
#include "glint/core/error.h"
#include "pov_lexer.h"
#include "pov_value.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint::pov {

enum class OpenMode { read, write, append };

// The items of a data file (reference §3.3.2.3.3): float literals (a leading + or - allowed),
// vector literals of 2 to 5 such floats, and string literals, separated by commas.
class DataReader {
  public:
    // `tokens`: the data file tokenised by the SDL lexer (same literals, same escapes). A file
    // the lexer stopped in (a stray byte) is read up to there, and `error` is thrown where the
    // reading reaches it: POV-Ray reads items one by one, so text after the last item read
    // (binary words, say) is no error.
    DataReader(std::shared_ptr<const TokenFile> tokens, std::optional<Diagnostic> error)
        : m_file(std::move(tokens)), m_error(std::move(error)) {}
    // The file's text as a DataReader: tokenised up to the first character the lexer refuses.
    // `shown`: whether the lexer's message may quote the file (a file the scene wrote); else it
    // says only that the text is not data.
    static DataReader of_text(const std::string& text, const std::string& path, bool shown);
    // The next item, or nothing when the file has no more. Throws Error(scene) at a malformed
    // item with its position; the message names the kind of token, never the file's text (a
    // data file may be any readable file).
    std::optional<Value> next();
    // True once an item was not followed by a comma, or nothing was left: POV-Ray 3.7 then
    // closes the file (measured: "1,2,3" closes with the 3, "1,2,3," one #read later).
    bool ended() const { return m_ended; }
    const std::string& path() const { return m_file->path; }

  private:
    const Token& at() const { return m_file->tokens[m_pos]; }
    // At the end of the tokens: the end of the file, or the lexer's error there (thrown).
    bool at_end() const;
    double signed_number();
    [[noreturn]] void malformed(const Token& t, const std::string& expected) const;

    std::shared_ptr<const TokenFile> m_file;
    std::size_t m_pos = 0;
    std::optional<Diagnostic> m_error;
    bool m_ended = false;
};

// #write's binary words (reference §3.3.2.3.4): uint8, sint8, uint16be/le, sint16be/le,
// sint32be/le. Nothing for another word.
struct BinaryWord {
    int bytes = 1;
    bool is_signed = false;
    bool big_endian = false;
};
std::optional<BinaryWord> binary_word(const std::string& keyword);

// What #write puts in the file for a value, or nothing for a value it cannot write (a colour,
// an array, a scene item). Measured on POV-Ray 3.7: floats as printf's %g ("0.333333",
// "1e+20", "-0"), vectors as "<x,y,z> " with each component %g and a trailing space.
std::optional<std::string> written_text(const Value& v);
// The same value as binary words, each rounded to the nearest integer and clamped to the word's
// range (a vector writes each component). Nothing for a value other than a float or a vector.
std::optional<std::string> written_binary(const Value& v, const BinaryWord& word);

class FileTable {
  public:
    // Past this many bytes written in one parse the read fails (a runaway #while would
    // otherwise fill the memory): Error(scene), exit 2, as the reader's other limits.
    static constexpr std::size_t k_max_bytes = std::size_t(256) << 20;

    struct Open {
        OpenMode mode = OpenMode::read;
        std::string name; // as the scene wrote it
        SourceLoc opened;
        std::optional<DataReader> reader; // mode read
    };
    // A handle that a #read closed at the end of its file: for the error of a later #read.
    struct ClosedAtEnd {
        std::string name;
        SourceLoc read_at;
    };
    struct Written {
        std::string name;
        SourceLoc first; // the first #fopen that wrote it
        std::string text;
    };

    // `write` starts the in-memory file empty; `append` continues what this parse wrote (a file
    // this parse did not write starts empty: the disk is not read for it).
    void open_for_writing(const std::string& handle, const std::string& name, OpenMode mode,
                          const SourceLoc& at);
    void open_for_reading(const std::string& handle, const std::string& name, DataReader reader,
                          const SourceLoc& at);
    Open* find(const std::string& handle);
    void close(const std::string& handle) { m_open.erase(handle); }
    void close_at_end(const std::string& handle, const SourceLoc& read_at);
    const ClosedAtEnd* closed_at_end(const std::string& handle) const;
    // Appends to the file open under `handle` (opened for writing). Throws Error(scene) past
    // k_max_bytes in all.
    void write(const Open& file, const std::string& bytes, const SourceLoc& at);
    // The text this parse wrote under `name`, or null.
    const std::string* written(const std::string& name) const;
    // Every file written, in the order they were first opened.
    const std::vector<Written>& written_files() const { return m_written; }
    // Files read from the disk: scene inputs, like includes.
    void add_input(const std::string& path);
    const std::vector<std::string>& inputs() const { return m_inputs; }

  private:
    std::map<std::string, Open> m_open;
    std::map<std::string, ClosedAtEnd> m_closed_at_end;
    std::vector<Written> m_written;
    std::vector<std::string> m_inputs;
    std::size_t m_bytes = 0;
};

} // namespace glint::pov
