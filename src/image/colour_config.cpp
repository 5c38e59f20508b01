#include "glint/image/colour_config.h"

#include "image/colour_config_impl.h"

#include <utility>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

namespace {

// Linear Rec.709 (D65) to `interchange` from OCIO 2.1 built-ins: to ACES AP1 (the inverse of
// the Bradford-adapted AP1 → Rec.709 matrix), then AP1 → CIE XYZ D65 (Bradford back to D65, so
// the two adaptations cancel) or AP1 → ACES2065-1 (AP0; both D60, no adaptation). OCIO 2.1
// built-in transform list ("Built-in Transforms", OCIO 2.1 docs).
OCIO::GroupTransformRcPtr lin_rec709_to(const char* interchange) {
    auto group = OCIO::GroupTransform::Create();
    auto to_ap1 = OCIO::BuiltinTransform::Create();
    to_ap1->setStyle("UTILITY - ACES-AP1_to_LINEAR-REC709_BFD");
    to_ap1->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    group->appendTransform(to_ap1);
    auto onward = OCIO::BuiltinTransform::Create();
    onward->setStyle(std::string(interchange) == OCIO::ROLE_INTERCHANGE_DISPLAY
                         ? "UTILITY - ACES-AP1_to_CIE-XYZ-D65_BFD"
                         : "ACEScg_to_ACES2065-1");
    group->appendTransform(onward);
    return group;
}

} // namespace

ColourConfig::ColourConfig(const std::string& path) : m(std::make_unique<Impl>()) {
    m->path = path;
    try {
        m->config = OCIO::Config::CreateFromFile(path.c_str());
    } catch (const OCIO::Exception& e) {
        throw Error(ErrorKind::scene, "OCIO config \"" + path + "\": " + e.what());
    }
    // OCIO 2.1 roles (OpenColorTypes.h): `rendering` is the space a renderer works in, and
    // `scene_linear` the general scene-linear one; a config may set only the latter.
    const char* role =
        m->has_role(OCIO::ROLE_RENDERING) ? OCIO::ROLE_RENDERING : OCIO::ROLE_SCENE_LINEAR;
    const auto space = m->space(role);
    if (!space)
        throw Error(ErrorKind::scene, "OCIO config \"" + path +
                                          "\": no scene_linear role (expected the colour space "
                                          "glint renders in, as the `rendering` or "
                                          "`scene_linear` role)");
    m->rendering = space->getName();
}

ColourConfig::~ColourConfig() = default;

const std::string& ColourConfig::path() const {
    return m->path;
}

const std::string& ColourConfig::rendering_space() const {
    return m->rendering;
}

Color ColourConfig::to_rendering(const Color& c, const std::string& space,
                                 const SourceLoc& loc) const {
    if (space.empty()) return c;
    std::lock_guard<std::mutex> guard(m->lock);
    auto it = m->to_rendering.find(space);
    if (it == m->to_rendering.end()) {
        const std::string named = "OCIO config \"" + m->path + "\": ";
        OCIO::ConstProcessorRcPtr processor;
        try {
            if (space == k_builtin_lin_rec709) {
                // Joined to the config by its display or scene interchange role (the D65 one
                // first: linear Rec.709 is D65, so no adaptation is added there).
                const char* interchange =
                    m->has_role(OCIO::ROLE_INTERCHANGE_DISPLAY) ? OCIO::ROLE_INTERCHANGE_DISPLAY
                    : m->has_role(OCIO::ROLE_INTERCHANGE_SCENE) ? OCIO::ROLE_INTERCHANGE_SCENE
                                                                : nullptr;
                if (!interchange)
                    throw Error(ErrorKind::scene, loc,
                                named + "neither a cie_xyz_d65_interchange nor an "
                                        "aces_interchange role (needed for colours in linear "
                                        "Rec.709, such as glTF colour factors)");
                auto group = lin_rec709_to(interchange);
                auto join = OCIO::ColorSpaceTransform::Create();
                join->setSrc(interchange);
                join->setDst(m->rendering.c_str());
                group->appendTransform(join);
                processor = m->config->getProcessor(group);
            } else {
                if (!m->space(space))
                    throw Error(ErrorKind::scene, loc,
                                named + "no colour space or role \"" + space + "\"");
                processor = m->config->getProcessor(space.c_str(), m->rendering.c_str());
            }
        } catch (const OCIO::Exception& e) {
            throw Error(ErrorKind::scene, loc,
                        named + "colour space \"" + space + "\": " + e.what());
        }
        it = m->to_rendering.emplace(space, processor->getDefaultCPUProcessor()).first;
    }
    float rgb[3] = {c[0], c[1], c[2]};
    it->second->applyRGB(rgb);
    return Color(rgb[0], rgb[1], rgb[2]);
}

std::string ColourConfig::srgb_texture_space(const std::string& what) const {
    for (const char* role : {OCIO::ROLE_COLOR_PICKING, OCIO::ROLE_TEXTURE_PAINT})
        if (const auto space = m->has_role(role) ? m->space(role) : nullptr)
            return space->getName();
    throw Error(ErrorKind::scene,
                "OCIO config \"" + m->path +
                    "\": neither a color_picking nor a texture_paint role (" + what +
                    " is sRGB-encoded; add one of those roles naming the config's sRGB "
                    "texture space, or give the texture a colorspace: key)");
}

std::string ColourConfig::look_names() const {
    std::string names;
    for (int i = 0; i < m->config->getNumLooks(); ++i)
        names += std::string(names.empty() ? "" : ", ") + m->config->getLookNameByIndex(i);
    return names;
}

SceneColours::SceneColours(std::string config_path) : m_path(std::move(config_path)) {}

SceneColours::~SceneColours() = default;

Color SceneColours::to_rendering(const Color& c, const std::string& space, const SourceLoc& loc) {
    if (space.empty()) return c;
    if (m_path.empty()) {
        if (space == k_builtin_lin_rec709) return c;
        throw Error(ErrorKind::scene, loc,
                    "colour space \"" + space + "\": no OCIO config to find it in");
    }
    if (!m_config) m_config = std::make_unique<ColourConfig>(m_path);
    return m_config->to_rendering(c, space, loc);
}

} // namespace glint
