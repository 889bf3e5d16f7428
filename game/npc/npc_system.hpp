// The role-passing NPC system: perception into working memory, batched brains, goals, arbitration, leaf behaviors.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "deixis/ai/arbiter.hpp"
#include "deixis/ai/goals.hpp"
#include "deixis/ai/rules.hpp"
#include "deixis/ai/working_memory.hpp"
#include "level/brain_files.hpp"
#include "npc/npc_navigation.hpp"
#include "npc/npc_perception.hpp"
#include "core/task_pool.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// Settings of the NPC system (Box2D-style definition struct).
struct NpcOptions {
    /// Full perception (AABB query, appraisal, ray casts, working-memory offer) runs for each NPC every
    /// `senseInterval` ticks, staggered by NPC index so the cost is spread evenly; distance-based
    /// predicates (near, touching, far, nearest, in_path, heard, ...) and nullary ones are refreshed for
    /// every NPC every tick from remembered positions. 1 = full sensing every tick. Usually 1..8.
    int senseInterval = 8;
    /// Of those full senses, every `scanInterval` ticks also runs the Box2D AABB query for objects other
    /// than the hero (treasure, keys, blocks, ...); in between, the hero (one known entity) is sensed
    /// directly and remembered objects keep their last sighting. Sliding blocks already in memory are
    /// tracked every tick. Rounded up to a multiple of senseInterval. Usually 8..32.
    int scanInterval = 16;
    /// Threads for sense, think and act (the caller's included; physics stays single-threaded). Each
    /// phase splits every brain's NPCs into contiguous parts; what touches shared state (the RNG, kills,
    /// loot claims) runs afterwards in NPC order, so the hashes are the same for any thread count.
    int threads = 1;
};

/// The leaf behaviors implemented in C++ that brain files may name in behavior/3.
enum class LeafBehavior : std::uint8_t { Chase, Flee, Pickup, Wander, Attack, Avoid, Push, LookAt };
inline constexpr int kLeafBehaviorCount = 8;
/// "chase", "flee", "pickup", "wander", "attack", "avoid", "push", "look_at".
const char* leafBehaviorName(LeafBehavior b);

/// One monster kind's compiled brain and the structure-of-arrays state of every NPC running it.
/// NPCs are addressed by their local index (stable while the monster lives; freed slots are reused
/// LIFO). Per-slot arrays are indexed [npc * slots + slot], per-NPC arrays [npc].
struct NpcBrain {
    MonsterKind kind = MonsterKind::Grunt;
    std::string file;
    ai::CompiledBrain compiled;
    std::optional<ai::GoalNetwork> goals;
    mutable ai::GoalScratch scratch;  // introspection only (traces from const views; evaluateBatch uses batchScratch)
    std::vector<ai::GoalScratch> partGoals;            // one per TaskPool part (think)
    std::vector<ai::ArbiterPool::Scratch> partArbiter; // one per part (act)
    std::unique_ptr<ai::BatchedExecutor> executor;
    ai::WorkingMemoryPool memory;
    ai::ArbiterPool arbiter;
    int slots = ai::kDefaultSlots;
    int capacity = 0;
    int stride = 0;            // predicates + 1: the extra always-zero column backs goal(P, S, true)
    int functionCount = 0;
    std::array<int, kSensorCount> sensor{};    // predicate index of each known sensor, -1 when undeclared
    std::vector<int> derivedLive;              // derived predicates to read back from the executor
    std::vector<int> sensorsUsed;              // declared sensors (written every tick)
    std::vector<std::pair<int, int>> sensorWrites;  // (Sensor, predicate index) of each declared sensor
    std::vector<LeafBehavior> leaf;            // per behavior index
    std::vector<std::string> functionNames;    // declared function/1 names, in declaration order
    int legs = -1, gaze = -1, hands = -1;      // resource indices, -1 when the brain uses none
    KindMask queryKinds = 0;

    // Per NPC.
    std::vector<EntityId> entity;
    std::vector<std::uint8_t> used;
    std::vector<int> freeList;
    std::vector<ai::SlotMask> masks;           // [npc * stride + predicate]
    std::vector<ai::BehaviorChoice> choices;   // [npc * behaviors + b]
    std::vector<ai::ResourceGrant> grants;     // [npc * resources + r]
    std::vector<NpcBody> body;                 // position, facing, timers (npc_perception.hpp)
    std::vector<ai::SlotMask> visible;         // slots whose object was in sight at the last full sense
    // Per slot.
    std::vector<SlotObject> slot;

    int live = 0;
};

/// The MonsterController that runs brain files. Build it with installNpcBrains.
class NpcSystem final : public MonsterController {
public:
    NpcSystem(const World& world, NpcOptions options);

    /// Compiles one kind's brain; errors come back as positioned diagnostics (and leave the kind unset).
    std::vector<ai::Diagnostic> addBrain(const World& world, const BrainSource& source);
    bool hasBrain(MonsterKind kind) const { return brains_[static_cast<std::size_t>(kind)] != nullptr; }

    void sense(const World& world) override;
    void think(const World& world) override;
    void act(World& world) override;
    void hashInto(Hasher& hasher) const override;

    /// NPC-ticks each leaf behavior was active (held legs, gaze or hands), summed over brains, by name
    /// in alphabetical order; every behavior some brain declares appears, zeros included.
    std::vector<std::pair<std::string, std::uint64_t>> behaviorTicks() const;
    /// One JSON object (one line, no newline) with the NPC's working memory, masks, goal strengths,
    /// chosen behaviors and resource grants for the last tick; empty when `entity` is not a live NPC.
    std::string traceJson(const World& world, std::uint32_t entityIndex) const;
    /// The same content as readable text (debug overlay, click-to-inspect).
    std::string traceText(const World& world, std::uint32_t entityIndex) const;
    /// The active behavior holding the legs (or gaze) of a monster, e.g. "chase"; empty if none.
    std::string activeBehavior(std::uint32_t entityIndex) const;
    /// Entities in a monster's working memory (render overlay lines), slot order, live ones only.
    std::vector<EntityId> memoryOf(const World& world, std::uint32_t entityIndex) const;
    /// Working-memory slot count and occupancy of a monster (tests): {slots, occupied}; {0,0} if none.
    std::pair<int, int> memoryUse(std::uint32_t entityIndex) const;
    /// Loot a thief has picked up, items broken by sno-bees (stats).
    std::int32_t lootStolen() const { return lootStolen_; }
    std::int32_t blocksBroken() const { return blocksBroken_; }

    const NpcBrain* brain(MonsterKind kind) const { return brains_[static_cast<std::size_t>(kind)].get(); }

private:
    /// Per-part scratch of the parallel phases (no allocation per tick in steady state).
    struct Deferred {
        int brain = 0;         // MonsterKind index
        int npc = 0;
        bool reroll = false;   // wandering: draw a new heading from the world's RNG
        bool pushing = false;  // the legs pushed a block this tick
    };
    // One cache line apart at least: the parts write their own scratch on different cores.
    struct alignas(64) PartScratch {
        // NPC-ticks each behavior held a resource, per brain kind (behaviors <= 32), for this part's NPCs.
        std::array<std::array<std::uint64_t, 32>, kMonsterKindCount> ticks{};
        std::vector<Neighbor> neighbors;
        std::vector<ai::Appraisal> offers;
        std::vector<Candidate> kept;
        std::vector<ai::ResourceRequest> requests;
        std::vector<Deferred> deferred;  // NPC order within the part
    };
    struct Ref {
        std::int8_t brain = -1;
        std::int32_t npc = -1;
        std::uint32_t generation = 0;
    };
    const Ref* ref(std::uint32_t entityIndex) const;
    void sync(const World& world);
    int allocate(NpcBrain& b, EntityId id, const World& world);
    void grow(NpcBrain& b, int capacity);
    /// Runs job(part) for every part: on the pool's threads with kParallelNpcs live NPCs or more,
    /// else one after another on this thread.
    void fanOut(const std::function<void(int)>& job);
    static constexpr int kParallelNpcs = 512;
    void senseRange(const World& world, int part, bool shove);
    void fullSense(const World& world, NpcBrain& b, int npc, bool scan, PartScratch& ps);
    void updateMasks(const World& world, NpcBrain& b, int npc);
    void thinkRange(int part);
    void actRange(World& world, int part);
    void writeBodies(World& world);
    void actNpc(World& world, NpcBrain& b, int npc, int part, PartScratch& ps);
    void finishNpc(World& world, NpcBrain& b, const Deferred& d);
    void wander(World& world, NpcBrain& b, int npc);
    static const SlotObject* slotTarget(const World& world, const NpcBrain& b, int npc, int slot);
    void steer(World& world, NpcBrain& b, int npc, Vec2 desired);
    Vec2 routeTo(const World& world, Vec2 from, Vec2 to, bool targetIsHero);
    void updateHeroField(const World& world);

    NpcOptions options_;
    std::array<std::unique_ptr<NpcBrain>, kMonsterKindCount> brains_{};
    std::vector<Ref> refs_;  // by entity slot
    std::uint32_t tick_ = 0;
    // Per-tick world facts every NPC reads (read once in sense).
    Vec2 heroPos_;
    EntityId heroId_;
    bool heroAlive_ = false;
    bool heroPowered_ = false;
    float perception_ = 8.0f;
    HeroField heroField_;  // shared by every chaser/fleer, brought up to date at the start of act
    std::unique_ptr<TaskPool> pool_;
    std::vector<PartScratch> parts_;
    std::vector<std::uint32_t> claimed_;  // loot taken this tick (two thieves never take one item)
    std::int32_t blocksPushed_ = 0;  // world total seen at the last sense: a shove is heard by sno-bees
    std::int32_t shoveWatch_ = 0;    // ticks left during which remembered blocks may be sliding
    std::vector<EntityId> known_;    // world.monsters() at the last sync
    std::int32_t lootStolen_ = 0;
    std::int32_t blocksBroken_ = 0;
};

/// Builds the thinking world's controller: compiles each kind's brain (sources from loadBrainFiles) and
/// installs an NpcSystem as the world's monster controller. On any error the world keeps its current
/// controller and the diagnostics (file:line:col) say why. Warnings are returned too.
std::vector<ai::Diagnostic> installNpcBrains(World& world, const std::vector<BrainSource>& brains,
                                             const NpcOptions& options = {});

/// loadBrainFiles(world.level()) then installNpcBrains: the one call the app makes after `World world(level)`.
std::vector<ai::Diagnostic> installLevelBrains(World& world, const NpcOptions& options = {});

/// The world's NpcSystem, or null when it runs another controller.
const NpcSystem* npcSystemOf(const World& world);

}  // namespace deixis::game
