// A plugin built for another ABI version: the loader must reject it, naming the file.
#include "glint/plugin/plugin_abi.h"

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
