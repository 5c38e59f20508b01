#pragma once
// Running the real glint CLI from a test: the exit code and everything it wrote to stderr,
// with stdout discarded. One copy for every test that checks messages and exit codes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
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

// Where a test sends the stderr of a glint run it does not read, instead of /dev/null: a file
// that `show_sanitizer_report` reads back. Under AddressSanitizer, exit code 1 is both glint's
// "render failure" and the sanitizer's code for any report, so a run that fails that way must
// show what it printed or the failure cannot be told apart (a CI run failed with nothing but
// "Which is: 1").
inline std::filesystem::path unread_stderr_file() {
    static int count = 0; // one test process runs its tests one at a time
    return std::filesystem::temp_directory_path() /
           ("glint_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
}

// Prints, on the test's stderr, what `command` wrote to `stderr_file` if it holds a sanitizer's
// report, then removes the file.
inline void show_sanitizer_report(const std::string& command,
                                  const std::filesystem::path& stderr_file) {
    std::stringstream text;
    text << std::ifstream(stderr_file).rdbuf();
    std::error_code ignored;
    std::filesystem::remove(stderr_file, ignored);
    if (text.str().find("Sanitizer") != std::string::npos)
        std::cerr << "[sanitizer report from: " << command << "]\n" << text.str() << "\n";
}

// The glint binary under test, quoted for the shell, and a space.
inline std::string glint_command() {
    return std::string("'") + GLINT_BINARY + "' ";
}

} // namespace glint::test
