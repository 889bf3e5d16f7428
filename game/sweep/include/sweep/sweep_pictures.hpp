// Balance sweeps, the pictures: where the hero got hurt and died (the game's renderer), finishing times (gnuplot).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "level/level.hpp"

namespace deixis::app {

/// How a damage map is drawn.
struct DamageMapOptions {
    std::string file;    // the level's file as the user named it (the title's first words)
    double scale = 0;    // hit points per cell at the top of the colour scale; 0: the worst cell's
    int maxPixels = 1600;  // the map's longer side in the picture at most (larger maps are scaled down)
};

/// DIR/<name>-damage.png: the level as the game draws it at tick 0, a heat map of the damage the hero
/// took per cell over every run (yellow a little to red at the top of the scale), a cross where each
/// run's hero died, a title (file and level name), and a numbered colour scale in hit points per cell.
/// A map too large for maxPixels is drawn at the game's smallest tile size, then scaled down, and its
/// cells summed in square bins so that each bin stays visible (the scale then says hit points per bin).
/// Rendered headless through OSMesa. false with the reason printed.
bool writeDamageMap(const std::string& path, const game::Level& level, const std::vector<const nlohmann::ordered_json*>& runs,
                    const DamageMapOptions& options);

/// DIR/<name>-outcomes.png: each run's finishing time (s) against its outcome, with gnuplot: the count
/// of each outcome under its column, the level's time limit as a line (none when 0). Every string
/// reaches gnuplot quoted (gnuplotString) on its stdin, no shell involved. false with the reason printed
/// (gnuplot missing, or what gnuplot said when it failed).
bool writeOutcomePlot(const std::string& path, const std::string& title, const std::vector<const nlohmann::ordered_json*>& runs,
                      double timeLimitSeconds);

}  // namespace deixis::app
