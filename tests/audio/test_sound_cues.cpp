// Which effects a run's events play, tick by tick: every effect of the bank from the events that make it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "audio/sound_cues.hpp"
#include "input/input_script.hpp"
#include "level/level.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

using namespace deixis;
using audio::Effect;

namespace {

struct Heard {
    std::uint32_t tick;
    Effect effect;
    float pan;
};

/// Plays `levelText` on `scriptText` for `ticks` ticks (or until the run ends) and lists what it sounds like.
std::vector<Heard> hear(const std::string& levelText, const std::string& scriptText, int ticks) {
    game::LevelParse parsed = game::parseLevel(levelText, "inline.lvl");
    REQUIRE(parsed.level);
    const game::RunFilesLoad load = game::loadLevelBrains(*parsed.level);
    REQUIRE(load.files);
    const game::InputScript script = game::parseInputScript(scriptText, "inline.txt");
    REQUIRE(script.errors.empty());
    game::Simulation sim(*parsed.level, load.files->brains);
    game::InputCursor cursor(script.runs);
    audio::SoundCues cues;
    std::vector<audio::Cue> out;
    std::vector<Heard> heard;
    for (int t = 0; t < ticks && sim.outcome() == game::Outcome::Running; ++t) {
        sim.tick(cursor.next());
        out.clear();
        cues.map(sim.world(), out);
        for (const audio::Cue& c : out) heard.push_back({sim.tickCount(), c.effect, c.pan});
    }
    return heard;
}

std::vector<Effect> effects(const std::vector<Heard>& heard) {
    std::vector<Effect> e;
    for (const Heard& h : heard) e.push_back(h.effect);
    return e;
}

int count(const std::vector<Heard>& heard, Effect effect) {
    return static_cast<int>(std::count_if(heard.begin(), heard.end(), [&](const Heard& h) { return h.effect == effect; }));
}

}  // namespace

TEST_CASE("a key, the door it opens and the exit sound in that order", "[audio][cues]") {
    const std::vector<Heard> heard = hear("time_limit = 0\nhealth_drain = 0\nmap:\n#########\n#@.kDD.X#\n#########\n", "200 E", 400);
    CHECK(effects(heard) == std::vector<Effect>{Effect::Key, Effect::Door, Effect::LevelComplete});  // two door tiles: one sound
}

TEST_CASE("bolts hit a generator, then destroy it, the fire is heard each time", "[audio][cues]") {
    const std::vector<Heard> heard =
        hear("time_limit = 0\nhealth_drain = 0\ngenerator_health = 3\ngenerator_interval = 3600\nfire_interval = 0.5\n"
             "map:\n########\n#@...G.#\n########\n",
             "200 - fire", 200);
    CHECK(count(heard, Effect::Fire) >= 3);
    CHECK(count(heard, Effect::Hit) == 2);  // the third bolt's blow is heard as the destruction
    CHECK(count(heard, Effect::GeneratorDestroyed) == 1);
    const auto destroyed = std::find_if(heard.begin(), heard.end(), [](const Heard& h) { return h.effect == Effect::GeneratorDestroyed; });
    CHECK(destroyed->pan > 0.2f);  // right of the map's centre
    CHECK(std::none_of(heard.begin(), heard.end(), [](const Heard& h) { return h.effect == Effect::Hit && h.tick > 150; }));
}

TEST_CASE("a monster shot dies with its own sound", "[audio][cues]") {
    const std::vector<Heard> heard = hear("time_limit = 0\nhealth_drain = 0\nmap:\n##########\n#@......g#\n##########\n", "300 - fire", 300);
    CHECK(count(heard, Effect::MonsterDeath) == 1);
    CHECK(count(heard, Effect::Fire) >= 1);
}

TEST_CASE("a grunt's blows hurt the hero, the warning sounds below a quarter of its health, then death", "[audio][cues]") {
    const std::vector<Heard> heard =
        hear("time_limit = 0\nhealth_drain = 0\nhero_health = 20\nmonster_damage = 3\nmap:\n#######\n#@.g..#\n#######\n", "", 3000);
    CHECK(count(heard, Effect::HeroHurt) >= 5);
    CHECK(count(heard, Effect::LowHealth) == 1);  // 20 -> ... -> 5 -> 2 (below 5): once, then death soon after
    REQUIRE(!heard.empty());
    CHECK(heard.back().effect == Effect::Death);
}

TEST_CASE("the slow drain is not heard as hurt, but the warning repeats while health stays low", "[audio][cues]") {
    const std::vector<Heard> heard = hear("time_limit = 0\nhealth_drain = 1\nhero_health = 40\nmap:\n#####\n#@..#\n#####\n", "", 60 * 60);
    CHECK(count(heard, Effect::HeroHurt) == 0);
    // Below 10 hit points from 9 (at 31 s) to the end at 40 s: at 31, 35 and 39 s.
    CHECK(count(heard, Effect::LowHealth) == 3);
    REQUIRE(!heard.empty());
    CHECK(heard.back().effect == Effect::Death);
}

TEST_CASE("time running out sounds like a death", "[audio][cues]") {
    const std::vector<Heard> heard = hear("time_limit = 2\nhealth_drain = 0\nmap:\n#####\n#@..#\n#####\n", "", 600);
    CHECK(effects(heard) == std::vector<Effect>{Effect::Death});
}
