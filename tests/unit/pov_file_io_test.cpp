// POV-Ray's file I/O directives in the SDL reader (src/io/pov/pov_file_io.h,
// pov_file_directives.cpp; docs/povray-import.md "File I/O"): what #write writes (measured on
// POV-Ray 3.7.0.10), write → read round trips against POV-Ray's own #debug output, append,
// defined() at the end of a file, data files as scene inputs, nothing written to disk, and the
// golden error texts.
#include "glint/io/pov_import.h"
#include "io/pov/pov_file_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace glint;
namespace fs = std::filesystem;

namespace {

class CapturingLogger final : public Logger {
  public:
    void log(LogLevel level, const std::string& message) override {
        lines.push_back((level == LogLevel::warning ? "warning: " : "") + message);
    }
    // The text of each #debug line.
    std::vector<std::string> debug() const {
        std::vector<std::string> out;
        for (const std::string& l : lines)
            if (auto at = l.find(": #debug: "); at != std::string::npos)
                out.push_back(l.substr(at + 10));
        return out;
    }
    std::vector<std::string> lines;
};

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("glint-pov-fileio-" + name + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
}

std::vector<std::string> lines_of(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

// The diagnostics of reading `text` as dir/t.pov, each "file:line:col: error: …" with the folder
// left out, and the error's kind.
std::vector<std::string> errors_of(const fs::path& dir, const std::string& text,
                                   ErrorKind* kind = nullptr) {
    const fs::path file = write(dir, "t.pov", text);
    try {
        (void)load_pov_file(file.string(), {}, nullptr);
    } catch (const Error& e) {
        if (kind) *kind = e.kind();
        std::vector<std::string> out;
        for (const Diagnostic& d : e.diagnostics()) {
            std::string s = d.format();
            for (std::size_t at; (at = s.find(dir.string() + "/")) != std::string::npos;)
                s.erase(at, dir.string().size() + 1);
            out.push_back(s);
        }
        return out;
    }
    return {};
}

std::vector<std::string> errors_of(const std::string& text, ErrorKind* kind = nullptr) {
    return errors_of(scratch("err"), text, kind);
}

pov::Vector vec(std::initializer_list<double> c, bool color = false) {
    pov::Vector v;
    v.size = static_cast<int>(c.size());
    std::copy(c.begin(), c.end(), v.c.begin());
    v.color = color;
    return v;
}

} // namespace

// Measured with `povray +Iw.pov` on #write (F, 5, ",", -123.45, …): floats are printf's %g and
// vectors "<x,y,z> " with a trailing space; colours are refused ("Expected 'string', colour
// identifier found"); `uint16be <257, 2, 3>` wrote 01 01 00 02 00 03 and `sint8 -1` ff.
TEST(PovFileIo, WrittenTextIsWhatPovRayWrites) {
    using pov::written_text;
    EXPECT_EQ(written_text(5.0), "5");
    EXPECT_EQ(written_text(-123.45), "-123.45");
    EXPECT_EQ(written_text(1.0 / 3.0), "0.333333");
    EXPECT_EQ(written_text(1e20), "1e+20");
    EXPECT_EQ(written_text(1e-7), "1e-07");
    EXPECT_EQ(written_text(-0.0), "-0");
    EXPECT_EQ(written_text(1234567.0), "1.23457e+06");
    EXPECT_EQ(written_text(std::string("\"a\"\t")), "\"a\"\t");
    EXPECT_EQ(written_text(vec({1, 2, 3})), "<1,2,3> ");
    EXPECT_EQ(written_text(vec({1.0 / 3.0, -2, 1e10})), "<0.333333,-2,1e+10> ");
    EXPECT_EQ(written_text(vec({1, 2})), "<1,2> ");
    EXPECT_EQ(written_text(vec({1, 2, 3, 4, 5})), "<1,2,3,4,5> ");
    EXPECT_FALSE(written_text(vec({1, 0.5, 0, 0, 0}, true)));
    EXPECT_FALSE(written_text(std::monostate{}));
}

TEST(PovFileIo, BinaryWordsRoundClampAndOrderTheirBytes) {
    using pov::binary_word;
    using pov::written_binary;
    EXPECT_EQ(written_binary(65.0, *binary_word("uint8")), "A");
    EXPECT_EQ(written_binary(vec({257, 2, 3}), *binary_word("uint16be")),
              std::string("\x01\x01\x00\x02\x00\x03", 6));
    EXPECT_EQ(written_binary(-1.0, *binary_word("sint8")), "\xff");
    EXPECT_EQ(written_binary(300.0, *binary_word("uint8")), "\xff"); // clamped to 255
    EXPECT_EQ(written_binary(-5.0, *binary_word("uint8")), std::string(1, '\0'));
    EXPECT_EQ(written_binary(66.6, *binary_word("uint8")), "C"); // rounded to 67
    EXPECT_EQ(written_binary(-2.0, *binary_word("sint16le")), "\xfe\xff");
    EXPECT_EQ(written_binary(1e12, *binary_word("sint32be")), "\x7f\xff\xff\xff");
    EXPECT_EQ(written_binary(-1e12, *binary_word("sint32le")), std::string("\0\0\0\x80", 4));
    EXPECT_EQ(written_binary(258.0, *binary_word("uint16le")), "\x02\x01");
    EXPECT_FALSE(binary_word("uint32be")); // the manual: unsigned 32-bit words are not supported
    EXPECT_FALSE(written_binary(std::string("x"), *binary_word("uint8")));
}

// A scene that writes floats, vectors and strings, appends, reads them back in a loop on
// defined() and prints them: glint's #debug lines are POV-Ray 3.7's, and glint leaves no file.
TEST(PovFileIo, WriteAppendAndReadBackMatchPovRay) {
    const fs::path dir = scratch("roundtrip");
    const std::string scene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#declare V = <1/3, -2, 1e10>;
#fopen F "data.txt" write
#write (F, "\"Testing 123\",", 5, ",", -123.45, ",", V, ",\n")
#write (F <1, 2>, ",", 1e-7, ",")
#fclose F
#fopen F "data.txt" append
#write (F, "\"tab\tand \\\"quote\\\"\",", <1,2,3,4,5>, ",", -0, "\n")
#fclose F
#declare N = 0;
#fopen F "data.txt" read
#while (defined(F))
  #read (F, Item)
  #declare N = N + 1;
  #switch (N)
    #case (1) #case (7) #debug concat("string: ", Item, "\n") #break
    #case (4) #debug concat("vector: ", vstr(3, Item, ",", 0, 6), "\n") #break
    #case (5) #debug concat("vector: ", vstr(2, Item, ",", 0, 6), "\n") #break
    #case (8) #debug concat("vector: ", vstr(5, Item, ",", 0, 6), "\n") #break
    #else #debug concat("float: ", str(Item, 0, 9), "\n")
  #end
  #undef Item // POV-Ray refuses to read into an identifier that holds a 2- or 5-vector
#end
#debug concat("items: ", str(N, 0, 0), "\n")
camera { location -z look_at 0 }
)";
    const fs::path file = write(dir, "w.pov", scene);
    CapturingLogger log;
    (void)load_pov_file(file.string(), {}, &log);
    EXPECT_FALSE(fs::exists(dir / "data.txt")) << "glint wrote a file";
    ASSERT_EQ(std::system(("cd '" + dir.string() +
                           "' && povray +Iw.pov +W1 +H1 -D -F +GDpovray.txt >/dev/null 2>&1")
                              .c_str()),
              0)
        << "POV-Ray 3.7 (Debian package povray) must be installed: tools/dev installs it";
    const std::vector<std::string> expected = lines_of(dir / "povray.txt");
    ASSERT_EQ(expected.size(), 10u);
    EXPECT_EQ(expected.back(), "items: 9");
    EXPECT_EQ(log.debug(), expected);
    // One line for the file written, with its size (POV-Ray's file on disk: the same bytes).
    const std::string logged = "warning: " + file.string() + ":4:1: #fopen: \"data.txt\": " +
                               std::to_string(fs::file_size(dir / "data.txt")) +
                               " bytes kept in memory for this parse, not written to disk (a "
                               "scene never writes files)";
    EXPECT_EQ(std::count(log.lines.begin(), log.lines.end(), logged), 1) << log.lines.front();
}

// Reading past the last item closes the file and undeclares its handle (reference §3.3.2.3.3);
// measured on POV-Ray 3.7: an item with no comma after it closes the file at once, a trailing
// comma when the next item is asked for, and the variables left keep their values.
TEST(PovFileIo, DefinedBecomesFalseAtTheEndOfTheFile) {
    const fs::path dir = scratch("eof");
    CapturingLogger log;
    write(dir, "a.txt", "1,2,3");
    write(dir, "b.txt", "1,2,3,\n");
    (void)load_pov_file(write(dir, "e.pov", R"(#version 3.7;
#macro Drain(Name)
  #declare A = -1; #declare B = -1;
  #fopen F Name read
  #while (defined(F))
    #read (F, A, B)
    #debug concat(Name, ": ", str(A, 0, 0), " ", str(B, 0, 0), " ",
                  str(defined(F), 0, 0), "\n")
  #end
  #fclose F // a closed handle is passed over, as POV-Ray does
#end
Drain("a.txt") Drain("b.txt")
)")
                            .string(),
                        {}, &log);
    // POV-Ray 3.7's #debug output of this scene (both files end within the second #read).
    EXPECT_EQ(log.debug(), (std::vector<std::string>{"a.txt: 1 2 1", "a.txt: 3 2 0", "b.txt: 1 2 1",
                                                     "b.txt: 3 2 0"}));
}

// POV-Ray reads a data file item by item: binary words after the items read are no error until
// a #read reaches them (tests/data/pov/file_io.pov, the fuzz seed, does this).
TEST(PovFileIo, BytesTheLexerRefusesAreAnErrorOnlyWhereTheReadingReachesThem) {
    const fs::path dir = scratch("binary");
    const std::string scene = "#version 3.7;\n#fopen F \"d.txt\" write\n"
                              "#write (F, \"1,2,\", uint8 200)\n#fclose F\n"
                              "#fopen F \"d.txt\" read\n#read (F, A, B)\n";
    EXPECT_TRUE(errors_of(dir, scene + "sphere { A, B }\n").empty());
    EXPECT_EQ(errors_of(dir, scene + "#read (F, C)\n"),
              std::vector<std::string>{"d.txt:1:5: error: unexpected character '\\x200'"});
    // In a file on the disk the message does not quote the byte.
    write(dir, "disk.txt", "3, \x01");
    EXPECT_EQ(errors_of(dir, "#version 3.7;\n#fopen F \"disk.txt\" read\n#read (F, A)\n"
                             "#read (F, B)\n"),
              std::vector<std::string>{"disk.txt:1:4: error: #read: data file \"disk.txt\": not "
                                       "POV-Ray data as far as glint can read it (its text is not "
                                       "shown)"});
}

// A data file in the scene's folder is found as includes are, feeds the scene (a radius here)
// and is one of the scene's inputs (what --stats and outputs may not name, what merge hashes).
TEST(PovFileIo, ADataFileInTheScenesFolderIsReadAndIsAnInput) {
    const fs::path dir = scratch("input");
    write(dir, "radius.txt", "2.5, \"label\"\n");
    const fs::path file = write(dir, "s.pov", R"(#version 3.7;
#fopen R "radius.txt" read
#read (R, Radius, Label)
sphere { 0, Radius }
)");
    std::vector<std::string> files;
    const ir::NodePtr doc = load_pov_file(file.string(), {}, nullptr, nullptr, &files);
    const ir::Node& shape = *doc->find("shapes")->value->items.at(0);
    EXPECT_EQ(shape.find("radius")->value->scalar, "2.5");
    EXPECT_EQ(files, (std::vector<std::string>{fs::canonical(file).string(),
                                               fs::canonical(dir / "radius.txt").string()}));
}

// A file written in this parse is included from memory (strings.inc's Parse_String writes
// "parse_string.tmp" and includes it), also when a stale copy lies on the disk.
TEST(PovFileIo, AnIncludeOfAWrittenFileReadsWhatTheSceneWrote) {
    const fs::path dir = scratch("include");
    write(dir, "parse_string.tmp", "#declare R = 99;\n");
    const fs::path file = write(dir, "p.pov", R"(#version 3.7;
#include "strings.inc"
Parse_String("#declare R = 1.5;")
sphere { 0, R }
#fopen M "made.inc" write
#fclose M
#if (file_exists("made.inc")) #declare R = R + 1; #end
sphere { 0, R }
)");
    std::vector<std::string> files;
    const ir::NodePtr doc = load_pov_file(file.string(), {}, nullptr, nullptr, &files);
    const auto& shapes = doc->find("shapes")->value->items;
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0]->find("radius")->value->scalar, "1.5");
    EXPECT_EQ(shapes[1]->find("radius")->value->scalar, "2.5");
    for (const std::string& f : files) EXPECT_EQ(f.find("parse_string"), std::string::npos) << f;
    EXPECT_EQ(lines_of(dir / "parse_string.tmp"), std::vector<std::string>{"#declare R = 99;"});
    EXPECT_FALSE(fs::exists(dir / "made.inc"));
}

// --- errors: the position, the subject, what was expected ---

TEST(PovFileIoErrors, AnUnknownOrClosedHandleNamesWhatWasExpected) {
    EXPECT_EQ(errors_of("#version 3.7;\n#read (G, A)\n"),
              std::vector<std::string>{"t.pov:2:8: error: #read: file handle \"G\": not open "
                                       "(expected an identifier that #fopen opened)"});
    EXPECT_EQ(errors_of("#version 3.7;\n#write (G, 1)\n"),
              std::vector<std::string>{"t.pov:2:9: error: #write: file handle \"G\": not open "
                                       "(expected an identifier that #fopen opened)"});
    const fs::path dir = scratch("past-end");
    write(dir, "d.txt", "1");
    EXPECT_EQ(errors_of(dir, "#version 3.7;\n#fopen G \"d.txt\" read\n#read (G, A)\n"
                             "#read (G, B)\n"),
              std::vector<std::string>{
                  "t.pov:4:8: error: #read: file handle \"G\": closed at the end of \"d.txt\" "
                  "by the #read at t.pov:3:1 (expected a test of defined(G) before reading on)"});
    EXPECT_EQ(errors_of(dir, "#version 3.7;\n#fopen G \"d.txt\" read\n#write (G, 1)\n"),
              std::vector<std::string>{"t.pov:3:9: error: #write: file handle \"G\": \"d.txt\" is "
                                       "open for reading (expected a file opened with write or "
                                       "append)"});
    EXPECT_EQ(errors_of(dir, "#version 3.7;\n#fopen G \"d.txt\" read\n#fopen G \"d.txt\" read\n"),
              std::vector<std::string>{"t.pov:3:8: error: #fopen: file handle \"G\": already "
                                       "declared (expected an undeclared identifier)"});
    EXPECT_EQ(errors_of(dir, "#version 3.7;\n#fopen G \"d.txt\" rw\n"),
              std::vector<std::string>{"t.pov:2:18: error: #fopen: file \"d.txt\": expected read, "
                                       "write or append after the file name, got 'rw'"});
}

// Measured: POV-Ray 3.7 reads into an undeclared identifier, a float, a 3-component vector or a
// string, and refuses the others ("Expected 'undeclared identifier', uv vector identifier").
TEST(PovFileIoErrors, AVariableOfAnotherTypeIsRefusedAsPovRayDoes) {
    const fs::path dir = scratch("types");
    write(dir, "d.txt", "1, 2, 3");
    const std::string open = "#version 3.7;\n#fopen G \"d.txt\" read\n";
    EXPECT_EQ(errors_of(dir, open + "#declare A = <1, 2>;\n#read (G, A)\n"),
              std::vector<std::string>{"t.pov:4:11: error: #read: variable \"A\": holds a "
                                       "2-component vector (expected an undeclared identifier or "
                                       "one holding a float, a 3-component vector or a string)"});
    EXPECT_EQ(errors_of(dir, open + "#declare A = rgb 1;\n#read (G, A)\n").at(0),
              "t.pov:4:11: error: #read: variable \"A\": holds a colour (expected an undeclared "
              "identifier or one holding a float, a 3-component vector or a string)");
    EXPECT_TRUE(errors_of(dir, open + "#declare A = \"s\"; #declare B = x; #declare C = 1;\n"
                                      "#read (G, A, B, C)\n")
                    .empty());
}

TEST(PovFileIoErrors, AMalformedItemIsPlacedInTheDataFileWithoutQuotingIt) {
    const fs::path dir = scratch("malformed");
    const auto read_one = [&](const std::string& data) {
        write(dir, "d.txt", data);
        return errors_of(dir, "#version 3.7;\n#fopen G \"d.txt\" read\n#read (G, A, B)\n");
    };
    EXPECT_EQ(read_one("1, secret"),
              std::vector<std::string>{"d.txt:1:4: error: #read: data file \"d.txt\": expected a "
                                       "float, a vector or a string, got a word"});
    EXPECT_EQ(read_one("1 2"),
              std::vector<std::string>{"d.txt:1:3: error: #read: data file \"d.txt\": expected ',' "
                                       "after the item, got a number"});
    EXPECT_EQ(read_one("<1>"),
              std::vector<std::string>{"d.txt:1:3: error: #read: data file \"d.txt\": expected a "
                                       "vector of 2 to 5 components, got '>'"});
    EXPECT_EQ(read_one("<1,2,3,4,5,6>"),
              std::vector<std::string>{"d.txt:1:11: error: #read: data file \"d.txt\": expected "
                                       "'>' after at most 5 components, got ','"});
    EXPECT_EQ(read_one("-<1,2>"),
              std::vector<std::string>{
                  "d.txt:1:2: error: #read: data file \"d.txt\": expected a float, got '<'"});
    EXPECT_EQ(read_one("\"open"),
              std::vector<std::string>{"d.txt:1:1: error: #read: data file \"d.txt\": not POV-Ray "
                                       "data as far as glint can read it (its "
                                       "text is not shown)"});
}

TEST(PovFileIoErrors, AMissingFileIsSearchedLikeAnInclude) {
    const fs::path dir = scratch("missing");
    ErrorKind kind = ErrorKind::render;
    const auto e = errors_of(dir, "#version 3.7;\n#fopen G \"nothere.txt\" read\n", &kind);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "t.pov:2:1: error: #fopen: file \"nothere.txt\" not found for reading "
                    "(looked in " +
                        dir.string() +
                        ", /usr/share/povray-3.7/include, /usr/local/share/povray-3.7/include)");
    EXPECT_EQ(kind, ErrorKind::scene); // as an include that is not found: exit 2
}

TEST(PovFileIoErrors, WhatCannotBeWrittenIsNamed) {
    EXPECT_EQ(errors_of("#version 3.7;\n#fopen F \"o.txt\" write\n#write (F, rgb <1, 0, 0>)\n"),
              std::vector<std::string>{"t.pov:3:12: error: #write: file \"o.txt\": cannot write a "
                                       "colour (expected a string, a float or a vector)"});
    EXPECT_EQ(errors_of("#version 3.7;\n#fopen F \"o.txt\" write\n#write (F, uint8 \"A\")\n"),
              std::vector<std::string>{"t.pov:3:18: error: #write: file \"o.txt\": cannot write a "
                                       "string (expected a float or a vector after uint8)"});
}

// A runaway writer is one of the reader's limits (exit 2, README "Limits"), not an exhausted
// memory.
TEST(PovFileIoErrors, WritingMoreThanTheLimitIsAnError) {
    ErrorKind kind = ErrorKind::render;
    const auto e = errors_of("#version 3.7;\n#declare S = \"x\";\n"
                             "#for (I, 1, 22) #declare S = concat(S, S); #end\n"
                             "#fopen F \"o.txt\" write\n"
                             "#while (1) #write (F, S) #end\n",
                             &kind);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "t.pov:5:23: error: #write: more than 256 MiB written in one parse (files "
                    "are kept in memory; a runaway #while?)");
    EXPECT_EQ(kind, ErrorKind::scene);
}

// The slow path of camera/mesh_camera/meshcam_*_demo.pov (meshcam_macros.inc): a #while loop
// in a macro that #locals vertices, makes triangles and #writes them, with colors.inc's
// hundreds of identifiers in the global table (each identifier token is looked up in every
// table), then the written mesh read back. Those scenes run 307 200 iterations (~45 s in glint,
// 190 s parse in POV-Ray 3.7); this is the same code at 24 x 16. The result, not the time, is
// asserted: all 768 triangles arrive in one mesh both ways.
TEST(PovFileIo, MeshCameraLoopWritesAndReadsBackItsMesh) {
    const fs::path dir = scratch("meshcam");
    const std::string loop =
        "#include \"colors.inc\"\n"
        "#macro Grid(W, H, File)\n"
        " #fopen F File write\n #write (F, \"mesh {\\n\")\n"
        " mesh {\n #local r = 0;\n #while (r < H)\n  #local c = 0;\n  #while (c < W)\n"
        "   #local a = <c, r, 1>; #local b = a + x; #local d = a + y;\n"
        "   triangle { a, b, d } triangle { b, b + y, d }\n"
        "   #write (F, \"triangle{<\", str(a.x,0,16), \",\", str(a.y,0,16), \",1>,<\",\n"
        "          str(b.x,0,16), \",\", str(b.y,0,16), \",1>,<\", str(d.x,0,16), \",\",\n"
        "          str(d.y,0,16), \",1>}\\n\")\n"
        "   #write (F, \"triangle{<\", vstr(3, b, \",\", 0, 16), \">,<\",\n"
        "          vstr(3, b + y, \",\", 0, 16), \">,<\", vstr(3, d, \",\", 0, 16), \">}\\n\")\n"
        "   #local c = c + 1;\n  #end\n  #local r = r + 1;\n #end\n }\n"
        " #write (F, \"}\\n\")\n #fclose F\n#end\n";
    const fs::path made = write(dir, "made.pov", loop + "object { Grid(24, 16, \"m.inc\") }\n");
    const fs::path back = write(dir, "back.pov",
                                loop + "#declare M = Grid(24, 16, \"m.inc\")\n"
                                       "object { #include \"m.inc\" }\n");
    for (const fs::path& p : {made, back}) {
        ir::NodePtr doc = load_pov_file(p.string(), {}, nullptr);
        const ir::Node& shapes = *doc->find("shapes")->value;
        ASSERT_EQ(shapes.items.size(), 1u) << p;
        EXPECT_EQ(shapes.items[0]->find("triangles")->value->items.size(), 768u) << p;
    }
}
