// One way for every subcommand to parse its CLI11 options: --help to stdout (exit 0), bad usage as one line (exit 2).
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

/// argv with `--autopilot PLAYERS` / `--autopilot=PLAYERS` turned into a plain `--autopilot` (CLI11 sees
/// a flag, so a level path after it stays the level) and PLAYERS (digits, '-' and ',' only) put in
/// *players; argv[0] stays first. The strings live in `storage`.
inline std::vector<char*> takeAutopilotPlayers(int argc, char** argv, std::vector<std::string>& storage, std::string* players) {
    auto isSet = [](std::string_view t) {
        return !t.empty() && t.find_first_not_of("0123456789-,") == std::string_view::npos && t[0] >= '0' && t[0] <= '9';
    };
    storage.clear();
    for (int i = 0; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a.starts_with("--autopilot=")) {
            *players = std::string(a.substr(12));
            storage.emplace_back("--autopilot");
        } else if (a == "--autopilot" && i + 1 < argc && isSet(argv[i + 1])) {
            *players = argv[++i];
            storage.emplace_back("--autopilot");
        } else {
            storage.emplace_back(a);
        }
    }
    std::vector<char*> out;
    for (std::string& s : storage) out.push_back(s.data());
    return out;
}

/// A set of players as `--autopilot` takes it: "2", "2-4", "1,3" (1-based, each <= `players`). Bit p-1 per
/// player; nullopt with *why when malformed or naming a player the run does not have.
inline std::optional<std::uint32_t> parsePlayerSet(std::string_view text, int players, std::string* why) {
    std::uint32_t set = 0;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string_view part = text.substr(at, comma - at);
        const std::size_t dash = part.find('-');
        auto number = [](std::string_view t) {
            return t.size() == 1 && t[0] >= '0' && t[0] <= '9' ? t[0] - '0' : -1;
        };
        const int a = number(part.substr(0, dash)), b = dash == std::string_view::npos ? a : number(part.substr(dash + 1));
        if (a < 1 || b < a) {
            *why = "--autopilot '" + std::string(text) + "': expected players like 2, 2-4 or 1,3";
            return std::nullopt;
        }
        if (b > players) {
            *why = "--autopilot " + std::string(text) + ": no player " + std::to_string(b) + " in a " +
                   std::to_string(players) + "-player run (--players " + std::to_string(players) + ")";
            return std::nullopt;
        }
        for (int p = a; p <= b; ++p) set |= 1u << (p - 1);
        if (comma == text.size()) break;
        at = comma + 1;
    }
    return set;
}

/// `--players N` (1..4) of the commands that run worlds: the heroes in play.
inline CLI::Option* addPlayersOption(CLI::App& cli, int& players) {
    return cli.add_option("--players", players, "heroes in play, 1..4 (default 1; see the README's \"Co-op and controllers\")")
        ->check(CLI::Range(1, 4));
}

/// `--threads N` (1..16) of the commands that run worlds: the NPC phases' thread count. Any count gives
/// the same hashes, so replays recorded with one verify with another.
inline CLI::Option* addThreadsOption(CLI::App& cli, int& threads) {
    return cli.add_option("--threads", threads, "threads for the NPC phases (1..16, default 1; same results for any count)")
        ->check(CLI::Range(1, 16));
}

}  // namespace deixis::app
