// Helpers shared by the simulation tests: build a level from inline text, run ticks, find entities.
#pragma once

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "level/level.hpp"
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

inline void run(World& world, int ticks, TickInput input = {}) {
    for (int i = 0; i < ticks; ++i) world.tick(input);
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
