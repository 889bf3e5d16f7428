// The fuzz targets: one function per reader that feeds it bytes and checks what the reader promises.
#pragma once

// Shared by the libFuzzer executables (entry/fuzz_entry.cpp, built by cmake/Fuzz.cmake in build-fuzz/)
// and the normal suite (test_fuzz_corpus.cpp replays the seeds and every regression input through the
// same functions). A harness throws BrokenPromise when a reader misbehaves on an input it is allowed to
// reject; under libFuzzer the uncaught exception is a crash with its message, under Catch2 a failure.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"

namespace deixis::game {
struct Level;
}

namespace deixis::fuzz {

/// A reader broke a promise of its header on some input (not: it refused the input, which is its job).
struct BrokenPromise : std::logic_error {
    using std::logic_error::logic_error;
};

/// One fuzz target, named as in tests/fuzz/targets.txt.
struct Target {
    std::string_view name;
    void (*run)(std::span<const std::uint8_t> bytes);
};

/// Every target, in targets.txt order.
std::span<const Target> targets();
/// The target called `name`, or nullptr.
const Target* findTarget(std::string_view name);

// The harnesses (harness_*.cpp).
void fuzzLevel(std::span<const std::uint8_t> bytes);        // parseLevel
void fuzzBrain(std::span<const std::uint8_t> bytes);        // loadBrain (what `brain check` runs), then the executors
void fuzzBrainEval(std::span<const std::uint8_t> bytes);    // evalRulesAndFacts: FACTS, optionally after RULES
void fuzzReplay(std::span<const std::uint8_t> bytes);       // parseReplay, as given and re-sealed
void fuzzInputScript(std::span<const std::uint8_t> bytes);  // parseInputScript
void fuzzLevelTmx(std::span<const std::uint8_t> bytes);     // the Tiled TMX reader (readTiledLevel), shipped tileset
void fuzzLevelTmj(std::span<const std::uint8_t> bytes);     // the Tiled JSON reader, likewise

// Checks the harnesses share.

/// Throws BrokenPromise(what) unless ok.
void expect(bool ok, const char* what);
/// Throws BrokenPromise(what): for messages worth building only when a promise is broken.
[[noreturn]] void fail(const std::string& what);
/// Whether `s` prints as one clean line: valid UTF-8 without C0 controls or DEL.
bool printableLine(std::string_view s);
/// The bytes as text.
std::string_view asText(std::span<const std::uint8_t> bytes);
/// Every diagnostic names `file`, sits inside `text` (line <= lines, col <= that line's length + 1, after
/// any byte-order mark), and formats to one printable line (no control byte, valid UTF-8).
void checkDiagnostics(const std::vector<ai::Diagnostic>& diagnostics, std::string_view text, std::string_view file);
/// The text as an editor on Windows saves it: a byte-order mark and CRLF line endings. Empty when the text
/// already has either (the transformation would not be a pure change of line endings then).
std::string asWindowsText(std::string_view text);
/// Equal diagnostics (file, line, col, severity, message); the message names `what` on failure.
void expectSameDiagnostics(const std::vector<ai::Diagnostic>& a, const std::vector<ai::Diagnostic>& b, const char* what);

// Checks of a parsed level (harness_level.cpp), whatever format it came from.

/// What a valid level promises: tiles for every cell, the hero on the map and not in a wall, placements
/// on the map and not terrain, brain paths its own rule accepts, wm_slots in range.
void checkLevel(const game::Level& level);
/// Everything a parsed level holds apart from its file name, as one comparable string.
std::string describeLevel(const game::Level& level);

}  // namespace deixis::fuzz
