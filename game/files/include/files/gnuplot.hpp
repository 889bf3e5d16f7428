// Plotting with gnuplot safely: any text as a gnuplot string literal, and the script run on gnuplot's stdin.
#pragma once

#include <string>
#include <string_view>

namespace deixis::game {

/// `text` as a gnuplot string expression that evaluates to exactly `text`: a single-quoted string
/// (no backslash escapes, no backtick command substitution inside; a quote is doubled), with every
/// control character (a newline, a tab) spliced in as a double-quoted octal escape (`'a'."\012".'b'`),
/// since a raw line break would end the gnuplot command. Use it for every file name and title.
std::string gnuplotString(std::string_view text);

/// Runs `gnuplot` (found on PATH, no shell) with `script` on its stdin. On failure returns false and
/// sets *error to one line: gnuplot is not installed (with the Debian package to install), or gnuplot's
/// own error output (its last lines, joined) when it ran and failed. `what` names the picture.
bool runGnuplot(const std::string& script, const std::string& what, std::string* error);

}  // namespace deixis::game
