// One way for every subcommand to parse its CLI11 options: --help to stdout (exit 0), bad usage as one line (exit 2).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

#include "cli/exit_codes.hpp"

namespace deixis::app {

/// Parses argv into `cli`. Returns an exit code when the command should stop now (help printed, or
/// a usage error reported as `deixis <name>: <what> (try deixis <name> --help)`), nullopt to go on.
inline std::optional<int> parseCommandLine(CLI::App& cli, int argc, char** argv, const char* name) {
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", cli.help().c_str());
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "deixis %s: %s (try deixis %s --help)\n", name, e.what(), name);
        return kExitUsage;
    }
    return std::nullopt;
}

/// `--threads N` (1..16) of the commands that run worlds: the NPC phases' thread count. Any count gives
/// the same hashes, so replays recorded with one verify with another.
inline CLI::Option* addThreadsOption(CLI::App& cli, int& threads) {
    return cli.add_option("--threads", threads, "threads for the NPC phases (1..16, default 1; same results for any count)")
        ->check(CLI::Range(1, 16));
}

}  // namespace deixis::app
