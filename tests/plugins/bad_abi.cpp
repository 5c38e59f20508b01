// A plugin built for another ABI version: the loader must reject it, naming the file.
#include "glint/plugin/plugin_abi.h"

// Its note says so too, as a plugin built against another glint's header would: it is refused
// from the note, before it is loaded.
#undef GLINT_PLUGIN_ABI
#define GLINT_PLUGIN_ABI 999

namespace {
glint::PluginDescriptor descriptor() {
    glint::PluginDescriptor d;
    d.abi_version = 999;
    d.kind = glint::PluginKind::material;
    d.type = "bad_abi";
    return d;
}
} // namespace

GLINT_PLUGIN(descriptor())
