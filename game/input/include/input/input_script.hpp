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

#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "core/tick_input.hpp"

namespace deixis::game {

/// Parsed script: the runs in file order, or diagnostics with file:line:col (then runs is empty).
struct InputScript {
    std::vector<InputRun> runs;
    std::vector<ai::Diagnostic> errors;
    /// Total ticks the script covers.
    std::uint64_t ticks() const;
};

/// Parses script text; `file` labels the diagnostics.
InputScript parseInputScript(std::string_view text, std::string_view file);

}  // namespace deixis::game
