// Whole-file reading and writing: the one place the product opens files (levels, brains, replays, scripts).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace deixis::game {

/// The file's exact bytes, or nullopt with a short reason in *error ("no such file", "is a directory",
/// ...; the caller names the file). Reads at start-up and on reload only, never during a tick.
std::optional<std::string> readFile(const std::string& path, std::string* error = nullptr);

/// The bytes of a stream the user names on the command line (an `--input` script): `-` is standard
/// input; a regular file, a FIFO or pipe (`<(...)`) or a character device (`/dev/null`) is read to its
/// end, at most `maxBytes` (beyond that: nullopt, "larger than N MiB", so `/dev/zero` ends too). A
/// directory or a socket is refused. Unlike readFile, whose files other files name, this waits for a
/// FIFO's writer: the user asked for that stream. nullopt with a short reason in *error.
std::optional<std::string> readUserStream(const std::string& path, std::size_t maxBytes, std::string* error = nullptr);

/// Writes `bytes` to `path`, creating missing parent directories. The bytes go to a temporary file
/// next to it first (its own per process and call: `path.part.<pid>.<n>`), synced and renamed over the
/// target when complete, so an interrupted write never leaves a half-written file (a replay, a level,
/// a high-score table) behind, and two writers at once leave one whole version. false with a one-line
/// reason on failure.
bool writeFile(const std::string& path, std::string_view bytes, std::string* error = nullptr);
inline bool writeFile(const std::string& path, const std::vector<std::uint8_t>& bytes, std::string* error = nullptr) {
    return writeFile(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error);
}

/// A text file written line by line while a run goes on (a --trace), created (with missing folders)
/// or truncated when opened. Not atomic: a reader may watch it grow.
class LineFile {
public:
    /// Opens `path` for writing; false with a one-line reason.
    bool open(const std::string& path, std::string* error = nullptr);
    bool isOpen() const { return file_ != nullptr; }
    /// Appends `line` and a newline.
    void writeLine(std::string_view line);
    LineFile() = default;
    ~LineFile();
    LineFile(const LineFile&) = delete;
    LineFile& operator=(const LineFile&) = delete;

private:
    std::FILE* file_ = nullptr;
};

/// Finds a file named by a relative path: as given (relative to the working directory), then relative
/// to the data directory (dataDir(): $DEIXIS_DATA_DIR, the source tree, or the installed data), then
/// relative to each ancestor directory of `near` (e.g. the replay file that names a level). Returns the
/// first that exists, else `path` unchanged.
std::string locate(const std::string& path, const std::string& near = {});

}  // namespace deixis::game
