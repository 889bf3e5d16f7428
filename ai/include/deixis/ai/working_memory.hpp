// Deictic working memory: a few slots per NPC holding object handles, loaded by appraisal, replaced by LRU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace deixis::ai {

/// Opaque object handle chosen by the host (entity id, {index, generation} packed, ...). 0 = empty slot.
using Handle = std::uint64_t;
/// Bit i = slot i of one NPC's working memory. Predicate extensions, pins and change events use it.
using SlotMask = std::uint64_t;
/// Simulation tick (60 Hz). 32 bits last more than two years of play.
using Tick = std::uint32_t;

/// Slots per NPC when the level does not say otherwise (the paper's Twig uses 7; a byte mask wants 8).
inline constexpr int kDefaultSlots = 8;
/// Upper bound: one SlotMask word.
inline constexpr int kMaxSlots = 64;

/// Mask with the low `slots` bits set (all slots of one NPC).
constexpr SlotMask allSlots(int slots) {
    return slots >= 64 ? ~SlotMask{0} : ((SlotMask{1} << slots) - 1);
}

/// One object the perception system saw this tick, with its appraisal (paper 8.1.1: "valence and
/// monitoring priority"). The host sorts candidates deterministically (e.g. distance, then id) before offering.
struct Appraisal {
    Handle handle = 0;     // the object; 0 is ignored
    float interest = 0.0f; // monitoring priority, >= 0; higher = more worth a slot. Usually 0..1
    float valence = 0.0f;  // affect, -1 (threat) .. +1 (desire); stored for rules/functions and traces
};

/// Settings of a WorkingMemoryPool, filled then passed once (Box2D-style definition struct).
struct WorkingMemoryDef {
    int npcs = 0;                 // number of NPCs; grow later with resize()
    int slots = kDefaultSlots;    // slots per NPC, 1..kMaxSlots
    /// Candidates whose |interest| plus |valence| is below this are not worth a slot. Usually 0.1.
    float minWorth = 0.0f;
};

/// What offer() did, for traces and tests.
struct OfferResult {
    int loaded = 0;    // new objects placed in a slot (empty or evicted)
    int evicted = 0;   // of those, how many replaced an existing object
    int refreshed = 0; // candidates already in memory (appraisal updated, slot kept)
    int dropped = 0;   // worth-while candidates that found no slot (all others pinned or seen this tick)
};

/// Working memory of many NPCs, structure-of-arrays: every per-slot field is one flat array indexed
/// [npc * slots + slot], every per-NPC field one array indexed [npc]. Nothing allocates after construction
/// (or resize()), so the per-tick sensing loop touches a few contiguous cache lines per NPC.
///
/// Policy decisions the paper leaves open (8.1.1), and why:
/// - *Worth*: a candidate is worth a slot when |interest| + |valence| >= minWorth: a strongly disliked
///   object (a chaser) must be tracked as surely as a liked one.
/// - *Order of loading*: offer() loads the most worth-while newcomers first (worth descending, then the
///   host's candidate order), so a full memory keeps the most interesting objects.
/// - *Replacement*: the victim is the unpinned slot least recently used as a behavior target (markUsed()).
///   Loading counts as a use, so a newcomer gets one LRU generation of grace instead of being evicted on
///   the next tick before any behavior could target it. Objects offered in the same call (seen this
///   tick) are never evicted by that call: otherwise ten visible objects in eight slots would thrash
///   every tick. Ties go to the lowest slot index, never to an address.
/// - *Pinning*: a higher level that asserted a goal on an object pins its slot; a pinned slot is never
///   evicted (only forget()/clear() empty it). If every slot is pinned, newcomers are dropped.
/// - *Events*: whenever a slot's object changes (load, evict, forget, clear) its bit is set in
///   changed(npc). The host must clear that bit in every sensory mask and function value of the NPC
///   (the old object's facts are not the new one's), then call acknowledge(npc).
class WorkingMemoryPool {
public:
    WorkingMemoryPool() = default;
    explicit WorkingMemoryPool(const WorkingMemoryDef& def);

    /// Number of NPCs / slots per NPC.
    int npcs() const { return npcs_; }
    int slots() const { return slots_; }
    float minWorth() const { return minWorth_; }

    /// Grow or shrink to `npcs` NPCs; new NPCs start empty. Not for use inside a tick (it allocates).
    void resize(int npcs);

    /// Slot holding `handle`, or -1. Linear scan of `slots` handles (8 by default: one cache line).
    int find(int npc, Handle handle) const;

    /// Offer this tick's perceived objects; loads the worth-while ones not yet in memory (see policy
    /// above), refreshes the appraisal of those already there. `tick` stamps newly loaded slots.
    OfferResult offer(int npc, std::span<const Appraisal> candidates, Tick tick);

    /// Load one object on request of a higher level (script, RPC, goal assertion): returns its slot
    /// (existing or newly filled, LRU victim if full), or -1 when every slot is pinned. Either way the
    /// slot counts as used at `tick`; `pin` pins it. Its appraisal starts at 0 until offered.
    int load(int npc, Handle handle, Tick tick, bool pin = false);

    /// A behavior targeted `slot` this tick: it becomes the most recently used. Out-of-range slots ignored.
    void markUsed(int npc, int slot, Tick tick);

    /// Pin/unpin a slot (a goal asserted on its object keeps it resident). Empty slots cannot be pinned.
    void pin(int npc, int slot);
    void unpin(int npc, int slot);

    /// Empty one slot (unpins it) / every slot of the NPC. Sets the changed bits of slots that held objects.
    void forget(int npc, int slot);
    void clear(int npc);

    /// Object in a slot (0 = empty).
    Handle handle(int npc, int slot) const { return handles_[index(npc, slot)]; }
    /// Tick the slot was last used as a behavior target (or loaded). Meaningless for empty slots.
    Tick lastUsed(int npc, int slot) const { return lastUsed_[index(npc, slot)]; }
    /// The `slots` last-used ticks of one NPC, contiguous (GoalNetwork tie-breaks read this).
    const Tick* lastUsedRow(int npc) const { return lastUsed_.data() + index(npc, 0); }
    /// The `slots` handles of one NPC, contiguous.
    const Handle* handleRow(int npc) const { return handles_.data() + index(npc, 0); }
    /// Last offered appraisal of the object in a slot (0 after load() without appraisal).
    float interest(int npc, int slot) const { return interest_[index(npc, slot)]; }
    float valence(int npc, int slot) const { return valence_[index(npc, slot)]; }

    /// Slots holding an object / pinned slots / slots whose object changed since acknowledge().
    SlotMask occupied(int npc) const { return occupied_[static_cast<std::size_t>(npc)]; }
    SlotMask pinned(int npc) const { return pinned_[static_cast<std::size_t>(npc)]; }
    SlotMask changed(int npc) const { return changed_[static_cast<std::size_t>(npc)]; }
    /// occupied() of every NPC, contiguous (GoalBatch::occupied reads this).
    const SlotMask* occupiedRow() const { return occupied_.data(); }
    /// The host has cleared the facts of the changed slots: reset the event mask.
    void acknowledge(int npc) { changed_[static_cast<std::size_t>(npc)] = 0; }

private:
    std::size_t index(int npc, int slot) const {
        return static_cast<std::size_t>(npc) * static_cast<std::size_t>(slots_) + static_cast<std::size_t>(slot);
    }
    int victim(int npc, SlotMask protectedSlots) const;
    void place(int npc, int slot, Handle handle, Tick tick, float interest, float valence);

    int npcs_ = 0;
    int slots_ = kDefaultSlots;
    float minWorth_ = 0.0f;
    // Hot per-slot data (read every tick by sensing and tie-breaks), then cold appraisal data.
    std::vector<Handle> handles_;
    std::vector<Tick> lastUsed_;
    std::vector<float> interest_;
    std::vector<float> valence_;
    // Per-NPC masks.
    std::vector<SlotMask> occupied_;
    std::vector<SlotMask> pinned_;
    std::vector<SlotMask> changed_;
};

}  // namespace deixis::ai
