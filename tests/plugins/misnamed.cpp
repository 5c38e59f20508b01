// A plugin whose declared type differs from its file name: the loader must reject it (from its
// note, which tests/CMakeLists.txt gives the type "something_else", before loading it).
#include "glint/plugin/plugin_abi.h"

namespace {
std::unique_ptr<glint::Material> make(const glint::ParamValues&, const glint::CreateContext&) {
    return nullptr;
}
glint::PluginDescriptor descriptor() {
    glint::PluginDescriptor d;
    d.kind = glint::PluginKind::material;
    d.type = "something_else";
    d.make_material = make;
    return d;
}
} // namespace

GLINT_PLUGIN(descriptor())
