#pragma once
// Running the real glint CLI from a test: the exit code and everything it wrote to stderr,
// with stdout discarded. One copy for every test that checks messages and exit codes.
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <utility>

namespace glint::test {

struct Cli {
    int exit_code = -1; // -1: the shell could not be run, or the command ended by a signal
    std::string stderr_text;
};

struct CliOutput {
    int exit_code = -1; // as Cli's
    std::string output; // what the command wrote to stdout (with its own redirections)
};

// A shell command's stdout and exit code; the command chooses what reaches stdout ("2>&1").
inline CliOutput run_capturing_stdout(const std::string& shell_command) {
    CliOutput r;
    FILE* pipe = ::popen(shell_command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    return r;
}

// A shell command with stderr captured and stdout discarded.
inline Cli run_glint_command(const std::string& shell_command) {
    CliOutput o = run_capturing_stdout(shell_command + " 2>&1 >/dev/null");
    return Cli{o.exit_code, std::move(o.output)};
}

// The glint binary under test, quoted for the shell, and a space.
inline std::string glint_command() {
    return std::string("'") + GLINT_BINARY + "' ";
}

} // namespace glint::test
