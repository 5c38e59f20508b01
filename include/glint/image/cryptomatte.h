#pragma once
// Cryptomatte (Friedman & Jones, "Fully Automatic ID Mattes with Support for Motion Blur and
// Transparency", SIGGRAPH 2015 poster; Psyop's "Cryptomatte Specification"): names hashed with
// MurmurHash3_x86_32 into float ids, the EXR header metadata that describes a cryptomatte
// layer, and glint's names for objects and materials. docs/aovs.md "Cryptomatte".
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Ranks (id, coverage pairs) per cryptomatte AOV: the specification's suggested default of 6
// levels, i.e. the three layers {type}00, {type}01, {type}02 of R, G, B, A each.
inline constexpr int k_cryptomatte_ranks = 6;

// The uint32 hash as the float whose bits are the hash with the exponent clamped to [1, 254]
// (specification, "Floating point conversion"), so no id is zero, denormal, Inf or NaN. Its bits
// are what the manifest writes in hex.
float cryptomatte_float(std::uint32_t hash);
std::uint32_t cryptomatte_bits(float id);
// cryptomatte_float(murmur3_x86_32(name, 0)).
float cryptomatte_id(std::string_view name);
// Eight lower-case hex digits ("%08x").
std::string hex8(std::uint32_t value);

// The names ids are made of: an object is "shapes[i]", i its index in the validated shape list
// (the object_id AOV's index − 1); a material is its key in `materials:` (glint's default
// material "<default>", a glTF material its glTF name or "materials[i]" if it has none).
std::string cryptomatte_object_name(std::uint32_t shape_index);
std::string cryptomatte_material_name(const std::string& name, std::uint32_t material_index);

// The metadata key of a cryptomatte type: the first 7 hex digits of the MurmurHash3 of its
// name ("CryptoObject"), the way the specification suggests ("a hash of the type name").
std::string cryptomatte_key(std::string_view type_name);
// The header attributes of one type: cryptomatte/<key>/name, /hash ("MurmurHash3_32"),
// /conversion ("uint32_to_float32") and /manifest, the JSON object {"name": "hex8", ...} of
// every name given.
std::map<std::string, std::string> cryptomatte_attributes(std::string_view type_name,
                                                          const std::vector<std::string>& names);

} // namespace glint
