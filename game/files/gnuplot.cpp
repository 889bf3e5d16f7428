// gnuplotString and runGnuplot: quoting for gnuplot's parser, and gnuplot through runProgram.
#include "files/gnuplot.hpp"

#include <cstdio>

#include "files/process.hpp"

namespace deixis::game {

std::string gnuplotString(std::string_view text) {
    std::string out = "'";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '\'') {
            out += "''";
        } else if (c < 0x20 || c == 0x7f) {
            char octal[16];
            std::snprintf(octal, sizeof octal, "'.\"\\%03o\".'", c);
            out += octal;
        } else {
            out += ch;  // UTF-8 bytes and backticks are plain characters in a single-quoted string
        }
    }
    out += "'";
    return out;
}

namespace {

/// gnuplot's stderr as one line: its lines joined with " | ", at most the last 600 characters.
std::string oneLine(const std::string& errors) {
    std::string line, current;
    auto flush = [&] {
        while (!current.empty() && (current.back() == ' ' || current.back() == '\r')) current.pop_back();
        if (current.find_first_not_of(' ') == std::string::npos) return current.clear();
        if (!line.empty()) line += " | ";
        line += current.substr(current.find_first_not_of(' '));
        current.clear();
    };
    for (const char c : errors) {
        if (c == '\n') flush();
        else current += c;
    }
    flush();
    if (line.size() > 600) line = "..." + line.substr(line.size() - 600);
    return line;
}

}  // namespace

bool runGnuplot(const std::string& script, const std::string& what, std::string* error) {
    ProgramOptions options;
    options.input = script;
    const ProgramResult r = runProgram({"gnuplot"}, options);
    if (r.ok()) return true;
    if (!r.started || (r.exitCode == 127 && r.errors.empty())) {
        *error = "cannot run gnuplot for " + what + " (" + r.failure + "): install it with `apt install gnuplot-nox`";
    } else {
        const std::string said = oneLine(r.errors);
        *error = "gnuplot failed for " + what + " (exit status " + std::to_string(r.exitCode) + ")" +
                 (said.empty() ? std::string() : ": " + said);
    }
    return false;
}

}  // namespace deixis::game
