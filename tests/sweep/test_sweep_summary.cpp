// Sweep numbers: the Wilson interval, nearest-rank percentiles, run seeds, and summaries of run lines.
#include <catch2/catch.hpp>

#include <set>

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
    CHECK(a["ticks_median"] == 600.0);
    CHECK(a["ticks_p90"] == 1200.0);
    CHECK(a["deaths"] == 2);
    CHECK(a["deaths_by_kind"]["grunt"] == 1);
    CHECK(a["deaths_by_kind"]["drain"] == 1);
    CHECK(a["damage_by_kind"]["grunt"] == 110);
    CHECK(a["damage_by_kind"]["ghost"] == 25);
    const auto& b = s["levels"][1];
    CHECK(b["wins"] == 0);
    CHECK(b["ticks_median"].is_null());  // no win: no time to finish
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
    REQUIRE(runsColumn.size() == 2);
    CHECK(runsColumn[0] == runsColumn[1]);
}
