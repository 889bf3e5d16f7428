// SimpleMonsters: the default monster controller (chase by distance field, wander, flee while the hero is powered).
#pragma once

#include <cstdint>
#include <vector>

#include "world/world.hpp"

namespace deixis::game {

/// A deterministic non-AI controller: a monster that is within perception radius of the hero and has
/// line of sight chases along the shared hero distance field; for three seconds after losing sight it
/// keeps following that field (tracking by scent); otherwise it wanders, changing heading at random
/// (world RNG, slot order) every so often. While the hero is powered, monsters that saw it recently
/// flee uphill along the same field. Ghosts fly straight at a visible hero. The role-passing NPC
/// system replaces it.
class SimpleMonsters final : public MonsterController {
public:
    void sense(const World& world) override;
    void think(const World& world) override;
    void act(World& world) override;
    void hashInto(Hasher& hasher) const override;

private:
    // Per-monster memory by entity slot; `id` tells whether the slot still belongs to the same monster.
    struct Memory {
        EntityId id;
        bool seesHero = false;
        std::int32_t lastSeenTick = -1000000;
        std::uint8_t wanderDir = 0;  // TickInput direction 1..8 while wandering
        std::int32_t wanderTicks = 0;
    };
    enum class Mode : std::uint8_t { Wander, Chase, Search, Flee };
    std::vector<Memory> memory_;
    std::vector<Mode> mode_;
};

}  // namespace deixis::game
