#pragma once
// Which exit code a failed read of an input file gets (README, "Exit codes").
#include "glint/core/error.h"

#include <string>

namespace glint {

// missing_file (exit 3) when `path` does not exist or cannot be opened, scene (exit 2, bad
// input) when it opens but its content is corrupt (a truncated texture, checkpoint or tile): a
// retry loop can tell "not there yet" from "never readable".
ErrorKind read_failure_kind(const std::string& path);

} // namespace glint
