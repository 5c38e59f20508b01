#pragma once
// Running the real glint CLI from a test: the exit code and everything it wrote to stderr,
// with stdout discarded. One copy for every test that checks messages and exit codes.
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace glint::test {

struct Cli {
    int exit_code = -1; // -1: the shell could not be run, or the command ended by a signal
    std::string stderr_text;
};

// A shell command with stderr captured and stdout discarded.
inline Cli run_glint_command(const std::string& shell_command) {
    const std::string command = shell_command + " 2>&1 >/dev/null";
    Cli r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.stderr_text.append(buffer, n);
    const int status = ::pclose(pipe);
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    return r;
}

// The glint binary under test, quoted for the shell, and a space.
inline std::string glint_command() {
    return std::string("'") + GLINT_BINARY + "' ";
}

} // namespace glint::test
