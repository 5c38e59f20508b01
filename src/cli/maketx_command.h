#pragma once
// glint maketx IN... [--colorspace CS] [-o FILE]: the image texture's conversion (scene-linear,
// MIP-mapped) done ahead of the renders, so a farm converts each texture once (README, "Texture
// cache"). Into the texture cache, or with -o (one input) into that file.
#include "glint/core/log.h"
#include "glint/core/stop.h"

#include <string>
#include <vector>

namespace glint::cli {

struct MaketxRequest {
    std::vector<std::string> inputs;
    std::string colorspace = "auto"; // as the image texture's `colorspace`
    std::string output;              // -o: one input converted into this file
    std::string ocio_config;
    long long texture_cache_bytes = -1; // --texture-cache-size
};

// Returns the exit code; throws Error like every command.
int run_maketx(const MaketxRequest& request, const StopToken& stop, Logger& log);

} // namespace glint::cli
