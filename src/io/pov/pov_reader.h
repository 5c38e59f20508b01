#pragma once
// The SDL interpreter: it reads a .pov file and its includes token by token, runs the
// directives (reference §3.3.2 "Language Directives") as it goes, and collects the scene items
// the file declares. pov_to_ir.cpp (with pov_ir_*.cpp) turns the result into glint's scene IR.
#include "glint/core/log.h"
#include "glint/io/pov_import.h"
#include "pov_file_io.h"
#include "pov_lexer.h"
#include "pov_value.h"

#include <functional>
#include <map>
#include <set>
#include <unordered_map>

namespace glint::pov {

// What the file leaves behind once it has been read.
struct PovScene {
    std::optional<Camera> camera;
    std::vector<Light> lights;
    // Top-level objects, each with the default texture in force when it was parsed.
    struct Placed {
        std::shared_ptr<const Object> object;
        Texture default_texture;
    };
    std::vector<Placed> objects;
    Vector background{{0.0, 0.0, 0.0, 0.0, 0.0}, 5, true};
    // sky_sphere: its pigments, bottom first (transforms included), seen by rays that hit
    // nothing; empty without a sky_sphere.
    std::vector<Pigment> sky;
    SourceLoc sky_loc;
    std::optional<Fog> fog;
    Vector ambient_light{{1.0, 1.0, 1.0, 0.0, 0.0}, 5, true};
    std::optional<double> assumed_gamma;
    int max_trace_level = 5;
    double adc_bailout = 1.0 / 255.0;
    double version = 3.62; // no #version: POV-Ray 3.7 parses with the 3.62 rules
    bool uses_clock = false;
    // Every unsupported feature met, in order of first use, with its first location and count.
    struct Feature {
        std::string name;
        SourceLoc first;
        int count = 0;
        std::uint64_t order = 0;
    };
    std::vector<Feature> unsupported;
};

class Reader {
  public:
    Reader(const PovOptions& options, Logger* log);
    PovScene read(const std::string& path);
    // Every file read: the scene, its includes and the data files it read (#fopen … read).
    std::vector<std::string> files() const {
        std::vector<std::string> out;
        for (const auto& [path, file] : m_files) out.push_back(path);
        for (const std::string& path : m_file_table.inputs()) out.push_back(path);
        return out;
    }

  private:
    struct Macro {
        std::shared_ptr<const TokenFile> file;
        std::size_t body = 0; // index of the first body token
        std::vector<std::string> params;
        std::vector<bool> optional;
        SourceLoc loc;
    };
    struct Symbol {
        Value value;
        std::shared_ptr<const Macro> macro;
        // A macro parameter given a bare identifier refers to it (reference §3.3.2.8.4: the
        // macro may #declare the parameter to hand a value back): the table and the name.
        std::optional<std::pair<std::size_t, std::string>> alias;
    };
    // Hashed: every identifier token is looked up (is it a macro?) in every table of the stack,
    // and the global table holds the thousands of names colors.inc and textures.inc declare;
    // a sorted map made these string comparisons most of a loop-heavy parse. Nothing iterates
    // a table, so its order does not matter.
    using Table = std::unordered_map<std::string, Symbol>;
    enum class FrameKind { main, include, macro };
    struct Frame {
        std::shared_ptr<const TokenFile> file;
        std::size_t pos = 0;
        FrameKind kind = FrameKind::main;
        std::size_t conds = 0; // size of m_conds when the frame started
        // Tokens read ahead from the includer before the include began; they follow it.
        std::vector<Token> resume;
    };
    enum class CondKind { if_, while_, for_, switch_, macro };
    struct Cond {
        Cond(CondKind k, SourceLoc l) : kind(k), loc(std::move(l)) {}
        CondKind kind;
        SourceLoc loc;
        std::size_t pos = 0;      // while: the condition; for: the body
        std::string variable;     // for
        double end = 0, step = 1; // for
        double value = 0;         // switch
        bool matched = false;     // switch: a clause ran
    };

    // --- the token stream (pov_reader.cpp) ---
    Token next(); // the next token after directives and macro calls
    const Token& peek();
    const Token& peek_operator(); // stops at directives (see pov_reader.cpp)
    Token fetch(bool stop_at_directive);
    bool skips_only(const Token& t) const;
    void push_back(Token t) { m_pushed.push_back(std::move(t)); }
    Token raw_next(); // the next token of the current frame, no directive processing
    void directive(const Token& t);
    void skip_to(const Token& from, bool stop_at_else, Token* stopper);
    void end_directive(const Token& t);
    void include(const Token& t);
    void invoke_macro(const Token& name, std::shared_ptr<const Macro> macro);
    void declare(const Token& t, bool local);
    void default_block();
    void define_macro(const Token& t);
    void pop_frame();
    std::shared_ptr<const TokenFile> load(const std::string& path, const SourceLoc& at);
    std::string resolve_include(const std::string& name, const SourceLoc& at) const;
    // The same search without failing: the file found, or nothing (and `searched` lists where).
    std::optional<std::string> find_file(const std::string& name, const SourceLoc& at,
                                         std::string* searched = nullptr) const;

    // --- file I/O (pov_file_directives.cpp) ---
    void file_directive(const Token& t); // #fopen, #read, #write, #fclose
    void fopen_directive(const Token& t);
    void read_directive(const Token& t, const Token& handle);
    void write_directive(const Token& handle);
    // The open file of `handle` for `directive` (read or write), or a failure saying why not.
    FileTable::Open* open_file(const Token& handle, const std::string& directive);
    DataReader data_file(const Token& t, const std::string& name);
    std::string written_path(const std::string& name) const;
    std::shared_ptr<const TokenFile> written_file(const std::string& name);
    void report_written_files();
    Token plain_next();

    // --- symbols ---
    // After #ifdef's '(' or defined's: NAME or NAME[i]…, declared or assigned (pov_defined.cpp).
    bool defined_reference();
    // The row-major position of element `index` of array `a`, which `name` names; fails at
    // `name` when the index has another number of dimensions than `a` or is out of range.
    std::size_t element_position(const Token& name, const Array& a,
                                 const std::vector<int>& index) const;
    Symbol* find(const std::string& name);
    void assign(const std::string& name, Value v, bool local);
    // Where an assignment to `name` goes: (table index, name) of the symbol, then of each
    // caller's identifier it is a macro parameter for.
    using Targets = std::vector<std::pair<std::size_t, std::string>>;
    Targets targets(const std::string& name, bool local);
    void store(const Targets& where, const Value& v);

    // --- expressions (pov_expr.cpp) ---
    Value expression(bool relational = false);
    Value logical(bool relational);
    Value relation(bool relational);
    Value additive();
    Value multiplicative();
    Value unary();
    Value postfix(Value v);
    Value primary();
    Value call(const Token& name);
    Vector vector_literal(const Token& open);
    double number();      // a float expression
    double full_number(); // with relational and logical operators
    Vec3d vec3();         // a vector expression, floats promoted
    Vector color();       // a colour expression (with or without `color`)
    std::string string_expr();
    Value any_value(); // a macro argument or a #declare's right-hand side
    bool is_item_keyword(const Token& t) const;
    bool is_object_keyword(const Token& t) const; // starts an object (a csg's child)

    // --- scene items (pov_items.cpp) ---
    void statement(const Token& t);
    std::shared_ptr<const Object> object(const Token& t);
    void solid_body(const std::string& word, Object& o);
    void poly_body(const Token& keyword, Object& o);
    // prism { … } after its `{` (pov_prism.cpp); false when it uses a spline or sweep glint
    // does not have (reported), its body then unread.
    bool prism_body(Object& o);
    void lathe_body(Object& o);
    void polygon_body(Object& o); // pov_polygon.cpp
    // Reads a linear_spline, quadratic_spline, cubic_spline or bezier_spline keyword if one is
    // next (lathe and prism): true when it did.
    bool spline_keyword(LatheSpline& spline);
    void text_body(const Token& keyword, Object& o);
    bool object_modifier(const Token& t, Object& o);
    bool transform_modifier(const Token& t, Mat4d& m);
    Mat4d transform_block();
    Pigment pigment_block(const Pigment& base);
    Material material_block(const Material& base);
    // Reads a pigment's items up to `close` ("}" for a pigment block, "]" for a pigment_map
    // entry) and consumes it.
    // A pigment's items up to `close`; `item`, when given, is offered each item first and reads
    // it when it returns true (a texture_map inside a texture's pattern).
    using ItemHook = std::function<bool(const Token&)>;
    void pigment_body(Pigment& p, const char* close = "}", const ItemHook& item = nullptr);
    // normal { … } (after the keyword), on top of `base` (a texture's normal, or the default).
    Pigment normal_block(const Pigment& base);
    // color_map / pigment_map { … } (after the keyword): the entries, or a declared map.
    // `weights`: a pigment_map of `average`, whose entries' numbers are optional weights
    // (default 1, reference manual §3.4.7.4.1).
    std::vector<MapEntry> map_block(const Token& keyword, bool pigments, bool weights = false);
    void skip_past(const char* close, const Token& from); // past the `close` of this level
    // image_map { … } (after the keyword) into `p`; false when a part glint lacks was reported
    // and the block skipped.
    bool image_map_block(const Token& keyword, Pigment& p);
    // warp { … } (after the keyword) appended to `p` (pov_warp.cpp); `classic`: a turbulence
    // warp here would be classic turbulence (no transform, warp or turbulence before it).
    void warp_block(const Token& keyword, Pigment& p, bool classic);
    Finish finish_block(const Finish& base);
    Interior interior_block(const Interior& base);
    Texture texture_block(const Texture& base);
    // A texture's items up to `close` ('}' for a block, ']' for a texture_map entry).
    void texture_body(Texture& tx, const char* close);
    // `PATTERN modifiers… texture_map { [v texture items] … }`, the rest of a texture up to
    // `close`, read into tx.map (pov_texture_map.cpp); what glint cannot express is reported.
    void texture_map_pattern(const Token& keyword, Texture& tx, const char* close);
    // `checker`, `hexagon` or `brick` followed by its textures, inside a texture block: read
    // into `tx` as that pattern over the textures' pigments (pov_texture_list.cpp); false, the
    // feature reported, when the textures differ in more than their pigments.
    bool texture_list_pattern(const Token& keyword, Texture& tx);
    Camera camera_block();
    Light light_block();
    void global_settings();
    void sky_sphere_block(const Token& keyword);
    std::vector<Pigment> sky_sphere_body(const Token& keyword);
    void fog_block(const Token& keyword);
    void skip_block(const Token& keyword);
    void skip_rest(const Token& from);
    void unsupported(const Token& t, const std::string& feature);
    void record(const Uses& uses); // into the scene's list of unsupported features
    void begin_item() { m_sinks.emplace_back(); }
    Uses end_item();
    bool starts_value(const Token& t);
    double optional_number(double absent);
    void expect(const char* punct, const char* what);
    void optional_comma();
    void skip_semicolon();
    bool next_is_word(const char* word); // without reading ahead (see skip_semicolon)
    [[noreturn]] void fail(const SourceLoc& loc, const std::string& message) const;
    // Counts one level of nesting for the life of the guard; past 256 levels the read fails
    // (the recursive descent would otherwise overflow the stack on hostile input).
    struct Nesting {
        Nesting(Reader& r, const SourceLoc& at) : reader(r) {
            if (++reader.m_nesting > 256)
                reader.fail(at, "nested more than 256 levels deep (a limit, see the README)");
        }
        ~Nesting() { --reader.m_nesting; }
        Nesting(const Nesting&) = delete;
        Nesting& operator=(const Nesting&) = delete;
        Reader& reader;
    };

    const PovOptions& m_options;
    Logger* m_log;
    PovScene m_scene;
    std::vector<Frame> m_frames;
    std::vector<Table> m_tables; // [0]: the main file's (global) table
    std::vector<Cond> m_conds;
    std::vector<Token> m_pushed;
    std::map<std::string, std::shared_ptr<const TokenFile>> m_files;
    std::size_t m_includes = 0;
    std::uint64_t m_steps = 0; // loop iterations and macro calls, against runaway scripts
    // Counts one loop iteration or macro call and polls the stop (m_options.stop): an endless
    // #while ends on a signal or --time-limit within one iteration, not at k_max_steps.
    std::uint64_t step();
    std::vector<Uses> m_sinks; // where unsupported() records, innermost item last
    std::uint64_t m_uses = 0;
    int m_nesting = 0;        // parentheses, vectors, objects and pigments being read
    std::string m_debug_text; // #debug output not yet ended by a newline
    SourceLoc m_debug_loc;
    std::vector<std::uint64_t> m_streams;
    Texture m_default_texture;
    FileTable m_file_table; // #fopen's files, written ones in memory only
};

void apply_transform(Object& o, const Mat4d& m);
void apply_transform(Texture& t, const Mat4d& m);
// Stacks `top` (and the layers on it) on `below`'s layers, and takes its uses.
void add_layer(Texture& below, Texture top);

} // namespace glint::pov
