// High scores: the top ten of each level and of each campaign, kept as one JSON file per user.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace deixis::scores {

/// One line of a table. `name` is three letters A-Z, as an arcade cabinet takes them.
struct ScoreEntry {
    std::string name;
    std::int64_t score = 0;
    std::uint64_t ticks = 0;  // how long the run took (ties: the faster run ranks higher)
    std::string when;         // UTC date of the run, YYYY-MM-DD (shown, never compared)
};

/// Whether `score` would enter a table holding `table` (fewer than kTop entries, or better than the last).
bool qualifies(const std::vector<ScoreEntry>& table, std::int64_t score, std::uint64_t ticks);

/// Three letters A-Z from what a player typed: lower case raised, other bytes dropped, padded with 'A'.
std::string arcadeName(const std::string& typed);

/// Every table of one file. Keys are "level:<name>" and "campaign:<name>" (the level's or campaign's
/// `name`, so a moved file keeps its table).
class HighScores {
public:
    static constexpr std::size_t kTop = 10;

    /// The tables in `path`. A missing file is an empty set. A file that cannot be read as tables (cut
    /// short, not JSON, a directory in its place) is moved aside to `path.broken-<n>` when it can be,
    /// and the set starts empty; `notice` then says what happened and where the old bytes are.
    static HighScores load(const std::string& path, std::string* notice = nullptr);
    /// The same from bytes (tests, fuzzing): nullopt with a reason when they are not a table file.
    static std::optional<HighScores> parse(const std::string& bytes, std::string* error = nullptr);

    const std::vector<ScoreEntry>& table(const std::string& key) const;
    /// Adds an entry where it ranks (higher score first, then fewer ticks, then the earlier entry);
    /// returns its rank 0..kTop-1, or -1 when it did not make the table (nothing changes then).
    int add(const std::string& key, ScoreEntry entry);
    std::string json() const;

    /// What record() did.
    struct Recorded;
    /// Adds `entry` to the table `key` of the file at `path` under a lock (other games may save at the
    /// same time): re-reads the file, adds, and writes it through a temporary and a rename, so a crash
    /// or a second writer never leaves an unreadable file and no one's entry is lost.
    static Recorded record(const std::string& path, const std::string& key, const ScoreEntry& entry);

private:
    std::map<std::string, std::vector<ScoreEntry>> tables_;
    bool stuck_ = false;  // a broken file could not be moved aside: never write over it
};

struct HighScores::Recorded {
    int rank = -1;        // where the entry ranks, -1 when it did not make the table
    bool saved = false;   // the file now holds it
    std::string notice;   // a broken file moved aside (say where), or empty
    std::string error;    // why it was not saved, or empty
    HighScores tables;    // the tables as saved (or as read, when not saved)
};

}  // namespace deixis::scores
