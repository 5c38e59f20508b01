#pragma once
// The contract between glint and a plugin shared library. A plugin is one .cpp under
// plugins/<kind>/, built to lib/glint/plugins/<type>.so, exporting one C entry point,
// glint_plugin_descriptor(), that returns its descriptor. The loader checks the ABI version and
// the kind before using anything else in it. Plugins are built with the same compiler and
// headers as glint (the descriptor carries C++ types), so the ABI version changes whenever any
// type reachable from it changes.
//
// GLINT_PLUGIN also writes an ELF note (section .note.glint, note name "glint") holding the ABI
// version, kind and type: "abi=4 kind=material type=hall". The registry reads it from the file
// before dlopen, so a shared library that is not a glint plugin never runs a line of code in
// glint's process (its constructors run inside dlopen), and listing the types of a kind needs no
// dlopen at all (docs/plugins.md, "Trust"). The build passes kind and type as
// GLINT_PLUGIN_KIND_NAME and GLINT_PLUGIN_TYPE_NAME (CMakeLists.txt: plugins/<kind>/<type>.cpp).
#include "glint/core/stop.h"
#include "glint/plugin/params.h"
#include "glint/render/integrator.h"
#include "glint/render/texture.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// 2: materials own their shading model (Material::shade, lobes, media; docs/plugins.md).
// 3: SurfacePoint carries the mesh's vertex colour (glTF COLOR_0).
// 4: ParamType transform and color_map (textures carry their own transform and colour maps).
//    Also: shadowless (fill) lights in Light and LightSample; the sky texture and the fog in
//    ShadingScene.
// 5: Ray::ray_class (objects hidden from camera, reflection or shadow rays);
//    CreateContext::warnings (the image texture's unusable-cache warning); Texture::perturb
//    and ParamSpec::texture_only (normal perturbation).
// 6: Material::albedo and Integrator::camera_radiance (coverage alpha, the albedo and Hall-term
//    AOVs; docs/aovs.md); ParamSpec::data (parameters that are not colours, never converted
//    between colour spaces; docs/colour.md).
// 7: ParamValues::color_precise (data colours in double) and Fresnel's eta and k in double
//    (issue 17 numerics).
// 8: CreateContext::stop (texture conversion stops promptly) and ::texture_cache_bytes (the
//    texture cache's size limit, --texture-cache-size); ray differentials (Ray::differential,
//    Hit::dpdu/dpdv), their footprint in TextureContext, Texture::uses_differentials and
//    Material::uses_differentials (filtered textures, issue 14).
// 9: CreateContext::texture_cache_folder (glint maketx -o converts into a folder of its own
//    without changing the process's environment).
// 10: ParamSpec::required (a parameter the scene must write, checked at validation).
// 11: ParamType::warps and WarpList in ParamValue (POV-Ray's warps, glint/render/warp.h).
#define GLINT_PLUGIN_ABI 11
constexpr std::uint32_t k_plugin_abi_version = GLINT_PLUGIN_ABI;

enum class PluginKind { material, light, texture, integrator };

const char* to_string(PluginKind kind);

// Where render space is: world position = render position + render_origin. Factories of plugins
// that hold positions (lights) subtract it.
struct CreateContext {
    Vec3d render_origin;
    std::string scene_directory; // relative asset paths (image textures) start here
    std::string ocio_config;     // the OpenColorIO config in use, for colour conversion
    // Where a factory reports a warning for the log (the render's RenderScene::warnings); may
    // be null. A factory adds each distinct text once.
    std::vector<std::string>* warnings = nullptr;
    // Polled by long work in a factory (the image texture's conversion); null: never stops.
    const StopToken* stop = nullptr;
    // The texture cache's size limit in bytes (--texture-cache-size): 0 converts for this render
    // only, < 0 is the default (glint/image/cache_entries.h).
    long long texture_cache_bytes = -1;
    // The texture cache's folder; empty: the user's (glint/image/texture_cache.h).
    std::string texture_cache_folder;
};

// Named sets of parameter values: the string parameter "preset" selects one, and its values
// replace the schema defaults of the parameters the scene did not write (validation applies
// them, so factories, exporters and docs all see the resolved values).
using PresetTable = std::map<std::string, std::map<std::string, ParamValue>>;

struct PluginDescriptor {
    std::uint32_t abi_version = k_plugin_abi_version;
    PluginKind kind = PluginKind::material;
    const char* type = "";
    const char* doc = "";
    const std::vector<ParamSpec>* params = nullptr;
    const PresetTable* presets = nullptr; // optional
    // Exactly the factory of `kind` is set.
    std::unique_ptr<Material> (*make_material)(const ParamValues&, const CreateContext&) = nullptr;
    std::unique_ptr<Light> (*make_light)(const ParamValues&, const CreateContext&) = nullptr;
    std::unique_ptr<Integrator> (*make_integrator)(const ParamValues&,
                                                   const CreateContext&) = nullptr;
    std::unique_ptr<Texture> (*make_texture)(const ParamValues&, const CreateContext&) = nullptr;
};

// Descriptor builders, so a plugin states only what is its own.
inline PluginDescriptor describe(PluginKind kind, const char* type, const char* doc,
                                 const std::vector<ParamSpec>& params) {
    PluginDescriptor d;
    d.kind = kind;
    d.type = type;
    d.doc = doc;
    d.params = &params;
    return d;
}
inline PluginDescriptor material_plugin(const char* type, const char* doc,
                                        const std::vector<ParamSpec>& params,
                                        decltype(PluginDescriptor::make_material) make) {
    PluginDescriptor d = describe(PluginKind::material, type, doc, params);
    d.make_material = make;
    return d;
}
inline PluginDescriptor light_plugin(const char* type, const char* doc,
                                     const std::vector<ParamSpec>& params,
                                     decltype(PluginDescriptor::make_light) make) {
    PluginDescriptor d = describe(PluginKind::light, type, doc, params);
    d.make_light = make;
    return d;
}
inline PluginDescriptor texture_plugin(const char* type, const char* doc,
                                       const std::vector<ParamSpec>& params,
                                       decltype(PluginDescriptor::make_texture) make) {
    PluginDescriptor d = describe(PluginKind::texture, type, doc, params);
    d.make_texture = make;
    return d;
}
inline PluginDescriptor integrator_plugin(const char* type, const char* doc,
                                          const std::vector<ParamSpec>& params,
                                          decltype(PluginDescriptor::make_integrator) make) {
    PluginDescriptor d = describe(PluginKind::integrator, type, doc, params);
    d.make_integrator = make;
    return d;
}

} // namespace glint

// The entry point's name, looked up with dlsym.
#define GLINT_PLUGIN_ENTRY_NAME "glint_plugin_descriptor"
#define GLINT_PLUGIN_STRINGIFY_(x) #x
#define GLINT_PLUGIN_STRINGIFY(x) GLINT_PLUGIN_STRINGIFY_(x)
// The note's text; the registry (src/plugin/plugin_note.cpp) parses exactly this form.
#define GLINT_PLUGIN_NOTE_TEXT                                                                     \
    "abi=" GLINT_PLUGIN_STRINGIFY(GLINT_PLUGIN_ABI) " kind=" GLINT_PLUGIN_KIND_NAME                \
                                                    " type=" GLINT_PLUGIN_TYPE_NAME
// An ELF note (System V gABI, "Note Section"): namesz, descsz, type, the name padded to 4 bytes,
// the descriptor padded to 4 bytes. Allocated ("a"), so it also lands in a PT_NOTE segment.
#define GLINT_PLUGIN_NOTE                                                                          \
    __asm__(".pushsection .note.glint,\"a\",@note\n"                                               \
            ".balign 4\n"                                                                          \
            ".long 6\n"                                                                            \
            ".long 2f - 1f\n"                                                                      \
            ".long 1\n"                                                                            \
            ".asciz \"glint\"\n"                                                                   \
            ".balign 4\n"                                                                          \
            "1: .asciz \"" GLINT_PLUGIN_NOTE_TEXT "\"\n"                                           \
            "2: .balign 4\n"                                                                       \
            ".popsection\n");
// Defines the entry point of a plugin: GLINT_PLUGIN(descriptor_expression). The build defines
// GLINT_PLUGIN_KIND_NAME ("material", "light", "texture", "integrator") and
// GLINT_PLUGIN_TYPE_NAME (the file name without .so).
#define GLINT_PLUGIN(descriptor)                                                                   \
    GLINT_PLUGIN_NOTE                                                                              \
    extern "C" __attribute__((visibility("default"))) const glint::PluginDescriptor*               \
    glint_plugin_descriptor() {                                                                    \
        static const glint::PluginDescriptor d = (descriptor);                                     \
        return &d;                                                                                 \
    }
