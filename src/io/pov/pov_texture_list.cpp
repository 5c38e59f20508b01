// A block pattern of textures, `texture { checker texture {A} texture {B} … }` (reference
// manual "Texture Maps": checker, hexagon and brick take a list of textures). When the textures
// differ only in pigment it is read as the same pattern over their pigments: each point of a
// block pattern takes one entry whole (there is no blend between entries), so shading the
// entry's texture and shading its pigment with the shared finish are the same computation, and
// the material stays a single texture. Otherwise it is a texture_map (Texture::map) over the
// pattern, whose values 0 and 1 (0, ½ and 1 for a hexagon) on the cells of its textures pick
// those entries whole. Layered textures as entries are reported unsupported.
#include "pov_reader.h"

namespace glint::pov {

namespace {

bool same_vector(const Vector& a, const Vector& b) {
    return a.c == b.c;
}

bool same_finish(const Finish& a, const Finish& b) {
    return same_vector(a.ambient, b.ambient) && same_vector(a.emission, b.emission) &&
           a.diffuse == b.diffuse && a.brilliance == b.brilliance && a.phong == b.phong &&
           a.phong_size == b.phong_size && a.specular == b.specular && a.roughness == b.roughness &&
           a.metallic == b.metallic && same_vector(a.reflection, b.reflection) &&
           a.reflection_min.has_value() == b.reflection_min.has_value() &&
           (!a.reflection_min || same_vector(*a.reflection_min, *b.reflection_min)) &&
           a.reflection_falloff == b.reflection_falloff &&
           a.reflection_metallic == b.reflection_metallic &&
           a.reflection_exponent == b.reflection_exponent && a.fresnel == b.fresnel &&
           a.conserve_energy == b.conserve_energy && a.ior == b.ior;
}

} // namespace

bool Reader::texture_list_pattern(const Token& keyword, Texture& tx) {
    const std::string& w = keyword.text;
    const int count = w == "hexagon" ? 3 : 2;
    std::vector<Texture> entries;
    for (int i = 0; i < count; ++i) {
        if (i) optional_comma();
        if (!peek().is_word("texture"))
            fail(peek().loc, "expected texture { … } as entry " + std::to_string(i + 1) +
                                 " of the " + w + " texture, got " + peek().describe());
        next();
        entries.push_back(texture_block(m_default_texture));
    }
    Pigment p;
    p.kind = w == "checker"   ? Pigment::Kind::checker
             : w == "hexagon" ? Pigment::Kind::hexagon
                              : Pigment::Kind::brick;
    p.given = true;
    bool whole = false; // the entries differ in more than pigment: a texture_map
    for (const Texture& e : entries) {
        if (!e.layers.empty() || e.map) {
            unsupported(keyword, "texture pattern " + w + " of layered textures or texture_maps");
            return false;
        }
        whole = whole || e.normal || !same_finish(e.finish, entries[0].finish);
    }
    if (whole) {
        auto map = std::make_shared<TextureMap>();
        map->pattern = std::move(p);
        for (int i = 0; i < count; ++i) {
            tx.uses.insert(tx.uses.end(), entries[i].uses.begin(), entries[i].uses.end());
            entries[i].uses.clear();
            map->entries.emplace_back(static_cast<double>(i) / (count - 1), std::move(entries[i]));
        }
        tx.map = std::move(map);
        tx.layers.clear();
        tx.normal.reset();
        return true;
    }
    Vector* colours[3] = {&p.color1, &p.color2, &p.color3};
    for (int i = 0; i < count; ++i) {
        Pigment& entry = entries[i].pigment;
        if (entry.kind == Pigment::Kind::color && entry.uses.empty())
            *colours[i] = entry.color;
        else
            p.slots[i] = std::make_shared<const Pigment>(std::move(entry));
        tx.uses.insert(tx.uses.end(), entries[i].uses.begin(), entries[i].uses.end());
    }
    tx.pigment = std::move(p);
    tx.finish = entries[0].finish;
    tx.normal.reset();
    tx.layers.clear();
    return true;
}

} // namespace glint::pov
