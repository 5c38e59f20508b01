#pragma once
// glint export-pov and glint import-pov: a scene written out as POV-Ray SDL, and a .pov scene
// read and written as glint YAML.
#include "farm.h"
#include "options.h"
#include "stderr_logger.h"

namespace glint::cli {

int run_export_pov(const Options& o, StderrLogger& log, SignalState& signals);
int run_import_pov(const Options& o, StderrLogger& log, SignalState& signals);

} // namespace glint::cli
