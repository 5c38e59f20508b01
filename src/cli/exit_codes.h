#pragma once
// The documented exit codes (README "Exit codes"); only src/cli/ turns errors into them.
#include "glint/core/error.h"

namespace glint::cli {

enum ExitCode : int {
    k_exit_ok = 0,
    k_exit_render_failure = 1,
    k_exit_usage_or_scene = 2,
    k_exit_missing_input = 3,
    k_exit_output = 4,
    k_exit_resource = 5,
    k_exit_resumable = 75, // interrupted with a checkpoint written (EX_TEMPFAIL)
};

inline int exit_code_for(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::render:
        return k_exit_render_failure;
    case ErrorKind::scene:
        return k_exit_usage_or_scene;
    case ErrorKind::missing_file:
        return k_exit_missing_input;
    case ErrorKind::output:
        return k_exit_output;
    case ErrorKind::resource:
        return k_exit_resource;
    case ErrorKind::interrupted:
        return k_exit_resumable;
    }
    return k_exit_render_failure;
}

} // namespace glint::cli
