// The kernel benchmark's peers: the same workload run by CLIPS 6.30 (embedded) and SWI-Prolog 9 (subprocess).
#pragma once

#include "timer.hpp"
#include "workload.hpp"

#include <deixis/ai/goals.hpp>

#include <string>
#include <vector>

namespace deixis::bench {

/// What one peer measured. ok=false means the engine could not run (error says why); a peer that ran
/// but derived different facts than the reference has mismatches > 0 and its time must not be trusted.
struct PeerResult {
    std::string engine;          // "clips", "clips_incremental", "swipl", "swipl_tabled"
    bool ok = false;
    std::string error;           // one line when !ok
    double nsPerNpcTick = 0;     // mean over NPC ticks of each one's best repetition, wall clock
    double cpuNsPerNpcTick = 0;  // the same in CPU time of the engine's thread
    int npcTicks = 0;            // NPC ticks in one timed repetition
    int verifiedNpcTicks = 0;    // NPC ticks whose derived facts were compared with the reference
    int mismatches = 0;          // of those, how many differed
    std::string method;          // how it was run and timed, for the report

    /// Takes the times of one timed pass over timedNpcTicks NPC ticks (each its best repetition) and
    /// marks the result as run.
    void setTimes(const ItemBest& best, int timedNpcTicks) {
        npcTicks = timedNpcTicks;
        nsPerNpcTick = best.wall() / timedNpcTicks;
        cpuNsPerNpcTick = best.cpu() / timedNpcTicks;
        ok = true;
    }
};

/// Which NPC tick the k-th peer NPC tick is: NPCs 0, 1, ... first, then the next tick of facts.
struct NpcTick {
    int tick = 0;
    int npc = 0;
};
NpcTick peerNpcTick(const Workload& w, int k);

/// CLIPS, a fresh working memory per NPC tick: (reset) (assert base facts) (run). Rules as defrules with
/// salience by stratum; one fact per (predicate, slot), e.g. `(p12 3)`.
PeerResult runClipsFull(const Workload& w, int peerNpcTicks, int repetitions);

/// CLIPS, incremental: one environment per NPC keeps its facts; each tick retracts/asserts only the
/// changed base facts (10%) and runs. Rule bodies are `logical`, so truth maintenance retracts derived
/// facts that lost their support: the closure stays exact, not just monotone.
PeerResult runClipsIncremental(const Workload& w, int peerNpcTicks, int repetitions);

/// CLIPS, end to end: per NPC tick (reset), assert the base facts and the slots' recency `(used S T)`,
/// (run) the rules plus the goal network written as rules over strength facts -- asserted goals, each node
/// passing `(str G S V)` to its first unsatisfied precondition or its behavior in salience (topological)
/// order, contributions summed into one fact per node and slot, then one `(choice B S V)` per behavior
/// (largest |V|, then the more recent slot, then the lower). `network` uses workload predicate indices,
/// spec order topological, no host goals, functions or occupancy; lastUsed is [npc * slots + slot].
/// Checked against referenceClosure + referenceChoices.
PeerResult runClipsEndToEnd(const Workload& w, const ai::GoalNetworkSpec& network, const std::vector<ai::Tick>& lastUsed,
                            int peerNpcTicks, int repetitions);

/// SWI-Prolog in a subprocess (`swipl` on PATH) timing itself: statistics(cputime) and get_time/1. tabled=false:
/// forward chaining in stratum order (each clause once, `forall(Body, assert new Head)`); tabled=true:
/// every derived predicate tabled, tables abolished per NPC tick, every derived goal called.
PeerResult runSwipl(const Workload& w, int peerNpcTicks, int repetitions, bool tabled);

}  // namespace deixis::bench
