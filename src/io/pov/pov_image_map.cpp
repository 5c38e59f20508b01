// image_map { [BITMAP_TYPE] "file" [gamma G | srgb] [premultiplied B] MODIFIERS } (POV-Ray 3.7
// reference §3.4.7.6 "Image Map", §3.4.7.7 "Bitmap Modifiers"), read into Pigment::image; the
// IR's `image` texture with its POV-Ray projections draws it (plugins/texture/image.cpp). The
// file is looked for as POV-Ray does: the scene's folder, +L folders, the system include folder.
#include "pov_reader.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

namespace glint::pov {

namespace {

const std::set<std::string> k_bitmap_types = {"exr", "gif", "hdr", "iff", "jpeg", "pgm",
                                              "png", "ppm", "sys", "tga", "tiff"};

// The file extension of a BITMAP_TYPE, for a name written without one.
std::string extension_of(const std::string& type) {
    if (type == "jpeg") return ".jpg";
    if (type == "tiff") return ".tif";
    return "." + type;
}

// A number read as one of the small integer codes (map_type, interpolate); -1 when it is none
// (not finite, or far outside any code: no float-to-int overflow).
int code_of(double v) {
    return std::isfinite(v) && v >= 0.0 && v < 1000.0 ? static_cast<int>(v) : -1;
}

std::string as_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

bool Reader::image_map_block(const Token& keyword, Pigment& p) {
    const Nesting guard(*this, keyword.loc);
    expect("{", "after image_map");
    ImageMap m;
    if (peek().is_word("function")) {
        unsupported(next(), "image_map function");
        skip_past("}", keyword);
        return false;
    }
    if (peek().kind == TokenKind::identifier && k_bitmap_types.count(peek().text))
        m.format = next().text;
    const Token at = peek();
    const std::string name = string_expr();
    auto found = find_file(name, at.loc);
    if (!found && std::filesystem::path(name).extension().empty() && !m.format.empty())
        found = find_file(name + extension_of(m.format), at.loc);
    // When it is not found, the name goes on as written and the image texture reports it with
    // its location (exit 3), as a missing font is.
    m.file = found.value_or(name);
    if (m.format.empty()) {
        std::string ext = std::filesystem::path(m.file).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        m.format = ext.empty() ? "" : ext.substr(1);
    }
    if (m.format == "sys" || m.format == "iff" || m.format == "gif") {
        unsupported(keyword, "image_map " + m.format + " file");
        skip_past("}", keyword);
        return false;
    }
    // gamma and premultiplied come right after the file name (§3.4.7.6.2, §3.4.7.6.4); POV-Ray
    // 3.7 cannot parse them after another modifier.
    for (;;) {
        if (peek().is_word("gamma")) {
            next();
            if (peek().is_word("srgb")) {
                next();
                m.gamma_srgb = true;
            } else {
                const Token g = peek();
                m.gamma = number();
                if (!(*m.gamma > 0.0)) fail(g.loc, "image_map gamma must be positive (or srgb)");
            }
        } else if (peek().is_word("premultiplied")) {
            unsupported(next(), "image_map premultiplied");
            skip_past("}", keyword);
            return false;
        } else {
            break;
        }
    }
    for (;;) {
        const Token t = next();
        if (t.is("}")) break;
        if (t.kind == TokenKind::end) fail(keyword.loc, "image_map is not closed (expected '}')");
        if (t.is_word("gamma") || t.is_word("premultiplied")) {
            fail(t.loc, "image_map " + t.text + " must follow the file name");
        } else if (t.is_word("map_type")) {
            const Token n = peek();
            const double v = number();
            m.map_type = code_of(v);
            if (m.map_type != 0 && m.map_type != 1 && m.map_type != 2 && m.map_type != 5) {
                unsupported(n, "image_map map_type " + as_text(v));
                skip_past("}", keyword);
                return false;
            }
        } else if (t.is_word("once")) {
            m.once = true;
        } else if (t.is_word("interpolate")) {
            const Token n = peek();
            const double v = number();
            m.interpolate = code_of(v);
            if (m.interpolate < 0 || m.interpolate == 1 || m.interpolate > 4) {
                // 0 none, 2 bilinear, 3 bicubic, 4 normalized distance (§3.4.7.7.3).
                unsupported(n, "image_map interpolate " + as_text(v));
                skip_past("}", keyword);
                return false;
            }
        } else if (t.is_word("filter") || t.is_word("transmit")) {
            if (!peek().is_word("all")) {
                unsupported(t, "image_map " + t.text + " of a palette index");
                skip_past("}", keyword);
                return false;
            }
            next();
            (t.is_word("filter") ? m.filter_all : m.transmit_all) = number();
        } else if (t.is_word("use_alpha")) {
            unsupported(t, "image_map " + t.text);
            skip_past("}", keyword);
            return false;
        } else {
            fail(t.loc, "expected map_type, once, interpolate, filter, transmit, gamma or '}' in "
                        "image_map, got " +
                            t.describe());
        }
    }
    p.kind = Pigment::Kind::image;
    p.image = std::move(m);
    return true;
}

} // namespace glint::pov
