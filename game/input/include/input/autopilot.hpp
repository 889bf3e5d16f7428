// The autopilot: a deterministic goal-directed hero with a seeded play style, turning a World into one TickInput per tick.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "core/tick_input.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// How the autopilot plays: the knobs a seed turns so that many runs of one level are many different
/// players (balance sweeps), not copies of one run. Path costs are BFS steps times a weight per kind of
/// goal; a lower weight means longer detours for it.
struct AutopilotStyle {
    // Eating.
    float eatBelow = 0.5f;          // food is urgent below this share of the starting health
    float hungryFoodWeight = 0.25f; // weight of food while urgent (food that would be wasted is never a goal)
    float foodWeight = 1.5f;        // weight of food otherwise
    // Aggression.
    float shootRange = 7.0f;        // m: visible monsters closer than this get shot at
    int shotChecks = 6;             // line-of-sight casts per tick at most (the nearest candidates first)
    bool shootGenerators = true;    // fire at generators and eggs too, not only at monsters
    // Greed.
    float treasureWeight = 1.0f;
    float keyWeight = 0.8f;         // a key while it holds none
    float spareKeyWeight = 1.5f;    // a key while it holds one already
    float potionWeight = 1.2f;
    // Risk: routes keep this many cells away from every monster it can see when they can (0 = straight through).
    int keepAway = 0;
    // Route: goals towards `heading` cost up to `roam` less, goals behind it up to that much more, so
    // styles drift through a big map in different directions (0 = no preferred direction).
    float roam = 0.0f;
    Vec2 heading{1, 0};             // unit vector
    // Planning.
    float stickiness = 0.8f;        // weight of the goal it already has: below 1, it does not dither
    float jitter = 0.0f;            // random spread of goal costs at each plan, 0..1
    int replanTicks = 30;           // ticks between two plans when nothing else calls for one
    float exitMargin = 1.5f;        // heads for the exit once time left < seconds to it * margin + slack
    float exitSlack = 5.0f;         // s
    /// Goal kinds in order of preference when two goals cost the same.
    std::array<EntityKind, 4> preference{EntityKind::Treasure, EntityKind::Key, EntityKind::Food, EntityKind::Potion};

    /// The style of a seed: 0 gives the defaults above, any other seed its own mix of them.
    static AutopilotStyle fromSeed(std::uint64_t seed);
};

/// Goal EntityKind value meaning "the exit" in AutopilotState::goalKind.
inline constexpr std::int32_t kExitGoal = 100;
/// Half side in cells of the window a plan searches first (the whole map only when nothing is in it).
inline constexpr int kAutopilotPlanRadius = 24;
/// The PCG32 stream of the autopilot's own RNG (distinct from the world's and from the style draws).
inline constexpr std::uint64_t kAutopilotStream = 0xa070b11e7ull;

/// What the autopilot remembers between ticks. One per run: default-constructed for the default style,
/// or seeded. It never touches the world's RNG: the autopilot is an input source outside the
/// simulation, so its choices come from a stream of its own.
struct AutopilotState {
    AutopilotState() = default;
    /// Plays in the style of `seed` (0 = the default style), drawing its random choices from its own stream.
    explicit AutopilotState(std::uint64_t seed);
    /// The autopilot of player `player` (0-based) in a run with `seed` (none: the default style).
    /// Player 1's is exactly AutopilotState(seed) (or the default); the others play the same style
    /// from streams of their own, so heroes side by side do not move as one.
    static AutopilotState forPlayer(std::optional<std::uint64_t> seed, int player);

    AutopilotStyle style;
    Rng rng{0, kAutopilotStream};     // the autopilot's own stream (sidesteps, goal-cost jitter)

    // The goal and the planned path to it, followed until a replan.
    std::int32_t goalKind = -1;       // EntityKind it is heading for (-1 none, kExitGoal the exit)
    CellPos goal;                     // its target cell
    EntityId goalId;                  // the item (invalid for the exit)
    Vec2 goalPos;                     // where to stand at the end: the item itself or the exit cell's centre
    std::vector<CellPos> path;        // from the hero's cell when planned to the goal's cell
    std::size_t pathStep = 0;         // index in `path` of the hero's cell
    std::uint64_t pathGridVersion = 0;  // grid version the path was last checked against
    std::uint32_t nextPlanTick = 0;   // world tick of the next periodic plan
    bool planHungry = false;          // whether food was urgent when it planned
    std::int32_t planKeys = 0;        // keys it held when it planned

    // The exit when it is out of the plan's window: steps by the World's exit field at the last
    // reading (-1 none yet), and cells walked since, so that distance + walked bounds it from above.
    std::int32_t exitSteps = -1;
    std::int32_t walkedSinceExitCheck = 0;
    std::uint32_t exitRecheckTick = 0;  // after an unreachable reading, when to look again

    // Getting unstuck.
    CellPos lastCell{-1, -1};         // hero cell at the previous tick
    std::int32_t stuckTicks = 0;      // ticks without changing cell while heading somewhere
    std::int32_t unstickTicks = 0;    // ticks left of a sidestep after getting stuck
    std::uint8_t unstickDir = 0;
    std::uint32_t decisions = 0;      // ticks it has run

    // How often it searched (tests, benchmarks): wider only when nothing is near.
    std::uint32_t localPlans = 0;     // over the window of kAutopilotPlanRadius around the hero
    std::uint32_t widePlans = 0;      // over a window four times wider
    std::uint32_t mapPlans = 0;       // over the whole map

    // Scratch, reused: no allocation per tick in steady state.
    DistanceField field;
    std::vector<CellPos> sources;
    std::vector<Neighbor> nearby;
    std::vector<CellPos> exits;       // every exit cell of the level (terrain: found once)
    bool exitsKnown = false;
};

/// One tick of autopilot input: shoot visible monsters nearby (turning to face them first), push an
/// ice block at an aligned sno-bee, else follow a planned path to the best pickup (food when health is
/// low, through doors when it holds a key) or to the exit when nothing is left or time runs short.
/// Plans search a window around the hero, wider only when nothing is near; a plan is kept
/// until its goal goes, the path is blocked, the hero strays, or `style.replanTicks` pass. Reads the
/// world only (World::field's cache aside); deterministic for a given state seed. `player` (0-based)
/// is the hero it drives (one AutopilotState per driven hero); a dead hero's autopilot stands still.
TickInput autopilot(const World& world, AutopilotState& state, int player = 0);

}  // namespace deixis::game
