// Resource arbitration (paper 8.2.2): behaviors request legs, gaze, hands with priorities; time-shared grants.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace deixis::ai {

/// One bodily resource (legs, gaze, hands). Indexed by position in ArbiterDef::resources.
struct ResourceDef {
    std::string name;  // for introspection, e.g. "gaze"
    /// Minimum ticks a winner keeps the resource while it still asks for it (hysteresis against
    /// one-tick flicker of the gaze). 1 = re-decide every tick. Usually 1..10 at 60 Hz.
    int quantum = 1;
};

/// Settings of an ArbiterPool.
struct ArbiterDef {
    int npcs = 0;
    int behaviors = 0;                    // requester ids are behavior indices 0..behaviors-1
    std::vector<ResourceDef> resources;
};

/// A behavior's request for one resource this tick. priority <= 0 means "no request" (ignored).
struct ResourceRequest {
    int behavior = -1;
    int resource = -1;
    float priority = 0.0f;  // usually the behavior's |goal strength| times its declared resource priority
    int slot = -1;          // working-memory slot the resource is to be pointed at (gaze target), -1 = none
};

/// Who holds a resource this tick. behavior = -1: nobody asked (the resource idles).
struct ResourceGrant {
    int behavior = -1;
    int slot = -1;
    float priority = 0.0f;  // the granted request's priority
};

/// Per-NPC arbiters for many NPCs, structure-of-arrays ([npc][resource][behavior] credits).
///
/// Time-sharing (how no request starves): smooth weighted round-robin per resource. Every tick each
/// requesting behavior adds its priority to its credit; the request with the largest credit wins
/// (ties: higher priority, then lower behavior index) and pays the sum of all requesters' priorities.
/// Credits of behaviors that stop asking reset to 0, so nobody banks service while idle. Over any window
/// a requester with priority p among requesters totalling P gets about p/P of the ticks, and waits at
/// most ceil(P/p) ticks (times the resource's quantum) between grants: a lone low-priority glance is
/// served within a bounded time against a high-priority one, and a sole requester is granted every tick.
/// That is the paper's chased NPC: flee holds the legs every tick, the gaze alternates between the flee
/// destination and the chaser in proportion to their priorities, and nothing waits on anything else,
/// so the deadlock of 8.2.2 cannot form: the arbiter re-decides every resource every tick from the
/// current requests and never waits for a holder to release anything. Body parts that only work
/// together (gaze behind needs torso and pelvis) should be one resource, so they are granted together.
/// A behavior that sends several requests for one resource in a tick is counted once, with its
/// highest-priority request (ties: lower slot). Priorities are floats; integer-valued ones keep the
/// credit arithmetic exact, and any values keep it deterministic.
class ArbiterPool {
public:
    ArbiterPool() = default;
    explicit ArbiterPool(const ArbiterDef& def);

    int npcs() const { return npcs_; }
    int behaviors() const { return behaviors_; }
    int resources() const { return static_cast<int>(resources_.size()); }
    const ResourceDef& resource(int r) const { return resources_[static_cast<std::size_t>(r)]; }
    /// Grow or shrink to `npcs` NPCs (new ones start with zero credit). Allocates: not inside a tick.
    void resize(int npcs);

    /// Decide this tick's grants for one NPC. grants must have resources() entries (index = resource).
    /// Requests with an out-of-range behavior or resource, or priority <= 0, are ignored. No allocation.
    void arbitrate(int npc, std::span<const ResourceRequest> requests, std::span<ResourceGrant> grants);
    /// Per-call working arrays, so threads can arbitrate different NPCs at once (one scratch each).
    struct Scratch {
        std::vector<float> priority;  // [resource][behavior]
        std::vector<int> slot;
    };
    Scratch makeScratch() const;
    void arbitrate(int npc, std::span<const ResourceRequest> requests, std::span<ResourceGrant> grants, Scratch& scratch);

    /// Current credit of a behavior on a resource (introspection, tests).
    float credit(int npc, int resource, int behavior) const { return credit_[creditIndex(npc, resource, behavior)]; }
    /// Behavior holding a resource after the last arbitrate, -1 = idle.
    int holder(int npc, int resource) const { return holder_[stateIndex(npc, resource)]; }
    /// Ticks the holder has held it without interruption.
    int heldTicks(int npc, int resource) const { return held_[stateIndex(npc, resource)]; }
    /// Forget an NPC's history (respawn).
    void reset(int npc);

private:
    std::size_t creditIndex(int npc, int resource, int behavior) const {
        return (static_cast<std::size_t>(npc) * resources_.size() + static_cast<std::size_t>(resource)) *
                   static_cast<std::size_t>(behaviors_) +
               static_cast<std::size_t>(behavior);
    }
    std::size_t stateIndex(int npc, int resource) const {
        return static_cast<std::size_t>(npc) * resources_.size() + static_cast<std::size_t>(resource);
    }

    int npcs_ = 0;
    int behaviors_ = 0;
    std::vector<ResourceDef> resources_;
    std::vector<float> credit_;   // [npc][resource][behavior]
    std::vector<int> holder_;     // [npc][resource]
    std::vector<int> held_;       // [npc][resource]
    Scratch scratch_;  // the single-threaded arbitrate's, sized once
};

}  // namespace deixis::ai
