#include "glint/image/cryptomatte.h"

#include "glint/core/murmur3.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace glint {

float cryptomatte_float(std::uint32_t hash) {
    // Specification, "Floating point conversion": a bit-for-bit copy with the 8 exponent bits
    // clamped to [1, 254]; sign and mantissa are kept.
    std::uint32_t exponent = (hash >> 23) & 0xffu;
    exponent = std::clamp(exponent, 1u, 254u);
    const std::uint32_t bits = (hash & 0x807fffffu) | (exponent << 23);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

std::uint32_t cryptomatte_bits(float id) {
    std::uint32_t bits;
    std::memcpy(&bits, &id, sizeof bits);
    return bits;
}

float cryptomatte_id(std::string_view name) {
    return cryptomatte_float(murmur3_x86_32(name, 0));
}

std::string hex8(std::uint32_t value) {
    char s[9];
    std::snprintf(s, sizeof s, "%08x", static_cast<unsigned>(value));
    return s;
}

std::string cryptomatte_object_name(std::uint32_t shape_index) {
    return "shapes[" + std::to_string(shape_index) + "]";
}

std::string cryptomatte_material_name(const std::string& name, std::uint32_t material_index) {
    return name.empty() ? "materials[" + std::to_string(material_index) + "]" : name;
}

std::string cryptomatte_key(std::string_view type_name) {
    return hex8(murmur3_x86_32(type_name, 0)).substr(0, 7);
}

namespace {

// A JSON string (RFC 8259 §7): quote, backslash and control characters escaped.
std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char u[7];
            std::snprintf(u, sizeof u, "\\u%04x", static_cast<unsigned>(c));
            out += u;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

} // namespace

std::map<std::string, std::string> cryptomatte_attributes(std::string_view type_name,
                                                          const std::vector<std::string>& names) {
    const std::string prefix = "cryptomatte/" + cryptomatte_key(type_name) + "/";
    // Sorted and without duplicates: names that coincide are one id (specification, "Names").
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::string manifest = "{";
    for (std::size_t i = 0; i < sorted.size(); ++i)
        manifest += (i ? "," : "") + json_string(sorted[i]) + ":\"" +
                    hex8(cryptomatte_bits(cryptomatte_id(sorted[i]))) + "\"";
    manifest += "}";
    return {{prefix + "name", std::string(type_name)},
            {prefix + "hash", "MurmurHash3_32"},
            {prefix + "conversion", "uint32_to_float32"},
            {prefix + "manifest", manifest}};
}

} // namespace glint
