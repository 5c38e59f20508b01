#pragma once
// What ColourConfig holds (glint/image/colour_config.h), shared by its two source files.
#include "glint/image/colour_config.h"

#include <OpenColorIO/OpenColorIO.h>

#include <map>
#include <mutex>

namespace glint {

struct ColourConfig::Impl {
    std::string path;
    OCIO_NAMESPACE::ConstConfigRcPtr config;
    std::string rendering; // the rendering space's colour space name
    // One CPU processor per source space, made on first use (instantiation is single-threaded
    // today; the lock keeps it correct if it is not).
    mutable std::mutex lock;
    mutable std::map<std::string, OCIO_NAMESPACE::ConstCPUProcessorRcPtr> to_rendering;

    // The colour space a name, alias or role stands for; nullptr when the config has none.
    OCIO_NAMESPACE::ConstColorSpaceRcPtr space(const std::string& name) const {
        return config->getColorSpace(name.c_str());
    }
    bool has_role(const char* role) const { return config->hasRole(role); }
};

} // namespace glint
