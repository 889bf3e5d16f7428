// The subcommand registry of the `deixis` binary: each cmd_*.cpp registers itself; main.cpp dispatches.
#pragma once

#include <string>
#include <vector>

#include "cli/exit_codes.hpp"

namespace deixis::app {


/// One subcommand. run() gets the arguments after the subcommand name (argv[0] is the subcommand).
struct Command {
    const char* name;     // "play", "level", "brain", ...
    const char* summary;  // one line for `deixis --help`
    int (*run)(int argc, char** argv);
};

/// Adds a command; called from a static CommandRegistration in the command's own file.
void registerCommand(const Command& command);
/// All registered commands, sorted by name.
const std::vector<Command>& commands();

struct CommandRegistration {
    explicit CommandRegistration(const Command& command) { registerCommand(command); }
};

}  // namespace deixis::app
