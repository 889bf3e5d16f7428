// A monster kind's brain as the game runs it: the AI library's compiled Brain plus the game's own checks.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "deixis/ai/arbiter.hpp"
#include "deixis/ai/brain.hpp"
#include "level/brain_files.hpp"
#include "npc/npc_perception.hpp"

namespace deixis::game {

/// The leaf behaviors implemented in C++ that brain files may name in behavior/3.
enum class LeafBehavior : std::uint8_t { Chase, Flee, Pickup, Wander, Attack, Avoid, Push, LookAt };
inline constexpr int kLeafBehaviorCount = 8;
/// "chase", "flee", "pickup", "wander", "attack", "avoid", "push", "look_at".
const char* leafBehaviorName(LeafBehavior b);

/// The per-slot functions the game writes (`:- function(distance/1).` and so on).
enum class NpcFunction : std::uint8_t { Distance, Interest, Valence };

/// Most behaviors one brain may declare (one bit each in the act phase's held mask).
inline constexpr int kMaxBehaviors = 32;

/// One monster kind's brain, compiled once per run and shared, read-only, by every NPC that runs it
/// (and by a restarted run of the same files). `brain` is exactly what ai::loadBrain makes of the file:
/// the game adds no goal of its own and drops none, so `deixis brain dump` shows the network the game
/// runs. What the game adds is how to feed and obey it: which known sensor each predicate is, which
/// leaf behavior each behavior is, which resource is the legs.
struct NpcBrainDef {
    MonsterKind kind = MonsterKind::Grunt;
    std::string file;        // as resolved; diagnostics and traces name it
    std::uint64_t hash = 0;  // of the bytes compiled (what the replay header stamps)
    ai::Brain brain;
    int slots = ai::kDefaultSlots;
    std::array<int, kSensorCount> sensor{};         // predicate index of each known sensor, -1 when undeclared
    std::vector<std::pair<int, int>> sensorWrites;  // (Sensor, predicate index) of each declared sensor
    std::vector<int> sensorsUsed;                   // predicate indices of the declared sensors
    std::vector<int> derivedLive;                   // derived predicates the goals or the host read back
    std::vector<LeafBehavior> leaf;                 // per behavior index
    std::vector<NpcFunction> functions;             // per declared function, in declaration order
    int legs = -1, gaze = -1, hands = -1;           // resource indices, -1 when the brain uses none
    KindMask queryKinds = 0;                        // entity kinds its perception must look for

    int predicateCount() const { return static_cast<int>(brain.spec.predicates.size()); }
    int behaviorCount() const { return static_cast<int>(leaf.size()); }
    int functionCount() const { return static_cast<int>(functions.size()); }
};

/// The resource requests of one NPC's active behaviours this tick, as act makes them: each active behaviour
/// asks for each resource it declares at |strength| x the declared priority, pointing the gaze at its target
/// slot (fleeing and wandering look where they run: slot -1). `choices` has one entry per behaviour; returns
/// how many requests were written into `out` (at most out.size()).
int resourceRequests(const NpcBrainDef& def, std::span<const ai::BehaviorChoice> choices,
                     std::span<ai::ResourceRequest> out);

/// A compiled brain, or why there is none. Warnings come back with a brain too.
struct NpcBrainBuild {
    std::shared_ptr<const NpcBrainDef> def;  // null on errors
    std::vector<ai::Diagnostic> diagnostics;
};

/// Compiles one kind's brain with the library (ai::loadBrain at `slots` working-memory slots), then checks
/// what only the game knows: every sensor, function, behavior and resource must be one it implements.
/// A `host` goal compiles with a warning: the game asserts no goals itself, so it never fires.
NpcBrainBuild compileNpcBrain(const BrainSource& source, int slots);

/// The brains of one run, one per monster kind. A kind without one (tests) has monsters that stand still.
struct BrainSet {
    std::array<std::shared_ptr<const NpcBrainDef>, kMonsterKindCount> kinds{};
    const NpcBrainDef* of(MonsterKind kind) const { return kinds[static_cast<std::size_t>(kind)].get(); }
};

/// compileNpcBrain for every source; any error leaves `brains` empty and says why.
struct BrainSetBuild {
    std::shared_ptr<const BrainSet> brains;  // null on errors
    std::vector<ai::Diagnostic> diagnostics;
    bool ok() const { return brains != nullptr; }
};
BrainSetBuild compileBrains(const std::vector<BrainSource>& sources, int slots);

}  // namespace deixis::game
