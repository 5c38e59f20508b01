#pragma once
// `glint diff A B`: exit 0 within tolerance, 1 over, 2 when the images cannot be compared.
#include "options.h"
#include "stderr_logger.h"

namespace glint::cli {

int run_diff(const Options& options, const std::string& ocio_config, StderrLogger& log);

} // namespace glint::cli
