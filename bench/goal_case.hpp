// The kernel benchmark's goal-propagation case: a random GoalNetwork (100 goals x 3 preconditions) over many NPCs.
#pragma once

#include <cstdint>
#include <string>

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

GoalCaseResult runGoalCase(const GoalCaseSpec& spec);

}  // namespace deixis::bench
