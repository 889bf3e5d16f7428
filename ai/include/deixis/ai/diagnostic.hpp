// Positioned error/warning values for user-edited files (brains, levels, replays): `file:line:col: message`.
#pragma once

#include <string>
#include <vector>

namespace deixis::ai {

/// How bad a diagnostic is. Errors make a file invalid; warnings are printed but the file still loads.
enum class Severity { Warning, Error };

/// One problem in a user file. line and col are 1-based; 0 means "no position" (e.g. a whole-file problem).
struct Diagnostic {
    std::string file;     // the name the user gave for the file (path as typed)
    int line = 0;         // 1-based line, 0 when not applicable
    int col = 0;          // 1-based column (bytes), 0 when not applicable
    Severity severity = Severity::Error;
    std::string message;  // what is wrong and what was expected, no trailing newline
};

/// "file:line:col: error: message" (position parts dropped when zero). One line, no newline.
inline std::string format(const Diagnostic& d) {
    std::string out = d.file;
    if (d.line > 0) {
        out += ':' + std::to_string(d.line);
        if (d.col > 0) out += ':' + std::to_string(d.col);
    }
    out += d.severity == Severity::Error ? ": error: " : ": warning: ";
    out += d.message;
    return out;
}

/// True when any diagnostic in the list is an error.
inline bool hasErrors(const std::vector<Diagnostic>& ds) {
    for (const Diagnostic& d : ds)
        if (d.severity == Severity::Error) return true;
    return false;
}

}  // namespace deixis::ai
