// What the run-building subcommands share: loading a run's files and input scripts, reporting problems.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "input/input_script.hpp"
#include "sim/run_files.hpp"

namespace deixis::app {

/// Prints diagnostics to stderr, one `file:line:col: severity: message` line each; warnings only when
/// `warnings` (errors always).
void printDiagnostics(const std::vector<ai::Diagnostic>& diagnostics, bool warnings);

/// game::loadRunFiles for a subcommand: the level at `path` (found near `near`) and its compiled
/// brains. Problems are printed. Null with *exitCode 1 (invalid level or brain) or 2 (unreadable).
std::unique_ptr<game::RunFiles> loadRun(const std::string& path, const std::string& near, bool warnings, int* exitCode);

/// Reads and parses a `--input` script (`-` is standard input; pipes and /dev/null are read too, up to
/// 64 MiB), printing its problems. nullopt with *exitCode 1 (invalid) or 2 (unreadable).
std::optional<game::InputScript> loadInputScript(const std::string& path, int* exitCode);
/// false (with `path:line:1: error: ...` printed) when the script has input for a player beyond `players`.
bool checkScriptPlayers(const game::InputScript& script, const std::string& path, int players);

}  // namespace deixis::app
