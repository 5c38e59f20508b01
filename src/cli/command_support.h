#pragma once
// What several commands of the CLI share: where the OCIO config is, and how a stop reads.
#include "options.h"

#include "glint/core/error.h"
#include "glint/core/install_paths.h"
#include "glint/core/stop.h"

#include <string>

namespace glint::cli {

// The OCIO config: --ocio, else $OCIO, else the one installed with glint.
inline std::string find_ocio_config(const Options& o) {
    return ocio_config_path(o.ocio);
}

// The Error(interrupted) a stage throws when the StopToken stops it (glint/core/stop.h).
inline bool is_stop(const Error& e) {
    return e.kind() == ErrorKind::interrupted && e.diagnostics().size() == 1 &&
           e.diagnostics().front().message == k_stop_message;
}

} // namespace glint::cli
