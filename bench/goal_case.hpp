// The kernel benchmark's goal networks: a random GoalNetwork (100 goals x 3 preconditions), its reference, its timing.
#pragma once

#include <deixis/ai/goals.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace deixis::bench {

/// Shape of the goal case. Defaults: the "100 goal predicates with 3 preconditions each".
struct GoalCaseSpec {
    int goalPredicates = 100;   // each is a goal node with its own behavior
    int preconditions = 3;      // ordered preconditions per goal predicate
    int basePredicates = 64;    // sensory predicates preconditions may name
    int assertedGoals = 20;     // goal predicates the brain asserts every tick (the roots)
    int npcs = 10000;
    int slots = 8;
    int ticks = 2;              // pre-generated ticks of masks
    int repetitions = 5;
    std::uint64_t seed = 1;
};

struct GoalCaseResult {
    bool ok = false;
    std::string error;          // one line when !ok
    double nsPerNpcTick = 0;    // GoalNetwork::evaluateBatch (propagation + best() of every behavior), wall
    double cpuNsPerNpcTick = 0; // the same, thread CPU time
    int verifiedNpcTicks = 0;   // NPC ticks whose batch choices were compared with evaluate() + best()
                                // and with a plain reference of the documented semantics
    int mismatches = 0;
    int activeBehaviorsPerNpc = 0;  // average behaviors with a target, to show the network is not idle
};

/// The goal case's network over predicates [0, base) (sensors) and [base, base + goals) (goal i is
/// predicate base + i, achieved by behavior i). Goal i's preconditions name sensors and later goals only,
/// so the order of spec.goals is a topological order (referenceChoices relies on it).
ai::GoalNetworkSpec goalCaseNetwork(const GoalCaseSpec& spec);

/// The same network over another predicate table of `predicateCount` entries: predicate i becomes map[i].
ai::GoalNetworkSpec remapNetwork(const ai::GoalNetworkSpec& spec, const std::vector<int>& map, int predicateCount);

/// The documented semantics of GoalNetwork (goals.hpp) written out plainly for one NPC, for networks like
/// goalCaseNetwork's (spec order topological, every slot occupied, no host goals or functions): an
/// independent answer to check the library and the peers against. Strengths are small integers, so float
/// sums are exact and the summation order cannot change a bit. out: one choice per behavior.
void referenceChoices(const ai::GoalNetworkSpec& spec, const ai::SlotMask* masks, const ai::Tick* lastUsed,
                      std::vector<ai::BehaviorChoice>& out);

/// Random recency ticks ([npc * slots + slot], 0..999), as a working memory would hold them.
std::vector<ai::Tick> randomRecency(int npcs, int slots, std::uint64_t seed);

/// Builds the network, random masks, checks evaluateBatch against evaluate() + best() and
/// referenceChoices on every NPC tick, then times evaluateBatch.
GoalCaseResult runGoalCase(const GoalCaseSpec& spec);

}  // namespace deixis::bench
