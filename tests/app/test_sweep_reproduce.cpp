// A sweep run reproduced alone: `play --headless --seed S --ticks T` ends on the hash the sweep recorded.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::Child;

TEST_CASE("every sweep run can be played again on its own from its seed", "[app][sweep]") {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-out" / "sweep_reproduce";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string level = std::string(DEIXIS_SOURCE_DIR) + "/levels/icefield.lvl";
    Child sweep({DEIXIS_EXE, "sweep", level, "--runs", "3", "--seed", "42", "--out", "s"}, dir.string());
    REQUIRE(sweep.wait(300) == 0);
    std::istringstream lines(deixis::testing::slurp(dir / "s" / "runs.jsonl"));
    int checked = 0;
    std::set<std::string> hashes;
    for (std::string line; std::getline(lines, line);) {
        const nlohmann::json run = nlohmann::json::parse(line);
        const std::string seed = std::to_string(run["seed"].get<std::uint64_t>());
        const std::string ticks = std::to_string(run["ticks"].get<unsigned>());
        Child play({DEIXIS_EXE, "play", level, "--headless", "--seed", seed, "--ticks", ticks}, dir.string());
        REQUIRE(play.wait(300) == 0);
        INFO(play.out());
        CHECK(play.out().find("final hash " + run["hash"].get<std::string>()) != std::string::npos);
        CHECK(play.out().find(std::string("outcome ") + run["outcome"].get<std::string>()) != std::string::npos);
        hashes.insert(run["hash"].get<std::string>());
        ++checked;
    }
    CHECK(checked == 3);
    CHECK(hashes.size() == 3);  // three seeds, three different playthroughs
}
