// High scores: parsing and writing the JSON tables, ranking, and the locked read-add-write of a save.
#include "scores/high_scores.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "files/files.hpp"

namespace deixis::scores {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kFormat = "deixis-high-scores";
constexpr int kVersion = 1;
const std::vector<ScoreEntry> kEmpty;

/// Ranking: higher score first, then the faster run; an equal entry goes after those already there.
bool ranksBefore(const ScoreEntry& a, const ScoreEntry& b) {
    return a.score != b.score ? a.score > b.score : a.ticks < b.ticks;
}

std::optional<ScoreEntry> entryFrom(const Json& j) {
    if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || !j.contains("score") ||
        !j["score"].is_number_integer())
        return std::nullopt;
    ScoreEntry e;
    e.name = arcadeName(j["name"].get<std::string>());
    e.score = j["score"].get<std::int64_t>();
    if (j.contains("ticks") && j["ticks"].is_number_unsigned()) e.ticks = j["ticks"].get<std::uint64_t>();
    if (j.contains("when") && j["when"].is_string()) e.when = j["when"].get<std::string>().substr(0, 10);
    return e;
}

/// The first free `path.broken-<n>`.
std::string asideName(const std::string& path) {
    for (int n = 1;; ++n) {
        const std::string candidate = path + ".broken-" + std::to_string(n);
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(candidate, ec))) return candidate;
    }
}

/// An exclusive lock on `path.lock` for as long as it lives (flock: released when the process ends).
class FileLock {
public:
    explicit FileLock(const std::string& path) {
        fd_ = ::open((path + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd_ < 0) {
            error_ = std::strerror(errno);
            return;
        }
        while (::flock(fd_, LOCK_EX) != 0) {
            if (errno == EINTR) continue;
            error_ = std::strerror(errno);
            ::close(fd_);
            fd_ = -1;
            return;
        }
    }
    ~FileLock() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;
    bool held() const { return fd_ >= 0; }
    const std::string& error() const { return error_; }

private:
    int fd_ = -1;
    std::string error_;
};

}  // namespace

bool qualifies(const std::vector<ScoreEntry>& table, std::int64_t score, std::uint64_t ticks) {
    if (table.size() < HighScores::kTop) return true;
    return ranksBefore(ScoreEntry{"", score, ticks, ""}, table.back());
}

std::string arcadeName(const std::string& typed) {
    std::string name;
    for (const char c : typed) {
        if (name.size() == 3) break;
        if (c >= 'a' && c <= 'z') name += static_cast<char>(c - 'a' + 'A');
        else if (c >= 'A' && c <= 'Z') name += c;
    }
    while (name.size() < 3) name += 'A';
    return name;
}

std::optional<HighScores> HighScores::parse(const std::string& bytes, std::string* error) {
    const auto fail = [&](const std::string& why) -> std::optional<HighScores> {
        if (error) *error = why;
        return std::nullopt;
    };
    const Json j = Json::parse(bytes, nullptr, false);
    if (j.is_discarded()) return fail("not JSON (cut short or damaged)");
    if (!j.is_object() || j.value("format", "") != kFormat) return fail("not a deixis high-score file");
    if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != kVersion)
        return fail("a high-score file of another version");
    if (!j.contains("tables") || !j["tables"].is_object()) return fail("no tables");
    HighScores hs;
    for (const auto& [key, rows] : j["tables"].items()) {
        if (!rows.is_array()) return fail("table '" + key.substr(0, 40) + "' is not a list");
        for (const Json& row : rows) {
            const std::optional<ScoreEntry> e = entryFrom(row);
            if (!e) return fail("an entry of table '" + key.substr(0, 40) + "' is not {name, score}");
            hs.add(key, *e);
        }
    }
    return hs;
}

HighScores HighScores::load(const std::string& path, std::string* notice) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (!fs::exists(st)) return {};
    std::string why;
    std::optional<HighScores> parsed;
    if (fs::is_directory(st)) {
        why = "a directory, not a file";
    } else if (const std::optional<std::string> bytes = game::readFile(path, &why)) {
        parsed = parse(*bytes, &why);
    }
    if (parsed) return *parsed;
    HighScores empty;
    const std::string aside = asideName(path);
    fs::rename(path, aside, ec);
    if (ec) {
        empty.stuck_ = true;
        if (notice)
            *notice = path + ": warning: high scores unreadable (" + why + "), and it cannot be moved aside (" +
                      ec.message() + "): left as it is; new scores are not saved over it";
    } else if (notice) {
        *notice = path + ": warning: high scores unreadable (" + why + "): moved aside to " + aside +
                  "; starting with empty tables";
    }
    return empty;
}

const std::vector<ScoreEntry>& HighScores::table(const std::string& key) const {
    const auto it = tables_.find(key);
    return it == tables_.end() ? kEmpty : it->second;
}

int HighScores::add(const std::string& key, ScoreEntry entry) {
    std::vector<ScoreEntry>& t = tables_[key];
    if (!qualifies(t, entry.score, entry.ticks)) {
        if (t.empty()) tables_.erase(key);
        return -1;
    }
    entry.name = arcadeName(entry.name);
    const auto at = std::upper_bound(t.begin(), t.end(), entry, ranksBefore);
    const int rank = static_cast<int>(at - t.begin());
    t.insert(at, std::move(entry));
    if (t.size() > kTop) t.resize(kTop);
    return rank;
}

std::string HighScores::json() const {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["tables"] = nlohmann::ordered_json::object();
    for (const auto& [key, rows] : tables_) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const ScoreEntry& e : rows) list.push_back({{"name", e.name}, {"score", e.score}, {"ticks", e.ticks}, {"when", e.when}});
        j["tables"][key] = list;
    }
    return j.dump(2) + "\n";
}

HighScores::Recorded HighScores::record(const std::string& path, const std::string& key, const ScoreEntry& entry) {
    Recorded r;
    std::error_code ec;
    const fs::path target(path);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const FileLock lock(path);
    if (!lock.held()) {
        r.error = path + ": error: cannot save high scores (" + lock.error() + ")";
        r.tables = load(path, &r.notice);
        r.rank = r.tables.add(key, entry);
        return r;
    }
    r.tables = load(path, &r.notice);
    r.rank = r.tables.add(key, entry);
    if (r.tables.stuck_) {
        r.error = path + ": error: high scores not saved: the unreadable file is still in the way";
        return r;
    }
    if (r.rank < 0) return r;  // nothing changed: nothing to write
    std::string why;
    r.saved = game::writeFile(path, r.tables.json(), &why);
    if (!r.saved) r.error = why;
    return r;
}

}  // namespace deixis::scores
