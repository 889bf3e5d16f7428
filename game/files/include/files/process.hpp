// Running another program (gnuplot, swipl) from an argument vector: no shell ever sees a file name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace deixis::game {

/// What a finished program did.
struct ProgramResult {
    bool started = false;      // false: it could not be run at all (not installed, not executable)
    int exitCode = -1;         // its exit status; 128 + N when killed by signal N; -1 when not started
    std::string output;        // what it wrote to stdout (empty unless captureOutput)
    std::string errors;        // what it wrote to stderr (at most the last 64 KiB)
    std::string failure;       // why it could not be run, or how it ended abnormally ("killed by signal 9")
    bool ok() const { return started && exitCode == 0; }
};

/// Settings of runProgram.
struct ProgramOptions {
    std::string_view input;       // written to its stdin, which is then closed (empty: /dev/null)
    bool captureOutput = false;   // keep stdout in ProgramResult::output (else it goes to /dev/null)
};

/// Runs argv[0] (looked up on PATH when it has no '/') with exactly these arguments, waits for it and
/// returns what happened. No shell is involved, so a level named `$(touch x).lvl` or `bob's crypt.lvl`
/// is one argument like any other. stdin, stdout and stderr are pipes the caller's process drains
/// (no deadlock on large outputs); the child inherits no other descriptor opened with O_CLOEXEC.
/// Not for use inside a tick.
ProgramResult runProgram(const std::vector<std::string>& argv, const ProgramOptions& options = {});

}  // namespace deixis::game
