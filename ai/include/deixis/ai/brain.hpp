// A whole brain from one file: compiled rules plus the GoalNetwork built from its goal/precondition/behavior facts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/goals.hpp"
#include "deixis/ai/rules.hpp"

namespace deixis::ai {

/// The goal/precondition/behavior part of a BrainSpec as GoalNetwork input (all indices carried over:
/// predicate i of the spec is predicate i of the network, behavior i is BehaviorDecl i, function i is
/// BrainSpec::functions[i]). `slots` per NPC, 1..64, usually 8.
GoalNetworkSpec goalNetworkSpec(const BrainSpec& spec, int slots, std::string_view file = {});

/// Everything a host needs to run one brain: spec (names, kinds, resources), rule program, goal network.
struct Brain {
    BrainSpec spec;
    Program program;
    std::optional<GoalNetwork> goals;     ///< empty when the file had errors
    std::vector<Diagnostic> diagnostics;  ///< compiler and goal-network diagnostics, file order
    bool ok() const { return !hasErrors(diagnostics) && goals.has_value(); }
};

/// Compile a brain file held in memory and build its goal network, in one call. Never throws on bad input.
Brain loadBrain(std::string_view source, const CompileOptions& options = {}, int slots = kDefaultSlots);

/// The brain's goal network as canonical text (GoalNetwork::describe with the file's predicate and
/// behavior names): what `deixis brain dump` prints, and what a host running the brain can compare with.
/// Empty when the brain has no network (errors).
std::string describeGoalNetwork(const Brain& brain);

}  // namespace deixis::ai
