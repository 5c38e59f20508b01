#pragma once
// Reads the glint note (GLINT_PLUGIN in plugin_abi.h) from a shared library's ELF section table,
// without loading it: the registry calls dlopen only on files that carry one, so the
// constructors of any other shared library are never run (docs/plugins.md, "Trust").
#include "glint/plugin/plugin_abi.h"

#include <cstdint>
#include <optional>
#include <string>

namespace glint {

struct PluginNote {
    std::uint32_t abi_version = 0;
    PluginKind kind = PluginKind::material;
    std::string type;
};

// The note of the ELF file open on `fd`; nullopt, with `why` set, when the file is not an ELF
// shared object of this machine or has no well-formed glint note. Every offset and size read
// from the file is checked against the file's size before it is used.
std::optional<PluginNote> read_plugin_note(int fd, std::string& why);

} // namespace glint
