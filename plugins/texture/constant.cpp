// Texture `constant`: one colour everywhere (what a plain colour parameter means; useful inside
// other textures and as the neutral element when testing them).
#include "glint/plugin/plugin_abi.h"

namespace {

using namespace glint;

const std::vector<ParamSpec> k_params = {
    {"color", ParamType::color, Color(1.0f), 0.0, 1e6, "the colour, linear RGB", {}, false, false},
};

std::unique_ptr<Texture> make(const ParamValues& p, const CreateContext&) {
    return std::make_unique<ConstantTexture>(p.color("color"));
}

PluginDescriptor descriptor() {
    return texture_plugin("constant", "Constant: one colour everywhere.", k_params, make);
}

} // namespace

GLINT_PLUGIN(descriptor())
