// The exit codes every deixis command (and deixis-bench) returns: docs/architecture.md, "Command line".
#pragma once

namespace deixis::app {

/// Exit codes of every subcommand (docs/architecture.md, "Command line"): 0 success, 1 a check failed, 2 bad usage/unreadable input.
enum ExitCode : int { kExitOk = 0, kExitCheckFailed = 1, kExitUsage = 2 };

}  // namespace deixis::app
