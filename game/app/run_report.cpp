// The JSON summary of a run, from the world's state and the run's statistics.
#include "run_report.hpp"

namespace deixis::app {

nlohmann::ordered_json runReport(const game::Simulation& sim) {
    const game::World& world = sim.world();
    const game::RunStats& stats = sim.stats();
    nlohmann::ordered_json monsters = nlohmann::ordered_json::object();
    nlohmann::ordered_json damage = nlohmann::ordered_json::object();
    const std::array<int, game::kMonsterKindCount> counts = world.monsterCounts();
    for (int k = 0; k < game::kMonsterKindCount; ++k) {
        const char* name = game::monsterKindName(static_cast<game::MonsterKind>(k));
        monsters[name] = counts[static_cast<std::size_t>(k)];
        damage[name] = stats.damageByKind[static_cast<std::size_t>(k)];
    }
    nlohmann::ordered_json ticks = nlohmann::ordered_json::object();
    for (const auto& [name, count] : sim.npcs().behaviorTicks()) ticks[name] = count;
    const game::HeroView hero = world.hero();
    nlohmann::ordered_json j;
    j["level"] = world.level().file;
    j["ticks"] = world.tickCount();
    j["outcome"] = game::outcomeName(world.outcome());
    j["score"] = hero.score;
    j["health"] = hero.health;
    j["hero"] = {{"position", {hero.position.x, hero.position.y}},
                 {"bolts_fired", stats.boltsFired},
                 {"blocks_pushed", stats.blocksPushed},
                 {"damage_taken", stats.damageTaken}};
    // Every player's hero (the fields above are player 1's, as before co-op).
    nlohmann::ordered_json heroes = nlohmann::ordered_json::array();
    for (int player = 0; player < world.players(); ++player) {
        const game::HeroView h = world.hero(player);
        const game::HeroTally& t = stats.heroes[static_cast<std::size_t>(player)];
        heroes.push_back({{"player", player + 1},
                          {"alive", h.alive},
                          {"score", h.score},
                          {"health", h.health},
                          {"keys", h.keys},
                          {"position", {h.position.x, h.position.y}},
                          {"monsters_killed", t.monstersKilled},
                          {"damage_taken", t.damageTaken},
                          {"damage_dealt", t.damageDealt},
                          {"generators_destroyed", t.generatorsDestroyed},
                          {"robbed", {{"times", t.timesRobbed}, {"keys", t.keysRobbed}, {"points", t.pointsRobbed}}},
                          {"death", t.died ? game::causeName(t.deathCause) : ""}});
    }
    j["players"] = world.players();
    j["heroes"] = heroes;
    j["monsters"] = monsters;
    j["behavior_ticks"] = ticks;
    j["damage_by_kind"] = damage;
    j["loot_stolen"] = stats.lootStolen;
    j["blocks_broken"] = stats.blocksBroken;
    j["monsters_killed"] = stats.monstersKilled;
    j["treasure_collected"] = stats.treasureCollected;
    return j;
}

}  // namespace deixis::app
