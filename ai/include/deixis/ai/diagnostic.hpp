// Positioned error/warning values for user-edited files (brains, levels, replays): `file:line:col: message`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace deixis::ai {

/// How bad a diagnostic is. Errors make a file invalid; warnings are printed but the file still loads.
enum class Severity { Warning, Error };

/// One problem in a user file. line and col are 1-based; 0 means "no position" (e.g. a whole-file problem).
struct Diagnostic {
    std::string file;     // the name the user gave for the file (path as typed)
    int line = 0;         // 1-based line, 0 when not applicable
    int col = 0;          // 1-based column (bytes after any byte-order mark), 0 when not applicable
    Severity severity = Severity::Error;
    std::string message;  // what is wrong and what was expected, no trailing newline; may quote raw file bytes
};

/// "file:line:col: error: message" (position parts dropped when zero). One line, no newline. File name
/// and message pass through printable(): a diagnostic quoting a binary file never prints its raw bytes.
std::string format(const Diagnostic& d);

/// `text` safe to print on one terminal line: valid UTF-8 passes unchanged except control characters
/// (C0, DEL, C1) and the bidirectional overrides (which reorder what a terminal shows), written as
/// `\n`, `\t`, `\r`, `\xNN` (C0, DEL and each byte of invalid UTF-8) or `\u{XXXX}` (C1 and bidi controls).
/// Every message built from file bytes goes through this before it is printed.
std::string printable(std::string_view text);

/// `text` without a leading UTF-8 byte-order mark (EF BB BF), which editors on Windows write. Readers of
/// text formats call it first, so the mark is neither a character of the first key nor a column.
inline std::string_view withoutByteOrderMark(std::string_view text) {
    return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}

/// True when any diagnostic in the list is an error.
inline bool hasErrors(const std::vector<Diagnostic>& ds) {
    for (const Diagnostic& d : ds)
        if (d.severity == Severity::Error) return true;
    return false;
}

}  // namespace deixis::ai
