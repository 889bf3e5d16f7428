// Helpers shared by the simulation tests: build a level from inline text, run ticks, find entities.
#pragma once

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "level/level.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "world/world.hpp"

namespace deixis::game::testing {

/// Parses inline level text; fails the test (with the diagnostics) when it is not valid.
inline Level levelFrom(const std::string& text, const std::string& name = "inline.lvl") {
    LevelParse p = parseLevel(text, name);
    std::string all;
    for (const ai::Diagnostic& d : p.diagnostics) all += ai::format(d) + "\n";
    INFO(all);
    REQUIRE(p.level.has_value());
    return *p.level;
}

/// Reads a file of the source tree (shipped levels, fixtures).
inline std::string readSource(const std::string& relative) {
    std::ifstream in(std::string(DEIXIS_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The brains `level` names (or the shipped defaults), compiled; fails the test on any error.
inline std::shared_ptr<const BrainSet> levelBrains(const Level& level) {
    const RunFilesLoad load = loadLevelBrains(level);
    std::string all;
    for (const ai::Diagnostic& d : load.diagnostics) all += ai::format(d) + "\n";
    INFO(all);
    REQUIRE(load.files);
    return load.files->brains;
}

/// A run of `level` whose monsters think with the level's brains, as in the game.
inline std::unique_ptr<Simulation> thinking(const Level& level, NpcOptions options = {}) {
    return std::make_unique<Simulation>(level, levelBrains(level), options);
}

/// A run of `level` whose monsters have no brains and stand still (tests of the world's own mechanics).
inline std::unique_ptr<Simulation> mindless(const Level& level) { return std::make_unique<Simulation>(level, nullptr); }

inline void run(Simulation& sim, int ticks, TickInput input = {}) {
    for (int i = 0; i < ticks; ++i) sim.tick(input);
}

/// Index of the first live entity of a kind, or EntityId::kNone.
inline std::uint32_t firstOf(const World& world, EntityKind kind) {
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i) && world.kindAt(i) == kind) return i;
    return EntityId::kNone;
}

inline int countOf(const World& world, EntityKind kind) {
    int n = 0;
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i) && world.kindAt(i) == kind) ++n;
    return n;
}

}  // namespace deixis::game::testing
