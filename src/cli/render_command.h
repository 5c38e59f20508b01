#pragma once
// glint render and glint check: a scene through load, validation, the build and the render, to
// its outputs, one frame after another, with the farm's limits, signals and checkpoints.
#include "farm.h"
#include "options.h"
#include "stderr_logger.h"

#include <optional>

namespace glint::cli {

// `progress` is set once --progress is known, so the caller can report a failure through it.
int run_render(const Options& o, StderrLogger& log, SignalState& signals,
               std::optional<ProgressReporter>& progress);

} // namespace glint::cli
