#pragma once
// The OpenColorIO config as the renderer uses it (architecture: colour pipeline; docs/colour.md).
// The rendering space is the config's `rendering` role, else its `scene_linear` role. Colours
// written in a scene are converted into it once, when plugins are instantiated (one processor
// per source space, made on first use and kept), never per ray.
#include "glint/core/color.h"
#include "glint/core/error.h"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace glint {

// A source-space name no config defines: linear Rec.709 / sRGB primaries, D65 white, the space
// of glTF 2.0 colour factors (glTF 2.0 §3.9.2). It is built from OCIO 2.1 built-in transforms
// joined to the config through its `aces_interchange` or `cie_xyz_d65_interchange` role, so it
// does not depend on what the config calls that space.
inline constexpr const char* k_builtin_lin_rec709 = "builtin:lin_rec709";

// CIE 1931 xy of the red, green and blue primaries and of the white point, in that order (the
// layout of OpenEXR's `chromaticities` attribute).
using Chromaticities = std::array<double, 8>;

class ColourConfig {
  public:
    // Reads the config. Throws Error(scene) "OCIO config \"PATH\": ..." when it cannot.
    explicit ColourConfig(const std::string& path);
    ~ColourConfig();
    ColourConfig(const ColourConfig&) = delete;
    ColourConfig& operator=(const ColourConfig&) = delete;

    const std::string& path() const;
    // The name of the rendering space's colour space (not the role's name).
    const std::string& rendering_space() const;

    // `c`, written in colour space `space` (a colour space, alias or role of the config, or
    // k_builtin_lin_rec709; empty: the rendering space), in the rendering space. Throws
    // Error(scene) at `loc` naming the config and the space when the config lacks it.
    Color to_rendering(const Color& c, const std::string& space, const SourceLoc& loc = {}) const;

    // The colour space sRGB-encoded textures are in: the config's `color_picking` role, else its
    // `texture_paint` role. Throws Error(scene) naming the config and both roles (for `what`,
    // e.g. "image texture \"wood.png\"") when it has neither.
    std::string srgb_texture_space(const std::string& what) const;

    // The rendering space's primaries and white point, computed through the config's
    // interchange roles; empty when the config has neither (docs/colour.md "EXR").
    std::optional<Chromaticities> chromaticities() const;

    // The names of the config's looks, comma-separated ("" when it has none).
    std::string look_names() const;

    struct Impl; // src/image/colour_config_impl.h

  private:
    std::unique_ptr<Impl> m;
};

// The conversions of one scene's instantiation: the config is read only when a colour names a
// space. Without a config (`config_path` empty) the rendering space is glint's default, linear
// Rec.709, so k_builtin_lin_rec709 and the empty name pass colours unchanged and any other name
// is an error.
class SceneColours {
  public:
    explicit SceneColours(std::string config_path);
    ~SceneColours();
    SceneColours(const SceneColours&) = delete;
    SceneColours& operator=(const SceneColours&) = delete;

    Color to_rendering(const Color& c, const std::string& space, const SourceLoc& loc = {});

  private:
    std::string m_path;
    std::unique_ptr<ColourConfig> m_config;
};

} // namespace glint
