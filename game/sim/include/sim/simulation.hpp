// Simulation: one run of a level, owning the world, the NPC system and the compiled brains; it owns the tick.
#pragma once

#include <cstdint>
#include <memory>

#include "core/hash.hpp"
#include "core/tick_input.hpp"
#include "npc/npc_brain.hpp"
#include "npc/npc_system.hpp"
#include "sim/run_stats.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// The phases of a tick, in the order Simulation::tick runs them.
enum class TickPhase : std::uint8_t { Input, Sense, Think, Act, Physics, Mechanics, Hash };
inline constexpr int kTickPhaseCount = 7;
/// "input", "sense", "think", "act", "physics", "mechanics", "hash".
const char* tickPhaseName(TickPhase phase);

/// Told when each phase of a tick ends (the frame benchmark times them). Optional.
class TickObserver {
public:
    virtual ~TickObserver() = default;
    virtual void phaseDone(TickPhase phase) = 0;
};

/// One run: a World built from a level, the NPC system running the level's brains on it, and the run's
/// statistics. Identical level, brains and inputs give identical hashes, whatever `options.threads` is.
/// Non-copyable: Box2D 2.4 cannot copy or restore a world, so neither can a run (seeking re-simulates).
/// Non-movable: recorders, observers and the app's session hold references to it.
class Simulation {
public:
    /// `brains` come from compileBrains (sim/run_files.hpp reads them with the level). Kinds without
    /// a brain, or null brains, leave those monsters standing still (tests of the world alone).
    /// `players`: heroes in play, 1..kMaxPlayers (World's constructor places them).
    Simulation(const Level& level, std::shared_ptr<const BrainSet> brains, NpcOptions options = {}, int players = 1);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// One 60 Hz tick; returns the state hash after it. Once the run is decided (outcome() is not
    /// Running) a tick changes nothing and returns the same hash.
    std::uint64_t tick(TickInput input, TickObserver* observer = nullptr);
    /// The same with one input per player (player 1 first; entries past players() are ignored).
    std::uint64_t tickPlayers(const PlayerInputs& inputs, TickObserver* observer = nullptr);
    /// Heroes in play.
    int players() const { return world_->players(); }
    /// A player joins between two ticks (World::joinPlayer: a new hero next to player 1; its stats
    /// row and the monsters' co-op appraisal follow). Returns the new player (0-based) or -1. Not at
    /// tick 0: a hero there would be a starting player (--players N), and a replay could not tell.
    int joinPlayer();

    /// Live editing, between two ticks: the monsters of every kind whose brain differs in `brains` think
    /// with the new one from the next tick on (NpcSystem::replaceBrain: bodies and working memory kept).
    /// The hash goes on from the same state, so a run with a swap is reproducible only by one that makes
    /// the same swap at the same tick: replays do not record swaps, and the app ends a recording at one.
    void replaceBrains(std::shared_ptr<const BrainSet> brains);

    const World& world() const { return *world_; }
    /// The world, for tools and tests that change it between ticks (requestSpawn, setFlags, ...).
    World& world() { return *world_; }
    const NpcSystem& npcs() const { return *npcs_; }
    const RunStats& stats() const { return stats_; }
    const BrainSet& brains() const { return *brains_; }
    std::shared_ptr<const BrainSet> sharedBrains() const { return brains_; }
    std::uint32_t tickCount() const { return world_->tickCount(); }
    Outcome outcome() const { return world_->outcome(); }

    /// The 64-bit state hash: the world (World::hashInto), then the minds of the monsters and the run
    /// counters they affect (hashMindsInto).
    std::uint64_t stateHash() const;
    /// The same with every entity rehashed from scratch (tests: the world's hash cache never differs).
    std::uint64_t stateHashUncached() const;
    /// The hash after the last tick (at tick 0: of the fresh world).
    std::uint64_t lastHash() const { return lastHash_; }
    /// The monsters' part of the hash: NPC working memory and arbiters, loot stolen, blocks broken.
    void hashMindsInto(Hasher& hasher) const;

private:
    std::shared_ptr<const BrainSet> brains_;
    std::unique_ptr<World> world_;
    std::unique_ptr<NpcSystem> npcs_;
    RunStats stats_;
    std::uint64_t lastHash_ = 0;
};

}  // namespace deixis::game
