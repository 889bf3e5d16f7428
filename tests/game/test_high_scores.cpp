// High scores: ranking, the file format, broken files moved aside, and saves by several games at once.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "files/files.hpp"
#include "scores/high_scores.hpp"

namespace fs = std::filesystem;
using deixis::scores::arcadeName;
using deixis::scores::HighScores;
using deixis::scores::ScoreEntry;

namespace {

fs::path scratch(const char* name) {
    const fs::path d = fs::temp_directory_path() / ("deixis-scores-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

}  // namespace

TEST_CASE("high scores: ten per table, higher score first, the faster run on a tie", "[scores]") {
    HighScores hs;
    for (int i = 0; i < 12; ++i) hs.add("level:Tutorial Arena", {"abc", 100 * i, 600, "2026-12-24"});
    const auto& t = hs.table("level:Tutorial Arena");
    REQUIRE(t.size() == HighScores::kTop);
    CHECK(t.front().score == 1100);
    CHECK(t.back().score == 200);
    CHECK(t.front().name == "ABC");
    CHECK(hs.add("level:Tutorial Arena", {"ZZZ", 100, 1, ""}) == -1);     // below the last: not in
    CHECK(hs.add("level:Tutorial Arena", {"FST", 1100, 300, ""}) == 0);   // same score, faster: first
    CHECK(hs.add("level:Tutorial Arena", {"SLW", 1100, 900, ""}) == 2);   // same score, slower: after both
    CHECK(hs.table("campaign:Shipped").empty());
    CHECK(arcadeName("j.d") == "JDA");
    CHECK(arcadeName("\xff\x01") == "AAA");
}

TEST_CASE("high scores: a saved file reads back as it was", "[scores]") {
    HighScores hs;
    hs.add("level:The Dungeon", {"KEN", 3160, 7090, "2026-12-24"});
    hs.add("campaign:Shipped", {"AMY", 4200, 20000, "2026-12-23"});
    std::string error;
    const auto back = HighScores::parse(hs.json(), &error);
    INFO(error);
    REQUIRE(back);
    CHECK(back->json() == hs.json());
    CHECK(back->table("level:The Dungeon").front().name == "KEN");
}

TEST_CASE("high scores: a cut-short file and a directory in its place are moved aside, never lost", "[scores]") {
    const fs::path dir = scratch("broken");
    const std::string path = (dir / "scores.json").string();
    HighScores hs;
    hs.add("level:The Dungeon", {"KEN", 3160, 7090, ""});
    const std::string whole = hs.json();
    REQUIRE(deixis::game::writeFile(path, whole.substr(0, whole.size() / 2)));
    std::string notice;
    const HighScores empty = HighScores::load(path, &notice);
    CHECK(empty.table("level:The Dungeon").empty());
    CHECK(notice.find("moved aside to " + path + ".broken-1") != std::string::npos);
    CHECK(deixis::game::readFile(path + ".broken-1") == whole.substr(0, whole.size() / 2));  // the bytes kept

    // A directory where the file should be: moved aside too, and the next save works.
    fs::create_directories(path);
    const HighScores::Recorded r = HighScores::record(path, "level:The Dungeon", {"AMY", 10, 5, ""});
    CHECK(r.notice.find(".broken-2") != std::string::npos);
    CHECK(r.saved);
    CHECK(r.rank == 0);
    CHECK(fs::is_directory(path + ".broken-2"));
    CHECK(HighScores::load(path).table("level:The Dungeon").size() == 1);
    fs::remove_all(dir);
}

TEST_CASE("high scores: a file of something else or of another version is refused by parse", "[scores]") {
    std::string error;
    CHECK_FALSE(HighScores::parse("[1,2,3]", &error));
    CHECK(error == "not a deixis high-score file");
    CHECK_FALSE(HighScores::parse(R"({"format":"deixis-high-scores","version":9,"tables":{}})", &error));
    CHECK(error.find("another version") != std::string::npos);
    CHECK_FALSE(HighScores::parse(R"({"format":"deixis-high-scores","version":1,"tables":{"x":[{"name":1}]}})", &error));
    CHECK(HighScores::parse(R"({"format":"deixis-high-scores","version":1,"tables":{}})"));
}

TEST_CASE("high scores: four games saving at once keep every entry in a readable file", "[scores]") {
    const fs::path dir = scratch("concurrent");
    const std::string path = (dir / "scores.json").string();
    constexpr int kGames = 4, kSaves = 2;
    for (int g = 0; g < kGames; ++g) {
        const pid_t pid = ::fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            bool ok = true;
            for (int s = 0; s < kSaves; ++s)
                ok = HighScores::record(path, "level:Arena", {"P" + std::string(1, static_cast<char>('A' + g)), 100 * g + s, 60, ""}).saved && ok;
            ::_exit(ok ? 0 : 1);
        }
    }
    for (int g = 0; g < kGames; ++g) {
        int status = 0;
        REQUIRE(::wait(&status) > 0);
        CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    }
    std::string notice;
    const HighScores hs = HighScores::load(path, &notice);
    CHECK(notice.empty());  // never unreadable
    CHECK(hs.table("level:Arena").size() == kGames * kSaves);  // and no one's save lost
    fs::remove_all(dir);
}

TEST_CASE("high scores: a read-only place gives a reason, keeps the old file, and never crashes", "[scores]") {
    if (::geteuid() == 0) return;  // root writes anywhere: nothing to see
    const fs::path dir = scratch("readonly");
    const std::string path = (dir / "scores.json").string();
    REQUIRE(HighScores::record(path, "level:Arena", {"OLD", 5, 60, ""}).saved);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const HighScores::Recorded r = HighScores::record(path, "level:Arena", {"NEW", 50, 60, ""});
    CHECK_FALSE(r.saved);
    CHECK(r.error.find("cannot save high scores") != std::string::npos);
    fs::permissions(dir, fs::perms::owner_all);
    CHECK(HighScores::load(path).table("level:Arena").front().name == "OLD");
    fs::remove_all(dir);
}
