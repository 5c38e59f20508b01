#include "presets_text.h"

#include "glint/scene/presets.h"

namespace glint::cli {

std::string presets_text() {
    std::string out = "Quality presets (--preset NAME, or quality: {preset: NAME} in a scene). A "
                      "preset fills only\nthe keys the scene and --set leave unwritten; "
                      "docs/speed-accuracy.md measures each knob.\n";
    for (const QualityPreset& p : quality_presets()) {
        out += "\n" + p.name + ": " + p.summary + "\n";
        for (const PresetSetting& s : p.settings) {
            std::string key = s.path;
            key.resize(std::max<std::size_t>(key.size(), 34), ' ');
            out += "  " + key + " " + s.value + "\n";
        }
    }
    return out;
}

} // namespace glint::cli
