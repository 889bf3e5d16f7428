// Balance sweeps, the pictures: where the hero got hurt and died (the game's renderer), finishing times (gnuplot).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "level/level.hpp"

namespace deixis::app {

/// DIR/<name>-damage.png: the level as the game draws it at tick 0, a heat map of the damage the hero
/// took per cell over every run (transparent to yellow to red, by share of the worst cell), and a
/// cross where each run's hero died. Rendered headless through OSMesa. false with the reason printed.
bool writeDamageMap(const std::string& path, const game::Level& level, const std::vector<const nlohmann::ordered_json*>& runs);

/// DIR/<name>-outcomes.png: each run's finishing time (s) against its outcome, with gnuplot. false with
/// the reason printed (gnuplot missing or failing).
bool writeOutcomePlot(const std::string& path, const std::string& title, const std::vector<const nlohmann::ordered_json*>& runs);

}  // namespace deixis::app
