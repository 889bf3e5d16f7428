// The role-passing NPC system: perception into working memory, batched brains, goals, arbitration, leaf behaviors.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/hash.hpp"
#include "core/task_pool.hpp"
#include "deixis/ai/arbiter.hpp"
#include "deixis/ai/functions.hpp"
#include "deixis/ai/goals.hpp"
#include "deixis/ai/rules.hpp"
#include "deixis/ai/working_memory.hpp"
#include "npc/npc_brain.hpp"
#include "npc/npc_navigation.hpp"
#include "npc/npc_perception.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// Settings of the NPC system (Box2D-style definition struct).
/// The state hash's layout of the minds (NpcOptions::mindHash).
enum class MindHash : std::uint8_t { Chained, PerNpc };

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
    /// Threads for sense, think, act and the hash (the caller's included; the Box2D step stays on one,
    /// with the moves of monsters out of it beside it: World::physics). Each
    /// phase splits every kind's NPCs into contiguous parts; what touches shared state (the RNG, kills,
    /// loot) runs afterwards in NPC order, so the hashes are the same for any thread count.
    int threads = 1;
    /// Live NPCs from which the phases run their parts on the pool's threads; below it they run one after
    /// another on the calling thread (waking workers costs more than a few hundred NPCs' work). The same
    /// parts either way, so the same hashes. Tests set 0 to run the workers on small levels.
    int minParallelNpcs = 512;
    /// How the state hash takes in the minds (NpcSystem::hashInto). PerNpc: each NPC's record is hashed
    /// on its own (on the pool's threads), then those words go in, in slot order, so the hash phase
    /// scales with threads like the others. Chained: one chain through every record, the hash replays of
    /// format 1 and 2 were recorded with (ReplayRunner picks it for them).
    MindHash mindHash = MindHash::PerNpc;
};

/// Every NPC of one monster kind, structure-of-arrays, running that kind's brain. NPCs are addressed by
/// their local index (stable while the monster lives; freed indices are reused LIFO). Per-slot arrays
/// are indexed [npc * slots + slot], per-NPC arrays [npc].
struct NpcPopulation {
    std::shared_ptr<const NpcBrainDef> def;  // the compiled brain (shared, read-only)
    int slots = ai::kDefaultSlots;
    int capacity = 0;
    int live = 0;
    int stride = 0;  // predicates per NPC in `masks`

    std::unique_ptr<ai::BatchedExecutor> executor;
    ai::BatchedExecutor::MaskWriter sensors;        // sense's direct stores into the executor's lanes
    ai::WorkingMemoryPool memory;
    ai::ArbiterPool arbiter;
    mutable ai::GoalScratch scratch;                    // introspection only (traces from const views)
    std::vector<ai::GoalScratch> partGoals;             // one per TaskPool part (think)
    std::vector<ai::ArbiterPool::Scratch> partArbiter;  // one per part (act)

    // Per NPC.
    std::vector<EntityId> entity;
    std::vector<std::uint8_t> used;
    std::vector<int> freeList;
    std::vector<ai::SlotMask> masks;           // [npc * stride + predicate]: sensors as last written (derived
                                               // ones too when slots > 8; else they are read in place)
    ai::FloatFunctions functions;              // per-slot values goals may scale by (distance, interest, valence)
    std::vector<ai::BehaviorChoice> choices;   // [npc * behaviors + b]
    std::vector<ai::ResourceGrant> grants;     // [npc * resources + r]
    std::vector<NpcBody> body;                 // position, facing, timers (npc_perception.hpp)
    std::vector<ai::SlotMask> visible;         // slots whose object was in sight at the last full sense
    // Per slot.
    std::vector<SlotObject> slot;

    const NpcBrainDef& brain() const { return *def; }
    MonsterKind kind() const { return def->kind; }
};

/// Runs the monsters' brains. The Simulation calls sense, think and act between the world's input and
/// physics phases, and track after the world's mechanics (which monsters were born and which died).
class NpcSystem {
public:
    /// Adopts the monsters `world` already has (the level's, reported as its tick-0 events).
    NpcSystem(const World& world, std::shared_ptr<const BrainSet> brains, NpcOptions options = {});
    ~NpcSystem();
    NpcSystem(const NpcSystem&) = delete;
    NpcSystem& operator=(const NpcSystem&) = delete;

    // --- The NPC phases of a tick ----------------------------------------------------------------------
    /// Perception into working memory and sensor masks. Reads the world as the last tick left it (and
    /// what track noted of its events: a shoved ice block is heard at the next sense).
    void sense(const World& world);
    /// A hero joined mid-level (World::joinPlayer): from now on appraisal tells the heroes apart.
    void heroesChanged(const World& world) { coop_ = world.players() > 1; }
    /// Every kind's rules to closure, batched, then its goal network: each behavior's target slot. Reads
    /// nothing of the world (which it locks while the parts run).
    void think(const World& world);
    /// Arbitration of legs, gaze and hands, then the granted behaviors steer, take and break things.
    void act(World& world);
    /// Reads the tick's events once it is over: Spawned and Died monsters (the population follows at
    /// the next sense: a monster's mind starts with its first sense, and the hash at the end of a tick
    /// is of the minds that tick thought with) and shoved ice (heard at the next sense).
    void track(const World& world);
    /// Mixes every NPC's persistent state (working memory, arbiter holders, timers) into the hash, in
    /// the options' MindHash layout; PerNpc hashes the records on the pool. Any thread count, one value.
    void hashInto(Hasher& hasher) const;

    /// Live editing: from the next tick on, monsters of `def->kind` think with `def`. Each keeps its body
    /// (position, health, what it carries: the world's) and its working memory (what it has in mind
    /// and how recently it used each slot: perception's, not the brain's); everything the old brain
    /// derived restarts: masks and goals are recomputed at the next sense and think, and the arbiter
    /// forgets who held the legs, gaze and hands. Other kinds are not affected. The working-memory size
    /// is the level's, so it cannot change here. Behavior totals so far are kept, by name.
    void replaceBrain(std::shared_ptr<const NpcBrainDef> def);

    // --- Reading the minds (stats, traces, the F1 overlay, tests) --------------------------------------
    /// NPC-ticks each leaf behavior was active (held legs, gaze or hands), summed over kinds, by name in
    /// alphabetical order; every behavior some brain declares appears, zeros included.
    std::vector<std::pair<std::string, std::uint64_t>> behaviorTicks() const;
    /// One JSON object (one line, no newline) with the NPC's working memory, masks, goal strengths,
    /// chosen behaviors and resource grants for the last tick; empty when `entity` is not a live NPC.
    std::string traceJson(const World& world, std::uint32_t entityIndex) const;
    /// The same content as readable text (debug overlay, click-to-inspect).
    std::string traceText(const World& world, std::uint32_t entityIndex) const;
    /// The active behavior holding the legs (or gaze) of a monster, e.g. "chase"; empty if none.
    std::string activeBehavior(std::uint32_t entityIndex) const;
    /// What the behavior holding a monster's legs was after in the last tick (the hero it chases, the
    /// treasure it runs to), or an invalid id (no target, nobody holds the legs, not an NPC).
    EntityId legsTarget(const World& world, std::uint32_t entityIndex) const;
    /// Entities in a monster's working memory (render overlay lines), slot order, live ones only.
    std::vector<EntityId> memoryOf(const World& world, std::uint32_t entityIndex) const;
    /// Working-memory slot count and occupancy of a monster (tests): {slots, occupied}; {0,0} if none.
    std::pair<int, int> memoryUse(std::uint32_t entityIndex) const;
    /// The population and NPC index of the monster in entity slot `entityIndex` when it is alive and has a
    /// mind (`deixis why`, tools); {nullptr, -1} otherwise.
    std::pair<const NpcPopulation*, int> mindOf(const World& world, std::uint32_t entityIndex) const;
    /// The population of one kind, or null when the kind has no brain.
    const NpcPopulation* population(MonsterKind kind) const { return kinds_[static_cast<std::size_t>(kind)].get(); }
    /// Parts of the NPC phases that ran on worker threads so far (0 with one thread or few NPCs).
    std::uint64_t workerParts() const { return pool_->workerParts(); }
    /// The NPC phases' threads, lent to the world's physics (level of detail) between act and mechanics;
    /// null below minParallelNpcs live NPCs, where waking the workers costs more than the work.
    TaskPool* pool() const;

private:
    /// Per-part scratch of the parallel phases (no allocation per tick in steady state).
    struct Deferred {
        int kind = 0;          // MonsterKind index
        int npc = 0;
        bool reroll = false;   // wandering: draw a new heading from the world's RNG
        bool pushing = false;  // the legs pushed a block this tick
    };
    // One cache line apart at least: the parts write their own scratch on different cores.
    struct alignas(64) PartScratch {
        // NPC-ticks each behavior held a resource, per kind (behaviors <= kMaxBehaviors), for this part's NPCs.
        std::array<std::array<std::uint64_t, kMaxBehaviors>, kMonsterKindCount> ticks{};
        std::vector<Neighbor> neighbors;
        std::vector<ai::Appraisal> offers;
        std::vector<Candidate> kept;
        std::vector<ai::ResourceRequest> requests;
        std::vector<Deferred> deferred;  // NPC order within the part
        DistanceField route;                // localStep's search (a target other than the hero)
        std::vector<CellPos> routeSources;
    };
    struct Ref {
        std::int8_t kind = -1;
        std::int32_t npc = -1;
        std::uint32_t generation = 0;
    };
    const Ref* ref(std::uint32_t entityIndex) const;
    void install(std::shared_ptr<const NpcBrainDef> def);
    int allocate(NpcPopulation& p, EntityId id, const World& world);
    void release(NpcPopulation& p, int npc);
    void applyPopulation(const World& world);
    /// A melee blow of the last tick (track): struck/1 at the next sense.
    void noteBlow(EntityId monster, EntityId target);
    void grow(NpcPopulation& p, int capacity);
    /// Runs job(part) for every part: on the pool's threads with options_.minParallelNpcs live NPCs or
    /// more, else one after another on this thread. The world is locked meanwhile (World::Lock): the
    /// parts only read it, and write their own NPCs' rows.
    void fanOut(const World& world, const std::function<void(int)>& job);

    // Sense (npc_sense.cpp).
    void gatherBodies(const World& world, int part);
    void senseRange(const World& world, int part, bool shove);
    void fullSense(const World& world, NpcPopulation& p, int npc, bool scan, PartScratch& ps);
    void keepWorthwhile(const World& world, const NpcPopulation& p, int npc, PartScratch& ps) const;
    void keepOneHero(NpcPopulation& p, int npc, PartScratch& ps) const;
    void lookAt(const World& world, const NpcPopulation& p, int npc, PartScratch& ps) const;
    void refreshSlots(const World& world, NpcPopulation& p, int npc, bool scan, const PartScratch& ps);
    void updateMasks(const World& world, NpcPopulation& p, int npc);
    /// updateMasks' part for the slots holding heroes (heard, lost, blocking, hurt_by, quarry); returns
    /// the quarry's slot or -1.
    int heroSlotsSense(const NpcPopulation& p, int npc, ai::SlotMask heroSlots, SlotObject* slots, const NpcBody& body,
                       ai::SlotMask* m) const;
    void updateFunctions(NpcPopulation& p, int npc);

    // Think (npc_system.cpp).
    void thinkRange(int part);
    void thinkBlock(NpcPopulation& p, int part, int first, int last);

    // Act (npc_act.cpp).
    void actRange(World& world, int part);
    void actNpc(World& world, NpcPopulation& p, int npc, int part, PartScratch& ps);
    void arbitrate(NpcPopulation& p, int npc, int part, PartScratch& ps);
    bool moveLegs(const World& world, NpcPopulation& p, int npc, bool& pushing, PartScratch& ps);
    void turnGaze(const World& world, NpcPopulation& p, int npc);
    void finishNpc(World& world, NpcPopulation& p, const Deferred& d);
    void useHands(World& world, NpcPopulation& p, int npc, bool& pushing);
    void writeBodies(World& world);
    void wander(const World& world, NpcPopulation& p, int npc);
    static const SlotObject* slotTarget(const World& world, const NpcPopulation& p, int npc, int slot);
    void steer(const World& world, NpcPopulation& p, int npc, Vec2 desired);
    Vec2 routeTo(const World& world, Vec2 from, Vec2 to, bool targetIsHero, PartScratch& ps) const;
    /// The first cell of a way from `from` to `to` round walls (a short windowed BFS), or `from`.
    CellPos localStep(const World& world, CellPos from, CellPos to, PartScratch& ps) const;
    Vec2 fleeFrom(const World& world, const NpcBody& body, const SlotObject& threat) const;
    Vec2 sidestep(const World& world, const NpcBody& body, const SlotObject& block) const;

    NpcOptions options_;
    std::shared_ptr<const BrainSet> brains_;
    std::array<std::unique_ptr<NpcPopulation>, kMonsterKindCount> kinds_{};
    std::vector<Ref> refs_;  // by entity slot
    std::uint32_t tick_ = 0;
    // Per-tick world facts every NPC reads (read once in sense): the living heroes in player order.
    struct SensedHero {
        EntityId id;
        Vec2 position;
        bool powered = false;
        bool loot = false;  // carries keys
        bool robbable = false;  // has_loot/1: a key or a treasure's worth of score (World::heroCarriesLoot)
    };
    const SensedHero* sensedHero(EntityId id) const {
        for (int h = 0; h < heroCount_; ++h)
            if (heroes_[static_cast<std::size_t>(h)].id == id) return &heroes_[static_cast<std::size_t>(h)];
        return nullptr;
    }
    std::array<SensedHero, kMaxPlayers> heroes_{};
    int heroCount_ = 0;
    bool anyHeroPowered_ = false;
    bool coop_ = false;  // more than one hero in play: appraisal tells the heroes apart (heroRivalry)
    float perception_ = 8.0f;
    HeroField heroField_;  // shared by every chaser/fleer, brought up to date at the start of act
    std::unique_ptr<TaskPool> pool_;
    std::vector<PartScratch> parts_;
    std::int32_t shovesHeard_ = 0;  // ice blocks the hero has shoved so far (sno-bees hear each one)
    std::int32_t shovesNoted_ = 0;  // shoves of the last tick, noted by track, heard at the next sense
    std::int32_t shoveWatch_ = 0;   // ticks left during which remembered blocks may be sliding
    struct Departure {
        int kind, npc;
        friend bool operator<(const Departure& a, const Departure& b) {
            return a.kind != b.kind ? a.kind < b.kind : a.npc < b.npc;
        }
    };
    std::vector<std::pair<std::string, std::uint64_t>> retiredTicks_;  // behavior totals of replaced brains
    std::vector<Departure> departures_;  // noted by track, applied at the next sense
    std::vector<EntityId> arrivals_;
    /// One NPC's part of the mind hash, fed into `h`: a Hasher (Chained) or a LaneHasher (PerNpc).
    template <typename H>
    void hashNpc(H& h, const NpcPopulation& p, int npc) const;
    mutable std::vector<std::uint64_t> mindWords_;  // hashInto, PerNpc: each NPC's word, by slot
};

}  // namespace deixis::game
