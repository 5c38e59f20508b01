#include "validate_text.h"

#include "glint/geometry/font.h"

#include <cmath>
#include <filesystem>

namespace glint {

namespace {

namespace fs = std::filesystem;

// Where POV-Ray's fonts are installed (Debian's povray-includes, and a source build's prefix).
const char* const k_font_folders[] = {"/usr/share/povray-3.7/include",
                                      "/usr/local/share/povray-3.7/include"};

// POV-Ray's search order for files a scene names (reference §2.3.4.2 "Library_Path"): the folder
// of the file that names it, then the library folders; an absolute name is taken as it is.
std::optional<std::string> find_font(const std::string& name, const std::string& scene_file,
                                     std::string& searched) {
    std::error_code ec;
    if (fs::path(name).is_absolute()) {
        if (fs::is_regular_file(name, ec)) return name;
        searched = "an absolute path";
        return std::nullopt;
    }
    std::vector<fs::path> folders{fs::path(scene_file).parent_path()};
    for (const char* f : k_font_folders) folders.emplace_back(f);
    for (const fs::path& f : folders) {
        const fs::path candidate = f / name;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
        searched += (searched.empty() ? "" : ", ") + (f.empty() ? std::string(".") : f.string());
    }
    return std::nullopt;
}

} // namespace

void read_text_shape(ObjectReader& r, double max_c, ShapeDesc& shape) {
    auto text = std::make_shared<TextDesc>();
    const auto font = r.required_string("font");
    const auto string = r.required_string("string");
    if (string && string->empty()) r.error("string", "empty (expected at least one character)");
    if (!r.has("thickness"))
        r.error("thickness", "missing (expected a number > 0)");
    else
        text->thickness = r.positive_number("thickness", 1.0, max_c);
    text->offset = r.vec3("offset", Vec3d(0.0));
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(text->offset[i]) || std::fabs(text->offset[i]) > max_c) {
            r.error("offset",
                    "out of range (expected coordinates within +-" + format_number(max_c) + ")");
            break;
        }
    if (!font || !string || string->empty()) return;
    text->font = *font;
    text->string = *string;
    std::string searched;
    const auto path = find_font(*font, r.node().loc.file, searched);
    if (!path)
        throw Error(ErrorKind::missing_file, r.loc("font"),
                    r.subject("font") + ": font \"" + *font + "\" not found (looked in " +
                        searched + ")");
    text->font_path = *path;
    TextLayout layout = layout_text(*path, *string, text->thickness, text->offset, r.loc("font"));
    if (layout.glyphs.empty()) {
        r.error("string", "no visible glyph in \"" + *string +
                              "\" (expected a character the "
                              "font draws)");
        return;
    }
    text->glyphs = std::move(layout.glyphs);
    shape.text = std::move(text);
}

} // namespace glint
