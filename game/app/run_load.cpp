// Loading a run's files and input scripts for the subcommands, with their problems on stderr.
#include "run_load.hpp"

#include <cstdio>

#include "command.hpp"
#include "files/files.hpp"

namespace deixis::app {

namespace {

/// An input script of 64 MiB holds millions of lines (hours of input); beyond that it is a mistake
/// (`--input /dev/zero`), not a script.
constexpr std::size_t kMaxInputScriptBytes = std::size_t{64} << 20;

}  // namespace

void printDiagnostics(const std::vector<ai::Diagnostic>& diagnostics, bool warnings) {
    for (const ai::Diagnostic& d : diagnostics)
        if (warnings || d.severity == ai::Severity::Error) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
}

std::unique_ptr<game::RunFiles> loadRun(const std::string& path, const std::string& near, bool warnings, int* exitCode) {
    game::RunFilesLoad load = game::loadRunFiles(path, near);
    printDiagnostics(load.diagnostics, warnings);
    *exitCode = load.exitCode;
    return std::move(load.files);
}

std::optional<game::InputScript> loadInputScript(const std::string& path, int* exitCode) {
    // The user names this stream on the command line, so `-`, /dev/null and pipes are ordinary use
    // (readFile refuses them, for the files that other files name).
    const std::string label = path == "-" ? "<stdin>" : path;
    std::string why;
    const std::optional<std::string> text = game::readUserStream(path, kMaxInputScriptBytes, &why);
    if (!text) {
        std::fprintf(stderr, "%s: error: cannot read input script: %s\n", ai::printable(label).c_str(), why.c_str());
        *exitCode = kExitUsage;
        return std::nullopt;
    }
    game::InputScript script = game::parseInputScript(*text, label);
    printDiagnostics(script.errors, true);
    if (!script.errors.empty()) {
        *exitCode = kExitCheckFailed;
        return std::nullopt;
    }
    *exitCode = kExitOk;
    return script;
}

bool checkScriptPlayers(const game::InputScript& script, const std::string& path, int players) {
    if (script.players() <= players) return true;
    const int player = script.players();
    ai::Diagnostic d{path == "-" ? "<stdin>" : path, script.firstLine[static_cast<std::size_t>(player - 1)], 1, ai::Severity::Error,
                     "input for player " + std::to_string(player) + ", but the run has " + std::to_string(players) +
                         (players == 1 ? " player" : " players") + " (--players " + std::to_string(player) + " plays it)"};
    std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    return false;
}

}  // namespace deixis::app
