#pragma once
// YAML aliases (*name) repeat the node their anchor (&name) marks, so a few hundred bytes of
// aliases to aliases ("10 levels of 10 aliases") describe 10^10 nodes, which yaml-cpp shares but
// the IR would copy. This counts, from yaml-cpp's events and before any node is built, how many
// nodes the aliases add, and refuses a document past the documented limit (README "Limits").
#include "glint/core/error.h"

#include <cstdint>
#include <string>

namespace glint {

// README "Limits": nodes that aliases may add to one file, beyond the nodes written in it.
inline constexpr std::uint64_t k_max_alias_nodes = 1'000'000;

// Throws Error(scene) at the first alias past the limit. `text` is parsed with yaml-cpp's event
// parser; syntax errors are left to the loader's own parse (nothing is thrown for them here).
void check_alias_expansion(const std::string& text, const std::string& file_name);

} // namespace glint
