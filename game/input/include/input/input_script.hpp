// The `--input` script format: per-tick hero inputs as plain text a person can write and read.
#pragma once

// One line per run of identical inputs; `#` starts a comment; blank lines are ignored:
//
//     # walk east for a second, then north-east while firing, then stand still for half a second
//     60  E
//     30  NE fire
//     30  -
//     1   N  fire use
//
// A line is `[COUNT] DIRECTION [BUTTON...]`: COUNT (ticks, 1..10000000, default 1), DIRECTION one of
// `-` (stand still), E NE N NW W SW S SE (case-insensitive; north is up on screen), buttons `fire` and
// `use` (push an ice block). After the last line the hero stands still.
//
// Co-op: a line may start with `p1`..`p4` to say whose input it is (`p2 30 E fire`); a line without
// one is player 1's. Each player's lines follow one another on that player's own timeline, so
// `p2` lines can be interleaved with player 1's anywhere. A script for a player the run does not have
// is refused (InputScript::firstLine says where it addresses that player).

#include <array>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "core/tick_input.hpp"

namespace deixis::game {

/// Parsed script: the runs in file order, or diagnostics with file:line:col (then runs is empty).
struct InputScript {
    std::vector<InputRun> runs;                            // player 1's
    std::array<std::vector<InputRun>, kMaxPlayers - 1> more;  // players 2..4
    std::array<int, kMaxPlayers> firstLine{};  // per player, the first line addressing it (0: none)
    std::vector<ai::Diagnostic> errors;
    /// Total ticks the script covers (its longest player's).
    std::uint64_t ticks() const;
    /// The runs of player `player` (0-based).
    const std::vector<InputRun>& runsOf(int player) const {
        return player == 0 ? runs : more[static_cast<std::size_t>(player - 1)];
    }
    /// The highest player (1-based) the script has a line for; 1 for an empty script.
    int players() const;
};

/// Parses script text; `file` labels the diagnostics.
InputScript parseInputScript(std::string_view text, std::string_view file);

}  // namespace deixis::game
