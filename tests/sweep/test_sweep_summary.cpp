// Sweep numbers: the Wilson interval, nearest-rank percentiles, run seeds, and summaries of run lines.
#include <catch2/catch.hpp>

#include <set>

#include "files/gnuplot.hpp"

#include "sweep/sweep_run.hpp"
#include "sweep/sweep_summary.hpp"

using namespace deixis::app;

TEST_CASE("the Wilson interval matches published values and stays inside [0, 1]", "[sweep]") {
    // Wilson (1927), z = 1.96: 0/10 -> [0, 0.2775]; 5/10 -> [0.2366, 0.7634]; 10/10 -> [0.7225, 1].
    auto [lo0, hi0] = wilson95(0, 10);
    CHECK(lo0 == Approx(0.0).margin(1e-12));
    CHECK(hi0 == Approx(0.2775).margin(1e-4));
    auto [lo5, hi5] = wilson95(5, 10);
    CHECK(lo5 == Approx(0.2366).margin(1e-4));
    CHECK(hi5 == Approx(0.7634).margin(1e-4));
    auto [lo10, hi10] = wilson95(10, 10);
    CHECK(lo10 == Approx(0.7225).margin(1e-4));
    CHECK(hi10 == Approx(1.0).margin(1e-12));
    // More runs, a tighter interval around the same rate.
    auto [a, b] = wilson95(50, 100);
    CHECK(b - a < hi5 - lo5);
    CHECK(wilson95(0, 0) == std::make_pair(0.0, 0.0));
}

TEST_CASE("percentiles are nearest-rank over sorted values", "[sweep]") {
    const std::vector<double> v{10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
    CHECK(percentile(v, 50) == 50);
    CHECK(percentile(v, 90) == 90);
    CHECK(percentile(v, 100) == 100);
    CHECK(percentile({7}, 90) == 7);
    CHECK(percentile({}, 50) == 0);
}

TEST_CASE("run seeds are a pure function of the sweep seed and the run, all distinct", "[sweep]") {
    std::set<std::uint64_t> seen;
    for (int r = 0; r < 1000; ++r) {
        CHECK(runSeed(7, r) == runSeed(7, r));
        CHECK(runSeed(7, r) != 0);  // 0 would be the autopilot's default style
        seen.insert(runSeed(7, r));
    }
    CHECK(seen.size() == 1000);
    CHECK(runSeed(7, 0) != runSeed(8, 0));
}

TEST_CASE("a summary counts wins, deaths by what killed, damage by kind, and times of the wins", "[sweep]") {
    auto run = [](const char* level, const char* outcome, int ticks, const char* killer, int grunt, int ghost) {
        nlohmann::ordered_json r;
        r["level"] = level;
        r["outcome"] = outcome;
        r["ticks"] = ticks;
        r["damage_by_kind"] = {{"grunt", grunt}, {"ghost", ghost}, {"thief", 0}, {"snobee", 0}};
        r["death"] = killer ? nlohmann::ordered_json{{"cause", "melee"}, {"by", killer}, {"at", {1.5, 2.5}}} : nullptr;
        return r;
    };
    const std::vector<nlohmann::ordered_json> runs{run("a.lvl", "completed", 600, nullptr, 10, 0),
                                                   run("a.lvl", "died", 300, "grunt", 100, 5),
                                                   run("a.lvl", "completed", 1200, nullptr, 0, 20),
                                                   run("a.lvl", "died", 900, "drain", 0, 0),
                                                   run("b.lvl", "time_up", 10800, nullptr, 0, 0)};
    const nlohmann::ordered_json s = summarize({"a.lvl", "b.lvl"}, runs);
    const auto& a = s["levels"][0];
    CHECK(a["level"] == "a.lvl");
    CHECK(a["runs"] == 4);
    CHECK(a["wins"] == 2);
    CHECK(a["win_rate"] == 0.5);
    CHECK(a["finish_s_median"] == 10.0);  // seconds of game time: 600 ticks at 60 Hz
    CHECK(a["finish_s_p90"] == 20.0);
    CHECK(a["deaths"] == 2);
    CHECK(a["deaths_by_kind"]["grunt"] == 1);
    CHECK(a["deaths_by_kind"]["drain"] == 1);
    CHECK(a["damage_by_kind"]["grunt"] == 110);
    CHECK(a["damage_by_kind"]["ghost"] == 25);
    const auto& b = s["levels"][1];
    CHECK(b["wins"] == 0);
    CHECK(b["finish_s_median"].is_null());  // no win: no time to finish
    CHECK(b["time_up"] == 1);
    CHECK(summaryCsv(s).find("a.lvl,4,2,0.5,") != std::string::npos);
    CHECK(summaryTable(s).find("a.lvl") != std::string::npos);
}

TEST_CASE("the CSV quotes a level path with a comma and the table lines up under long paths", "[sweep]") {
    nlohmann::ordered_json r;
    r["level"] = "levels/odd,\"name\".lvl";
    r["outcome"] = "completed";
    r["ticks"] = 600;
    r["damage_by_kind"] = {{"grunt", 0}, {"ghost", 0}, {"thief", 0}, {"snobee", 0}};
    r["death"] = nullptr;
    nlohmann::ordered_json shortRun = r;
    shortRun["level"] = "a.lvl";
    const nlohmann::ordered_json s = summarize({r["level"], "a.lvl"}, {r, shortRun});
    const std::string csv = summaryCsv(s);
    CHECK(csv.find("\n\"levels/odd,\"\"name\"\".lvl\",1,1,") != std::string::npos);
    CHECK(csv.find("\na.lvl,1,1,") != std::string::npos);
    // Every row of the table starts its numbers in the same column, whatever the path's length.
    const std::string table = summaryTable(s);
    std::vector<std::size_t> runsColumn;
    std::size_t start = 0;
    for (std::size_t end; (end = table.find('\n', start)) != std::string::npos; start = end + 1) {
        const std::string line = table.substr(start, end - start);
        if (line.find(".lvl") != std::string::npos) runsColumn.push_back(line.find(" 1 "));
    }
    REQUIRE(runsColumn.size() == 4);  // the main table, then deaths and damage by kind
    CHECK(runsColumn[0] == runsColumn[1]);
    CHECK(runsColumn[0] != std::string::npos);
}

TEST_CASE("a summary gives medians, damage per run with an interval and the earliest deaths with their commands",
          "[sweep]") {
    auto run = [](int index, const char* outcome, int ticks, int score, int damage) {
        nlohmann::ordered_json r;
        r["level"] = "lv/bob's crypt.lvl";
        r["run"] = index;
        r["seed"] = 1000 + index;
        r["outcome"] = outcome;
        r["ticks"] = ticks;
        r["score"] = score;
        r["health"] = 50;
        r["damage_by_kind"] = {{"grunt", damage}, {"ghost", 0}, {"thief", 0}, {"snobee", 0}};
        r["treasure"] = 2;
        r["kills"] = index;
        r["loot_stolen"] = 1;
        r["death"] = std::string(outcome) == "died" ? nlohmann::ordered_json{{"cause", "melee"}, {"by", "grunt"}, {"at", {1.5, 2.5}}}
                                                    : nlohmann::ordered_json(nullptr);
        return r;
    };
    std::vector<nlohmann::ordered_json> runs;
    for (int i = 0; i < 8; ++i) runs.push_back(run(i, i < 7 ? "died" : "time_up", 6000 - 600 * i, 100 * i, 10 * i));
    const nlohmann::ordered_json s = summarize({"lv/bob's crypt.lvl"}, runs, {"bob's crypt"})["levels"][0];
    CHECK(s["time_up"] == 1);
    CHECK(s["deaths"] == 7);
    CHECK(s["score_median"] == 300.0);  // nearest rank of 0..700
    CHECK(s["health_end_median"] == 50.0);
    CHECK(s["treasure_median"] == 2.0);
    CHECK(s["thefts_median"] == 1.0);
    CHECK(s["kills_median"] == 3.0);
    CHECK(s["damage_per_run"]["mean"] == 35.0);
    CHECK(s["damage_per_run"]["mean_ci95"][0].get<double>() < 35.0);
    CHECK(s["damage_per_run"]["mean_ci95"][1].get<double>() > 35.0);
    // The five earliest deaths, earliest first: runs 6, 5, 4, 3, 2 (run 7 ran out of time).
    REQUIRE(s["worst_runs"].size() == static_cast<std::size_t>(kWorstRuns));
    CHECK(s["worst_runs"][0]["run"] == 6);
    CHECK(s["worst_runs"][0]["died_s"] == 40.0);
    CHECK(s["worst_runs"][4]["run"] == 2);
    const std::string command = s["worst_runs"][0]["command"];
    CHECK(command.find(" play 'lv/bob'\\''s crypt.lvl' --headless --autopilot --seed 1006 --ticks 2400 "
                       "--record 'bob'\\''s crypt-run6.replay'") != std::string::npos);
    const std::string table = summaryTable(summarize({"lv/bob's crypt.lvl"}, runs, {"bob's crypt"}));
    CHECK(table.find(command) != std::string::npos);
    CHECK(table.find("to finish, s") != std::string::npos);
}

TEST_CASE("shell words are quoted only when they must be", "[sweep]") {
    CHECK(shellWord("levels/dungeon.lvl") == "levels/dungeon.lvl");
    CHECK(shellWord("two words") == "'two words'");
    CHECK(shellWord("$(touch x)") == "'$(touch x)'");
    CHECK(shellWord("bob's") == "'bob'\\''s'");
    CHECK(shellWord("") == "''");
}

TEST_CASE("levels that share a stem get distinct picture names", "[sweep]") {
    CHECK(pictureNames({"levels/dungeon.lvl", "tutorial.lvl"}) == std::vector<std::string>{"dungeon", "tutorial"});
    CHECK(pictureNames({"maps/arena.tmx", "maps/arena.json", "x.lvl"}) ==
          std::vector<std::string>{"arena.tmx", "arena.json", "x"});
    CHECK(pictureNames({"a/crypt.lvl", "b/crypt.lvl"}) == std::vector<std::string>{"a-crypt.lvl", "b-crypt.lvl"});
    CHECK(pictureNames({"a/crypt.lvl", "a/crypt.lvl"}) == std::vector<std::string>{"a-crypt.lvl-1", "a-crypt.lvl-2"});
    CHECK(pictureNames({"new\nline.lvl"}) == std::vector<std::string>{"new_line"});
}

TEST_CASE("gnuplot strings hold any text: quotes doubled, control bytes spliced in, backticks inert", "[sweep]") {
    using deixis::game::gnuplotString;
    CHECK(gnuplotString("crypt_gen05") == "'crypt_gen05'");
    CHECK(gnuplotString("bob's") == "'bob''s'");
    CHECK(gnuplotString("a`touch x`\"b\";c") == "'a`touch x`\"b\";c'");
    CHECK(gnuplotString("new\nline") == "'new'.\"\\012\".'line'");
    CHECK(gnuplotString("cr\xc3\xa9\xc3\xa9") == "'cr\xc3\xa9\xc3\xa9'");
}
