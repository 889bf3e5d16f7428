// What a run did, as JSON: `play --stats`, and one line per run of `sweep`.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/simulation.hpp"

namespace deixis::app {

/// {level, ticks, outcome, score, health, hero: {position, bolts_fired, blocks_pushed, damage_taken},
///  monsters: {kind: alive}, behavior_ticks: {name: n}, damage_by_kind: {kind: hp}, loot_stolen,
///  blocks_broken, monsters_killed, treasure_collected}. Keys in this order.
nlohmann::ordered_json runReport(const game::Simulation& sim);

}  // namespace deixis::app
