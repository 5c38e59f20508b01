// POV-Ray's texture_map (reference manual "Texture Maps"): `texture { PATTERN modifiers
// texture_map { [v TEXTURE ITEMS] … } }`, read into Texture::map: the pattern with its modifiers
// as a pattern pigment (its colour map unused) and the entries as whole textures. The povray
// material shades the entries whole and blends them (plugins/material/povray.cpp); the IR gives
// it `texture_pattern` and `texture_map` (pov_ir_textures.cpp).
#include "pov_reader.h"

namespace glint::pov {

void Reader::texture_map_pattern(const Token& keyword, Texture& tx, const char* close) {
    TextureMap map;
    map.pattern.given = true;
    bool read_map = false;
    bool supported = true;
    pigment_body(map.pattern, close, [&](const Token& k) {
        if (!k.is_word("texture_map")) return false;
        const Token t = next();
        expect("{", "after texture_map");
        for (;;) {
            const Token e = next();
            if (e.is("}")) break;
            if (e.kind == TokenKind::end)
                fail(t.loc, "the texture_map is not closed (expected '}')");
            if (!e.is("["))
                fail(e.loc, "expected '[' to open a texture_map entry or '}', got " + e.describe());
            const double value = number();
            optional_comma();
            Texture entry = m_default_texture;
            texture_body(entry, "]");
            if (!entry.layers.empty()) {
                unsupported(e, "a layered texture in a texture_map");
                supported = false;
            }
            if (entry.map) {
                unsupported(e, "a texture_map inside a texture_map");
                supported = false;
            }
            if (!map.entries.empty() && value < map.entries.back().first) {
                unsupported(e, "texture_map entries out of order");
                supported = false;
            }
            map.entries.emplace_back(value, std::move(entry));
        }
        if (map.entries.empty()) fail(t.loc, "empty texture_map (expected 1 to 256 entries)");
        if (map.entries.size() > 256) fail(t.loc, "more than 256 texture_map entries");
        read_map = true;
        return true;
    });
    if (map.pattern.map_given)
        fail(keyword.loc, "the pattern of a texture takes a texture_map, not a colour or pigment "
                          "map (expected texture_map)");
    if (!read_map)
        fail(keyword.loc,
             "expected texture_map after the texture's pattern '" + keyword.text + "'");
    if (map.pattern.kind != Pigment::Kind::pattern || !supported) return;
    // What the block wrote after the pattern places the whole texture, its entries too.
    for (auto& [value, entry] : map.entries) {
        apply_transform(entry, map.pattern.transform);
        tx.uses.insert(tx.uses.end(), entry.uses.begin(), entry.uses.end());
        entry.uses.clear();
    }
    tx.map = std::make_shared<const TextureMap>(std::move(map));
    tx.layers.clear();
    tx.normal.reset();
}

} // namespace glint::pov
